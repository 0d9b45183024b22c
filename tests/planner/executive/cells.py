"""Small cells for the executive's tests, built in the IR (no ontology, no files).

`station(pallets)` is a loading/unloading station in miniature: per pallet the worker places it
at P1, the work on it is done by the worker or the cobot (the planner's choice), and the worker
takes it away; P1 holds one pallet at a time. Worker durations are uncontrollable (contingent),
the cobot's partially controllable. Times are in seconds (one time unit = 1 s).
"""

from __future__ import annotations

from dataclasses import dataclass

from planner.domain.model import (
    ANY_DISTANCE,
    AgentKind,
    AgentTimeline,
    Annotation,
    Annotations,
    Bounds,
    Controllability,
    Domain,
    Problem,
    ProblemToken,
    ProblemTokenKind,
    RelationKind,
    StateVariable,
    Successor,
    SynchronizationRule,
    TemporalRelation,
    TimelineRole,
    TokenMarker,
    TokenSpec,
    Value,
)

WORKER, COBOT, GOAL, P1 = "Worker", "Cobot", "Goal", "Position1"
FUNCTION = "http://example.org/cell#"


@dataclass(frozen=True, slots=True)
class Durations:
    """Nominal durations (s) and bounds of the station's tasks."""

    place: tuple[int, int, int] = (8, 10, 12)  # lower, nominal, upper
    finish: tuple[int, int, int] = (8, 10, 12)
    work_human: tuple[int, int, int] = (16, 20, 24)
    work_robot: tuple[int, int, int] = (14, 15, 16)


def _agent(component: str, tasks: list[Value]) -> StateVariable:
    idle = Value("Idle", Bounds(1, None), successors=tuple(Successor(t.name) for t in tasks))
    values = tuple(
        Value(
            t.name,
            t.duration,
            t.controllability,
            successors=(Successor("Idle"),),
            nominal=t.nominal,
        )
        for t in tasks
    )
    return StateVariable(component, "tasks", TimelineRole.PRIMITIVE, (idle, *values), component)


def _task(name: str, bounds: tuple[int, int, int], c: Controllability) -> Value:
    return Value(name, Bounds(bounds[0], bounds[2]), c, nominal=bounds[1])


def _rel(kind: RelationKind, source: str | None, target: str) -> TemporalRelation:
    return TemporalRelation(kind, source, target, tuple(ANY_DISTANCE for _ in range(kind.arity)))


def station(
    pallets: int,
    durations: Durations | None = None,
    *,
    robot_can_work: bool = True,
    human_can_work: bool = True,
    horizon: int = 2000,
) -> tuple[Domain, Problem]:
    """Return the station's domain and a problem with `pallets` pallets."""
    d = durations or Durations()
    u, pc = Controllability.UNCONTROLLABLE, Controllability.PARTIALLY_CONTROLLABLE
    human = [_task("place", d.place, u), _task("finish", d.finish, u)]
    if human_can_work:
        human.append(_task("work-h", d.work_human, u))
    robot = [_task("work-r", d.work_robot, pc)] if robot_can_work else []
    force = (TokenMarker.FORCE_EXPANSION,)
    rules: list[SynchronizationRule] = []
    svs: list[StateVariable] = [
        StateVariable(
            GOAL,
            "goals",
            TimelineRole.FUNCTIONAL,
            tuple(Value(f"pallet{k}", Bounds(1, None)) for k in range(pallets)),
            "GoalT",
        )
    ]
    for k in range(pallets):
        pallet, steps = f"Pallet{k}", f"Steps{k}"
        svs.append(
            StateVariable(
                pallet,
                "tl",
                TimelineRole.FUNCTIONAL,
                (Value("process", Bounds(1, None)),),
                f"PalletT{k}",
            )
        )
        svs.append(
            StateVariable(
                steps,
                "tl",
                TimelineRole.FUNCTIONAL,
                (Value("work", Bounds(1, None)),),
                f"StepsT{k}",
            )
        )
        rules.append(
            SynchronizationRule(
                GOAL,
                "goals",
                f"pallet{k}",
                (TokenSpec("p", pallet, "tl", "process"),),
                (_rel(RelationKind.CONTAINS, None, "p"),),
            )
        )
        rules.append(
            SynchronizationRule(
                pallet,
                "tl",
                "process",
                (
                    TokenSpec("place", WORKER, "tasks", "place", markers=force),
                    TokenSpec("work", steps, "tl", "work"),
                    TokenSpec("finish", WORKER, "tasks", "finish", markers=force),
                    TokenSpec("here", P1, "state", "Busy", markers=force),
                ),
                (
                    _rel(RelationKind.CONTAINS, None, "place"),
                    _rel(RelationKind.CONTAINS, None, "work"),
                    _rel(RelationKind.CONTAINS, None, "finish"),
                    _rel(RelationKind.BEFORE, "place", "work"),
                    _rel(RelationKind.BEFORE, "work", "finish"),
                    _rel(RelationKind.DURING, None, "here"),
                ),
            )
        )
        for agent, value in ((WORKER, "work-h"), (COBOT, "work-r")):
            if (agent == WORKER and not human_can_work) or (agent == COBOT and not robot_can_work):
                continue
            rules.append(
                SynchronizationRule(
                    steps,
                    "tl",
                    "work",
                    (TokenSpec("a", agent, "tasks", value, markers=force),),
                    (_rel(RelationKind.CONTAINS, None, "a"),),
                )
            )
    svs.append(_agent(WORKER, human))
    if robot:
        svs.append(_agent(COBOT, robot))
    svs.append(
        StateVariable(
            P1,
            "state",
            TimelineRole.PRIMITIVE,
            (
                Value("Free", Bounds(1, None), successors=(Successor("Busy"),)),
                Value("Busy", Bounds(1, None), successors=(Successor("Free"),)),
            ),
            "PositionT",
        )
    )
    agents = [AgentTimeline(WORKER, AgentKind.HUMAN, f"{FUNCTION}anna")]
    if robot:
        agents.append(AgentTimeline(COBOT, AgentKind.ROBOT, f"{FUNCTION}ur10e"))
    notes = tuple(Annotation(f"instruction:{v.name}", f"{FUNCTION}{v.name}") for v in human)
    domain = Domain(
        "station",
        horizon,
        tuple(svs),
        tuple(rules),
        annotations=Annotations(agents=tuple(agents), notes=notes),
    )
    facts = [
        ProblemToken("f0", ProblemTokenKind.FACT, WORKER, "tasks", "Idle", start=Bounds(0, 0)),
        ProblemToken("f2", ProblemTokenKind.FACT, P1, "state", "Free", start=Bounds(0, 0)),
    ]
    if robot:
        facts.insert(
            1, ProblemToken("f1", ProblemTokenKind.FACT, COBOT, "tasks", "Idle", start=Bounds(0, 0))
        )
    goals = [
        ProblemToken(f"g{k}", ProblemTokenKind.GOAL, GOAL, "goals", f"pallet{k}")
        for k in range(pallets)
    ]
    return domain, Problem(f"station{pallets}", "station", tuple(facts + goals))


def supportive(
    *,
    hold: tuple[int, int, int] = (10, 11, 12),
    inspect: tuple[int, int, int] = (4, 8, 14),
    prepare: tuple[int, int, int] | None = None,
    until_released: bool = False,
) -> tuple[Domain, Problem]:
    """Return a one-goal cell where the cobot holds a part while the worker inspects it.

    Both durations are contingent and the hold must contain the inspection, so no dispatcher
    can guarantee the plan (as in a supportive HRC task whose support is not controllable).
    With `until_released` the hold is controllable and unbounded above instead (the robot
    holds until the executive releases it, as the compiler makes a supporting robot's value).
    With `prepare`, the worker first prepares the part (before the inspection), while the
    cobot may already start holding.
    """
    u, pc = Controllability.UNCONTROLLABLE, Controllability.PARTIALLY_CONTROLLABLE
    held = _task("hold", hold, pc)
    if until_released:
        held = Value("hold", Bounds(hold[0], None), Controllability.CONTROLLABLE, nominal=hold[1])
    force = (TokenMarker.FORCE_EXPANSION,)
    svs = (
        StateVariable(
            GOAL, "goals", TimelineRole.FUNCTIONAL, (Value("part", Bounds(1, None)),), "GoalT"
        ),
        _agent(
            WORKER,
            [_task("inspect", inspect, u)] + ([_task("prepare", prepare, u)] if prepare else []),
        ),
        _agent(COBOT, [held]),
    )
    specs = [
        TokenSpec("h", COBOT, "tasks", "hold", markers=force),
        TokenSpec("i", WORKER, "tasks", "inspect", markers=force),
    ]
    relations = [_rel(RelationKind.CONTAINS, None, "h"), _rel(RelationKind.CONTAINS, "h", "i")]
    if prepare:
        specs.append(TokenSpec("p", WORKER, "tasks", "prepare", markers=force))
        relations += [_rel(RelationKind.CONTAINS, None, "p"), _rel(RelationKind.BEFORE, "p", "i")]
    rule = SynchronizationRule(GOAL, "goals", "part", tuple(specs), tuple(relations))
    agents = (
        AgentTimeline(WORKER, AgentKind.HUMAN, f"{FUNCTION}anna"),
        AgentTimeline(COBOT, AgentKind.ROBOT, f"{FUNCTION}ur10e"),
    )
    notes = (Annotation("instruction:inspect", f"{FUNCTION}inspect"),)
    domain = Domain(
        "support", 500, svs, (rule,), annotations=Annotations(agents=agents, notes=notes)
    )
    tokens = (
        ProblemToken("f0", ProblemTokenKind.FACT, WORKER, "tasks", "Idle", start=Bounds(0, 0)),
        ProblemToken("f1", ProblemTokenKind.FACT, COBOT, "tasks", "Idle", start=Bounds(0, 0)),
        ProblemToken("g0", ProblemTokenKind.GOAL, GOAL, "goals", "part"),
    )
    return domain, Problem("support1", "support", tokens)
