"""Operative norms of a conjunctive task → the temporal relations between its children.

- precedence (isFirstTask a, isSecondTask b): `a BEFORE [0, +INF] b` in every rule of the task;
- sequential (a, b, … never overlap): one alternative rule per order of the constrained tasks
  that the precedences leave open, chained by `BEFORE [0, +INF]`;
- parallel (a, b, … overlap): one alternative per task x that starts last, with
  `x STARTS-DURING [0, +INF] [1, +INF] y` for every other y (intervals on a line that pairwise
  overlap share a point, so some task starts while all the others run).

Checks, each an error naming the IRIs: a norm that names a task that is not a constituent of the
task it describes, a precedence without both roles or with the same task twice, precedence cycles,
and norms that contradict each other (a parallel pair ordered by precedences, sequential orders
that close a cycle).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import networkx as nx

import soho
from compiler.errors import CycleError, NormError, short
from compiler.result import CompileDiagnostic, DiagnosticCode, Severity
from planner.domain import ANY_DISTANCE, Bounds, RelationKind

Iri = str
_OVERLAP = (ANY_DISTANCE, Bounds(1, None))
_MAX_SEQUENTIAL_TASKS = 8


@dataclass(frozen=True, slots=True)
class Constraint:
    """A relation between two children of a conjunctive task, and the norm it comes from."""

    kind: RelationKind
    source: Iri
    target: Iri
    bounds: tuple[Bounds, ...]
    norm: Iri


@dataclass(frozen=True, slots=True)
class NormPlan:
    """The relations every rule of the task has, and the alternatives the other norms open."""

    always: tuple[Constraint, ...]
    alternatives: tuple[tuple[Constraint, ...], ...]  # at least one (possibly empty)
    norms: tuple[Iri, ...]  # every norm that was applied, sorted


def plan_norms(
    knowledge: soho.CellKnowledge,
    task: soho.Task,
    *,
    max_alternatives: int,
) -> NormPlan:
    """Check the norms of a conjunctive `task` and return the relations they imply."""
    children = set(task.constituents)
    norms = _own_norms(knowledge, task)
    graph: nx.DiGraph = nx.DiGraph()
    graph.add_nodes_from(sorted(children))
    always: list[Constraint] = []
    choices: list[list[tuple[Constraint, ...]]] = []
    for norm in norms:
        _check_members(norm, task, children)
        if norm.kind is soho.NormKind.PRECEDENCE:
            first, second = norm.tasks
            graph.add_edge(first, second, norm=norm.iri)
            always.append(Constraint(RelationKind.BEFORE, first, second, (ANY_DISTANCE,), norm.iri))
    _check_precedence_cycles(graph, task)
    others = [n for n in norms if n.kind is not soho.NormKind.PRECEDENCE]
    if not others:
        return NormPlan(tuple(always), ((),), tuple(n.iri for n in norms))
    closure = nx.transitive_closure_dag(graph)
    for norm in others:
        if norm.kind is soho.NormKind.SEQUENTIAL:
            choices.append(_sequential_orders(norm, closure, task))
        elif norm.kind is soho.NormKind.PARALLEL:
            choices.append(_parallel_choices(norm, closure, graph, task))
    count = 1
    for options in choices:
        count *= len(options)
    if count > max_alternatives:
        raise NormError(
            f"the sequential and parallel norms of {short(task.iri)} open {count} alternative "
            f"orderings, more than the limit of {max_alternatives}",
            hint="add precedence norms that fix some of the orders, or raise "
            "CompileOptions.max_norm_alternatives",
            iris=(task.iri, *(n.iri for n in norms if n.kind is not soho.NormKind.PRECEDENCE)),
        )
    alternatives = [
        combo
        for combo in (
            tuple(c for part in product for c in part) for product in itertools.product(*choices)
        )
        if _consistent(graph, combo)
    ]
    if not alternatives:
        raise NormError(
            f"the sequential and parallel norms of {short(task.iri)} contradict each other: "
            "every choice of orders closes a cycle",
            hint="remove one of the norms " + ", ".join(n.iri for n in norms),
            iris=(task.iri, *(n.iri for n in norms)),
        )
    return NormPlan(tuple(always), tuple(dict.fromkeys(alternatives)), tuple(n.iri for n in norms))


def report_ignored_norms(
    knowledge: soho.CellKnowledge, task: soho.Task, diagnostics: list[CompileDiagnostic]
) -> None:
    """Say that norms describing a disjunctive or simple task have no effect."""
    for norm in _own_norms(knowledge, task):
        if (
            task.kind is soho.TaskKind.SIMPLE
            and norm.kind is soho.NormKind.PRECEDENCE
            and (task.modality is soho.InteractionModality.SEQUENTIAL)
        ):
            continue  # orders the two functions of a sequential HRC task
        diagnostics.append(
            CompileDiagnostic(
                Severity.WARNING,
                DiagnosticCode.NORM_IGNORED,
                f"norm {short(norm.iri)} describes {task.kind.value} task {short(task.iri)}, "
                "whose constituents never run together; it is ignored",
                (norm.iri, task.iri),
                hint=f"attach {norm.iri} to the conjunctive task whose constituents it orders",
            )
        )


def _own_norms(knowledge: soho.CellKnowledge, task: soho.Task) -> list[soho.Norm]:
    found = []
    for iri in sorted(set(task.norms)):
        norm = knowledge.norms.get(iri)
        # Modality individuals and other norm kinds describe tasks too; only operative
        # constraints whose parent is this task apply (the knowledge base keeps a shared
        # norm on its first task and warns).
        if norm is not None and norm.parent == task.iri:
            found.append(norm)
    return found


def _check_members(norm: soho.Norm, task: soho.Task, children: set[Iri]) -> None:
    if norm.kind is soho.NormKind.PRECEDENCE and len(norm.tasks) != 2:
        named = ", ".join(short(t) for t in norm.tasks) or "no task"
        raise NormError(
            f"precedence norm {short(norm.iri)} of {short(task.iri)} is dangling: it names "
            f"{named}, but needs both isFirstTask and isSecondTask",
            hint=f"give {norm.iri} exactly one soho:isFirstTask and one soho:isSecondTask, both "
            f"constituents of {task.iri}",
            iris=(norm.iri, task.iri, *norm.tasks),
        )
    if norm.kind is not soho.NormKind.PRECEDENCE and len(set(norm.tasks)) < 2:
        raise NormError(
            f"{norm.kind.value} norm {short(norm.iri)} of {short(task.iri)} is dangling: it "
            f"constrains {', '.join(short(t) for t in norm.tasks) or 'no task'}, it needs two "
            "or more",
            hint=f"give {norm.iri} soho:constrains for each task it relates",
            iris=(norm.iri, task.iri, *norm.tasks),
        )
    for member in norm.tasks:
        if member not in children:
            raise NormError(
                f"norm {short(norm.iri)} describes {short(task.iri)} but names "
                f"{short(member)}, which is not a constituent of {short(task.iri)}",
                hint=f"point {norm.iri} at constituents of {task.iri}, or attach it to the task "
                f"that contains {member}",
                iris=(norm.iri, member, task.iri),
            )
    if norm.kind is soho.NormKind.PRECEDENCE and norm.tasks[0] == norm.tasks[1]:
        raise NormError(
            f"precedence norm {short(norm.iri)} orders {short(norm.tasks[0])} before itself",
            hint=f"make the isFirstTask and isSecondTask of {norm.iri} two different tasks",
            iris=(norm.iri, norm.tasks[0]),
        )


def _check_precedence_cycles(graph: nx.DiGraph, task: soho.Task) -> None:
    if nx.is_directed_acyclic_graph(graph):
        return
    edges = nx.find_cycle(graph, source=sorted(graph.nodes))
    norms = [graph.edges[u, v]["norm"] for u, v in edges]
    path = " → ".join([short(u) for u, _ in edges] + [short(edges[0][0])])
    raise CycleError(
        f"the precedence norms of {short(task.iri)} form a cycle: {path} (norms "
        f"{', '.join(short(n) for n in norms)})",
        hint=f"remove or reverse one of {', '.join(norms)}",
        iris=tuple(norms),
    )


def _sequential_orders(
    norm: soho.Norm, closure: nx.DiGraph, task: soho.Task
) -> list[tuple[Constraint, ...]]:
    members = sorted(set(norm.tasks))
    if len(members) > _MAX_SEQUENTIAL_TASKS:
        raise NormError(
            f"sequential norm {short(norm.iri)} of {short(task.iri)} constrains {len(members)} "
            f"tasks; at most {_MAX_SEQUENTIAL_TASKS} are supported",
            hint="split it, or order the tasks with precedence norms",
            iris=(norm.iri, task.iri),
        )
    orders = []
    for order in itertools.permutations(members):
        if any(closure.has_edge(b, a) for a, b in itertools.combinations(order, 2)):
            continue  # against a precedence
        orders.append(
            tuple(
                Constraint(RelationKind.BEFORE, a, b, (ANY_DISTANCE,), norm.iri)
                for a, b in itertools.pairwise(order)
                if not closure.has_edge(a, b)
            )
        )
    return orders


def _parallel_choices(
    norm: soho.Norm, closure: nx.DiGraph, graph: nx.DiGraph, task: soho.Task
) -> list[tuple[Constraint, ...]]:
    members = sorted(set(norm.tasks))
    for a, b in itertools.permutations(members, 2):
        if closure.has_edge(a, b):
            path = nx.shortest_path(graph, a, b)
            precedences = [graph.edges[u, v]["norm"] for u, v in itertools.pairwise(path)]
            raise NormError(
                f"parallel norm {short(norm.iri)} makes {short(a)} and {short(b)} overlap, but "
                f"precedence {', '.join(short(p) for p in precedences)} puts {short(a)} before "
                f"{short(b)}",
                hint=f"remove {norm.iri} or {precedences[0]}",
                iris=(norm.iri, *precedences),
            )
    return [
        tuple(
            Constraint(RelationKind.STARTS_DURING, last, other, _OVERLAP, norm.iri)
            for other in members
            if other != last
        )
        for last in members
    ]


def _consistent(precedence: nx.DiGraph, combo: tuple[Constraint, ...]) -> bool:
    graph = precedence.copy()
    overlaps = []
    for c in combo:
        if c.kind is RelationKind.BEFORE:
            graph.add_edge(c.source, c.target)
        else:
            overlaps.append((c.source, c.target))
    if not nx.is_directed_acyclic_graph(graph):
        return False
    if not overlaps:
        return True
    closure = nx.transitive_closure_dag(graph)
    return not any(closure.has_edge(a, b) or closure.has_edge(b, a) for a, b in overlaps)
