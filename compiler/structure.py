"""The task DAG of the requested goals (`dul:hasConstituent`), checked, and its hierarchy levels.

Levels are the original generator's: a task's level is the length of the longest path to it from
a root task of the goal's methods (roots are level 0); functions are not levels, they live on the
agents' timelines. Each goal gets its own levels, so a task shared by two goals appears in both.
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import networkx as nx

import soho
from compiler.errors import CycleError, StructureError, short

Iri = str


@dataclass(frozen=True, slots=True)
class GoalStructure:
    """One goal's methods, its tasks in a deterministic topological order, and their levels."""

    goal: soho.Goal
    methods: tuple[soho.Method, ...]  # sorted by IRI
    order: tuple[Iri, ...]  # non-function tasks, parents before children, ties by IRI
    levels: Mapping[Iri, int]
    functions: tuple[Iri, ...]  # every function reachable from the goal, sorted

    @property
    def level_count(self) -> int:
        """Return the number of hierarchy levels (0 when the goal has no task)."""
        return 1 + max(self.levels.values(), default=-1)

    def tasks_at(self, level: int) -> tuple[Iri, ...]:
        """Return the tasks of one level, sorted by IRI."""
        return tuple(sorted(t for t, lv in self.levels.items() if lv == level))


class TaskGraph:
    """The hasConstituent DAG over every task and function reachable from some goals."""

    def __init__(self, knowledge: soho.CellKnowledge, goals: Sequence[soho.Goal]) -> None:
        self.knowledge = knowledge
        self.graph: nx.DiGraph = nx.DiGraph()
        self._roots: dict[Iri, tuple[soho.Method, ...]] = {}
        for goal in sorted(goals, key=lambda g: g.iri):
            self._roots[goal.iri] = self._methods(goal)
        self._build()
        self._check_acyclic()

    # --- construction ---------------------------------------------------------------------
    def _methods(self, goal: soho.Goal) -> tuple[soho.Method, ...]:
        if not goal.methods:
            raise StructureError(
                f"goal {short(goal.iri)} has no production method",
                hint=f"add a soho:ProductionMethod as a dul:hasConstituent of {goal.iri}",
                iris=(goal.iri,),
            )
        methods = []
        for iri in sorted(goal.methods):
            method = self.knowledge.methods.get(iri)
            if method is None:
                raise StructureError(
                    f"goal {short(goal.iri)} names method {short(iri)}, which the knowledge "
                    "base does not describe",
                    hint=f"type {iri} soho:ProductionMethod or remove it from the goal",
                    iris=(goal.iri, iri),
                )
            if not method.tasks:
                raise StructureError(
                    f"method {short(iri)} of goal {short(goal.iri)} has no task",
                    hint=f"add its root task as a dul:hasConstituent of {iri}",
                    iris=(iri,),
                )
            methods.append(method)
        return tuple(methods)

    def _build(self) -> None:
        tasks = self.knowledge.tasks
        pending: list[tuple[Iri, Iri]] = []
        for methods in self._roots.values():
            for method in methods:
                pending.extend((method.iri, t) for t in method.tasks)
        seen: set[Iri] = set()
        # Iterative depth-first walk; nodes and edges are added in sorted order so every
        # networkx traversal below is deterministic.
        pending.sort(reverse=True)
        while pending:
            parent, iri = pending.pop()
            task = tasks.get(iri)
            if task is None:
                raise StructureError(
                    f"{short(parent)} has constituent {short(iri)}, which is neither a task nor "
                    "a function of the knowledge base",
                    hint=f"type {iri} (e.g. soho:IndependentHRCTask, soho:Function) or remove "
                    f"it from {parent}",
                    iris=(parent, iri),
                )
            self._check_child(parent, task)
            if parent in tasks:
                self.graph.add_edge(parent, iri)
            else:
                self.graph.add_node(iri)
            if iri in seen:
                continue
            seen.add(iri)
            if task.kind is soho.TaskKind.FUNCTION:
                if iri not in self.knowledge.functions:
                    raise StructureError(
                        f"function {short(iri)} is not described (no duration, no performers)",
                        hint=f"type {iri} soho:HumanFunction or soho:RobotFunction",
                        iris=(iri,),
                    )
                continue
            if not task.constituents:
                raise StructureError(
                    f"task {short(iri)} ({task.kind.value}) has no constituents",
                    hint=f"add its subtasks or functions as dul:hasConstituent of {iri}",
                    iris=(iri,),
                )
            pending.extend((iri, c) for c in sorted(task.constituents, reverse=True))

    def _check_child(self, parent: Iri, task: soho.Task) -> None:
        parent_task = self.knowledge.tasks.get(parent)
        if parent_task is None:  # a method
            if task.kind is soho.TaskKind.FUNCTION:
                raise StructureError(
                    f"method {short(parent)} has function {short(task.iri)} as a root task",
                    hint=f"wrap {task.iri} in a soho:IndependentHRCTask and make that the "
                    "method's constituent",
                    iris=(parent, task.iri),
                )
            return
        if parent_task.kind is soho.TaskKind.SIMPLE and task.kind is not soho.TaskKind.FUNCTION:
            raise StructureError(
                f"simple task {short(parent)} has {short(task.iri)} ({task.kind.value}) as a "
                "constituent; simple tasks hold functions only",
                hint=f"make {parent} a soho:ConjunctiveComplexTask or move {task.iri} up",
                iris=(parent, task.iri),
            )
        if parent_task.kind in (soho.TaskKind.CONJUNCTIVE, soho.TaskKind.DISJUNCTIVE) and (
            task.kind is soho.TaskKind.FUNCTION
        ):
            raise StructureError(
                f"function {short(task.iri)} is a direct constituent of complex task "
                f"{short(parent)}; complex tasks hold tasks, and functions belong to simple tasks",
                hint=f"wrap {task.iri} in a soho:IndependentHRCTask (with the object it works "
                f"on) and make that the constituent of {parent}",
                iris=(parent, task.iri),
            )

    def _check_acyclic(self) -> None:
        if nx.is_directed_acyclic_graph(self.graph):
            return
        for start in sorted(self.graph.nodes):
            try:
                edges = nx.find_cycle(self.graph, source=start)
            except nx.NetworkXNoCycle:
                continue
            cycle = [u for u, _ in edges] + [edges[0][0]]
            raise CycleError(
                "the task tree has a cycle: " + " → ".join(short(i) for i in cycle),
                hint=f"remove the dul:hasConstituent from {cycle[-2]} to {cycle[-1]} (a task "
                "cannot contain itself)",
                iris=tuple(dict.fromkeys(cycle)),
            )

    # --- queries ------------------------------------------------------------------------
    def topological_order(self) -> tuple[Iri, ...]:
        """Return every node, parents before children, ties broken by IRI."""
        return tuple(topological(self.graph.nodes, self.graph.succ))

    def children(self, iri: Iri) -> tuple[Iri, ...]:
        """Return a task's constituents, sorted by IRI."""
        return tuple(sorted(self.graph.successors(iri)))

    def parents(self, iri: Iri) -> tuple[Iri, ...]:
        """Return the tasks that have `iri` as a constituent, sorted by IRI."""
        return tuple(sorted(self.graph.predecessors(iri)))

    def methods(self, goal: Iri) -> tuple[soho.Method, ...]:
        """Return a goal's methods, sorted by IRI."""
        return self._roots[goal]

    def structure(self, goal: soho.Goal) -> GoalStructure:
        """Return the goal's tasks in topological order with their levels."""
        methods = self._roots[goal.iri]
        roots = sorted({t for m in methods for t in m.tasks})
        reachable = set(roots)
        for root in roots:
            reachable |= nx.descendants(self.graph, root)
        tasks = self.knowledge.tasks
        order = [
            iri
            for iri in topological(reachable, self.graph.succ)
            if tasks[iri].kind is not soho.TaskKind.FUNCTION
        ]
        levels: dict[Iri, int] = dict.fromkeys(roots, 0)
        for iri in order:
            level = levels.setdefault(iri, 0)
            for child in self.graph.succ[iri]:
                if tasks[child].kind is not soho.TaskKind.FUNCTION:
                    levels[child] = max(levels.get(child, 0), level + 1)
        return GoalStructure(
            goal=goal,
            methods=methods,
            order=tuple(order),
            levels=levels,
            functions=tuple(
                sorted(i for i in reachable if tasks[i].kind is soho.TaskKind.FUNCTION)
            ),
        )


def topological(nodes: Iterable[Iri], successors: Mapping[Iri, Iterable[Iri]]) -> list[Iri]:
    """Return `nodes` parents first, ties broken by IRI (Kahn's algorithm with a heap), over
    the edges among them; O(n log n + e)."""
    members = set(nodes)
    indegree = dict.fromkeys(members, 0)
    for node in members:
        for child in successors[node]:
            if child in members:
                indegree[child] += 1
    ready = [n for n, d in indegree.items() if d == 0]
    heapq.heapify(ready)
    order = []
    while ready:
        node = heapq.heappop(ready)
        order.append(node)
        for child in successors[node]:
            if child in members:
                indegree[child] -= 1
                if indegree[child] == 0:
                    heapq.heappush(ready, child)
    return order
