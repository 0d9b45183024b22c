"""SOHO's capability rules, which the original knowledge module shipped but never executed.

R1  an agent can perform a function when it has every capability the function requires (and, for a
    worker, at least the function's minimum expertise level; for typed functions, the right kind of
    agent: HumanFunction → a human, RobotFunction → a robot);
R2  a simple task can be assigned to the agents that can perform one of its functions;
R3  a function targets the object its simple task works on.

They run in Python over the reasoned graph (SWRL through owlready2 would need the DL reasoner's
property-value inference and cannot express the "every capability" condition without closure).
"""

from __future__ import annotations

from dataclasses import dataclass

from soho.model import AgentKind, Diagnostic, Severity
from soho.query.view import RDF_TYPE, GraphView, constituents, local_name
from soho.triples import Term
from soho.vocab import DUL, SOHO

HUMAN_CLASSES = (SOHO.Human, SOHO.WorkOperator)
ROBOT_CLASSES = (SOHO.Cobot, SOHO.AutonomousRobot)


@dataclass(frozen=True, slots=True)
class RuleResult:
    """Triples derived by the rules, and anything the user should know about them."""

    triples: tuple[tuple[str, str, str], ...]
    diagnostics: tuple[Diagnostic, ...]


def agent_kind(view: GraphView, agent: Term) -> AgentKind | None:
    """Return HUMAN or ROBOT from the agent's asserted types, falling back to inferred ones.

    Asserted types win because the pilot files' TBoxes entail nonsense (every performer both a
    Human and a Cobot); callers report the conflict through `kind_conflicts`.
    """
    for asserted_only in (True, False):
        types = view.all_types(agent, asserted_only=asserted_only)
        human = any(c in types for c in HUMAN_CLASSES)
        robot = any(c in types for c in ROBOT_CLASSES)
        if robot and not human:
            return AgentKind.ROBOT
        if human and not robot:
            return AgentKind.HUMAN
        if human and robot and asserted_only:
            return None
    return None


def kind_conflicts(view: GraphView, agents: tuple[Term, ...]) -> list[Diagnostic]:
    """Report agents the reasoner classifies as both human and robot."""
    found = []
    for agent in agents:
        types = view.all_types(agent)
        if any(c in types for c in HUMAN_CLASSES) and any(c in types for c in ROBOT_CLASSES):
            kind = agent_kind(view, agent)
            found.append(
                Diagnostic(
                    severity=Severity.WARNING,
                    code="agent-kind-conflict",
                    message=f"{local_name(agent)} is inferred to be both a Human and a Cobot"
                    + (f"; treated as {kind.value} from its asserted type" if kind else ""),
                    hint="the TBox probably states Function ≡ HumanFunction and Function ≡ "
                    "RobotFunction (as the SHAREWORK pilot files do); load the file ABox-only "
                    "against our TBox (--abox-only) to get a clean model",
                    subject=agent,
                )
            )
    return found


def all_agents(view: GraphView) -> tuple[Term, ...]:
    """Return every agent individual (DUL:Agent and SOHO's agent classes)."""
    return view.instances_of_any((DUL.Agent, SOHO.AutonomousAgent, *HUMAN_CLASSES, *ROBOT_CLASSES))


def all_functions(view: GraphView) -> tuple[Term, ...]:
    """Return every Function individual."""
    return view.instances(SOHO.Function)


def _capabilities(view: GraphView, agent: Term) -> set[Term]:
    return set(view.objects(agent, SOHO.hasCapability))


def _required_capabilities(view: GraphView, function: Term) -> set[Term]:
    required = set(view.objects(function, SOHO.requiresCapability))
    capability_classes = (SOHO.Capability,)
    for candidate in view.objects(function, SOHO.requires):
        if any(view.is_a(candidate, c) for c in capability_classes):
            required.add(candidate)
    return required


def expertise_rank(view: GraphView, level: Term | None) -> int | None:
    """Return the rank (0 novice … 2 expert) of an expertise-level individual."""
    if level is None:
        return None
    rank = view.number(level, SOHO.hasExpertiseRank)
    if rank is not None:
        return int(rank)
    return {"novice": 0, "intermediate": 1, "expert": 2}.get(local_name(level).lower())


def run_rules(view: GraphView) -> RuleResult:
    """Apply R0–R3 and return the derived triples (not already in the graph)."""
    triples: list[tuple[str, str, str]] = []
    diagnostics: list[Diagnostic] = []
    agents = all_agents(view)
    functions = all_functions(view)
    kinds = {a: agent_kind(view, a) for a in agents}
    capabilities = {a: _capabilities(view, a) for a in agents}
    levels = {a: expertise_rank(view, view.object(a, SOHO.hasExpertiseLevel)) for a in agents}

    for function in functions:
        required = _required_capabilities(view, function)
        if not required:
            continue
        human_only = view.is_a(function, SOHO.HumanFunction)
        robot_only = view.is_a(function, SOHO.RobotFunction)
        minimum = expertise_rank(view, view.object(function, SOHO.requiresExpertiseLevel))
        for agent in agents:
            kind = kinds[agent]
            if not required <= capabilities[agent]:
                continue
            if (human_only and kind is not AgentKind.HUMAN) or (
                robot_only and kind is not AgentKind.ROBOT
            ):
                continue
            if kind is AgentKind.HUMAN and minimum is not None:
                level = levels[agent]
                if level is None or level < minimum:
                    continue
            if not view.related(function, SOHO.canBePerformedBy, SOHO.canPerform, agent):
                triples.append((function, SOHO.canBePerformedBy, agent))
                triples.append((agent, SOHO.canPerform, function))

    performers = _performers_after(view, functions, triples)
    for task in view.instances(SOHO.SimpleTask):
        parts = constituents(view, task)
        task_functions = [p for p in parts if p in performers]
        objects = [p for p in parts if view.is_a(p, SOHO.ProductionObject)]
        for function in task_functions:
            for agent in sorted(performers[function]):
                if agent not in view.objects(task, SOHO.canBeAssignedTo):
                    triples.append((task, SOHO.canBeAssignedTo, agent))
            if len(objects) == 1 and not view.objects(function, SOHO.hasTarget):
                triples.append((function, SOHO.hasTarget, objects[0]))
            elif len(objects) > 1 and not view.objects(function, SOHO.hasTarget):
                diagnostics.append(
                    Diagnostic(
                        severity=Severity.WARNING,
                        code="ambiguous-target",
                        message=f"simple task {local_name(task)} works on {len(objects)} objects; "
                        f"the target of {local_name(function)} is left open",
                        hint="assert soho:hasTarget on the function",
                        subject=function,
                    )
                )
    return RuleResult(tuple(dict.fromkeys(triples)), tuple(diagnostics))


def _performers_after(
    view: GraphView, functions: tuple[Term, ...], new: list[tuple[str, str, str]]
) -> dict[Term, set[Term]]:
    performers: dict[Term, set[Term]] = {
        f: set(view.objects(f, SOHO.canBePerformedBy)) for f in functions
    }
    for function in functions:
        performers[function].update(view.index.subjects(SOHO.canPerform, function))
    for s, p, o in new:
        if p == SOHO.canBePerformedBy:
            performers.setdefault(s, set()).add(o)
    return performers


__all__ = ["RDF_TYPE", "RuleResult", "agent_kind", "all_agents", "all_functions", "run_rules"]
