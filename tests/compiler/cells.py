"""A catalogue of small cells, built as soho.CellKnowledge directly (no reasoner), for the
compiler's unit tests; each named cell states what compiling it must give."""

from __future__ import annotations

import statistics
from collections.abc import Sequence
from dataclasses import replace

import soho

NS = "https://example.org/cell#"


def iri(name: str) -> str:
    """Return the test namespace IRI of a local name."""
    return NS + name


class CellBuilder:
    """Builds a CellKnowledge from a few declarative calls (local names everywhere)."""

    def __init__(self) -> None:
        self.tasks: dict[str, soho.Task] = {}
        self.functions: dict[str, soho.Function] = {}
        self.norms: dict[str, soho.Norm] = {}
        self.goals: list[soho.Goal] = []
        self.methods: dict[str, soho.Method] = {}
        self.agents: dict[str, soho.Agent] = {}
        self.workers: list[soho.WorkerProfile] = []
        self.locations: list[soho.Location] = []

    # --- places and agents ----------------------------------------------------------------
    def location(
        self, name: str, *, binary: bool = True, at: tuple[float, float, float] = (0, 0, 0)
    ) -> CellBuilder:
        self.locations.append(
            soho.Location(
                iri(name),
                name,
                name,
                1 if binary else 10,
                binary,
                soho.Pose(soho.Vector3(*at)),
            )
        )
        return self

    def robot(self, name: str) -> CellBuilder:
        self.agents[name] = soho.Agent(iri(name), name, soho.AgentKind.ROBOT, (), ())
        return self

    def worker(
        self,
        name: str,
        expertise: soho.Expertise | None,
        *,
        records: dict[str, Sequence[float]] | None = None,
        handedness: soho.Handedness = soho.Handedness.RIGHT,
        label: str | None = None,
    ) -> CellBuilder:
        self.agents[name] = soho.Agent(iri(name), label or name, soho.AgentKind.HUMAN, (), ())
        stats = tuple(
            soho.FunctionStatistics(
                iri(f),
                len(ds),
                statistics.fmean(ds),
                statistics.stdev(ds) if len(ds) > 1 else 0.0,
                1.0,
            )
            for f, ds in sorted((records or {}).items())
        )
        self.workers.append(
            soho.WorkerProfile(
                iri(name),
                label or name,
                expertise,
                soho.Preferences(handedness=handedness),
                (),
                stats,
            )
        )
        return self

    # --- functions and tasks --------------------------------------------------------------
    def function(
        self,
        name: str,
        *,
        by: Sequence[str],
        duration: float | None = 10.0,
        uncertainty: float | None = 2.0,
        at: str | None = None,
        start: str | None = None,
        end: str | None = None,
        min_expertise: soho.Expertise | None = None,
        classes: tuple[str, ...] = (),
    ) -> CellBuilder:
        performers = tuple(
            soho.Performer(iri(a), self.agents[a].kind, soho.Provenance.ASSERTED) for a in by
        )
        self.functions[iri(name)] = soho.Function(
            iri=iri(name),
            name=name,
            procedure_name=name.replace("_", "-"),
            description=None,
            classes=classes,
            duration=duration,
            duration_uncertainty=uncertainty,
            performers=performers,
            location=None if at is None else iri(at),
            start_location=None if start is None else iri(start),
            end_location=None if end is None else iri(end),
            min_expertise=min_expertise,
        )
        self.tasks[iri(name)] = soho.Task(iri(name), name, soho.TaskKind.FUNCTION, ())
        return self

    def simple(
        self,
        name: str,
        *functions: str,
        modality: soho.InteractionModality = soho.InteractionModality.INDEPENDENT,
    ) -> CellBuilder:
        return self._task(name, soho.TaskKind.SIMPLE, functions, modality=modality)

    def conjunctive(self, name: str, *children: str) -> CellBuilder:
        return self._task(name, soho.TaskKind.CONJUNCTIVE, children)

    def disjunctive(self, name: str, *children: str) -> CellBuilder:
        return self._task(name, soho.TaskKind.DISJUNCTIVE, children)

    def _task(
        self,
        name: str,
        kind: soho.TaskKind,
        children: Sequence[str],
        modality: soho.InteractionModality | None = None,
    ) -> CellBuilder:
        self.tasks[iri(name)] = soho.Task(
            iri(name), name, kind, tuple(sorted(iri(c) for c in children)), modality=modality
        )
        return self

    def precedence(self, name: str, parent: str, first: str, second: str) -> CellBuilder:
        return self._norm(name, soho.NormKind.PRECEDENCE, parent, (first, second))

    def sequential(self, name: str, parent: str, *tasks: str) -> CellBuilder:
        return self._norm(name, soho.NormKind.SEQUENTIAL, parent, tasks)

    def parallel(self, name: str, parent: str, *tasks: str) -> CellBuilder:
        return self._norm(name, soho.NormKind.PARALLEL, parent, tasks)

    def _norm(
        self, name: str, kind: soho.NormKind, parent: str, tasks: Sequence[str]
    ) -> CellBuilder:
        self.norms[iri(name)] = soho.Norm(
            iri(name), kind, iri(parent), tuple(iri(t) for t in tasks)
        )
        task = self.tasks[iri(parent)]
        self.tasks[iri(parent)] = replace(task, norms=(*task.norms, iri(name)))
        return self

    def goal(self, name: str, *roots: str, label: str | None = None) -> CellBuilder:
        method = f"method_{name}"
        self.methods[iri(method)] = soho.Method(
            iri(method), method, iri(name), tuple(iri(r) for r in roots)
        )
        self.goals.append(soho.Goal(iri(name), name, label, (iri(method),)))
        return self

    def build(self) -> soho.CellKnowledge:
        return soho.CellKnowledge(
            goals=tuple(self.goals),
            methods=dict(self.methods),
            tasks=dict(self.tasks),
            functions=dict(self.functions),
            norms=dict(self.norms),
            agents=tuple(self.agents.values()),
            workers=tuple(self.workers),
            locations=tuple(self.locations),
            objects=(),
            instructions=(),
            reasoner=soho.ReasonerInfo("none", None, False, 0.0),
        )


def station(**worker_records: dict[str, Sequence[float]]) -> CellBuilder:
    """A two-stage station: a worker places the piece on p1 (from p0), then the worker or the
    robot screws it there; the worker finishes by moving it to p2.

    Workers: `novice` and `expert` (records as given), `nobody` (novice without records).
    Goal `job` (label "J1") → method → conjunctive `job_task` (place → screw → finish), where
    `screw` is disjunctive (`screw_worker` | `screw_robot`).
    """
    builder = (
        CellBuilder()
        .location("p0", at=(0.0, 0.0, 0.0))
        .location("p1", at=(0.8, 0.0, 0.0))
        .location("p2", at=(1.6, 0.0, 0.0))
        .location("box", binary=False, at=(0.8, 0.5, 0.0))
        .robot("r1")
    )
    for name, expertise in (
        ("novice", soho.Expertise.NOVICE),
        ("expert", soho.Expertise.EXPERT),
        ("nobody", soho.Expertise.NOVICE),
    ):
        builder.worker(name, expertise, records=worker_records.get(name))
    people = ("novice", "expert", "nobody")
    return (
        builder.function("f_place", by=people, duration=20, uncertainty=4, start="p0", end="p1")
        .function("f_screw_h", by=people, duration=30, uncertainty=6, at="p1")
        .function("f_screw_r", by=("r1",), duration=25, uncertainty=2, at="p1")
        .function("f_finish", by=people, duration=15, uncertainty=3, start="p1", end="p2")
        .simple("place", "f_place")
        .simple("screw_worker", "f_screw_h")
        .simple("screw_robot", "f_screw_r")
        .disjunctive("screw", "screw_worker", "screw_robot")
        .simple("finish", "f_finish")
        .conjunctive("job_task", "place", "screw", "finish")
        .precedence("n_place_screw", "job_task", "place", "screw")
        .precedence("n_screw_finish", "job_task", "screw", "finish")
        .goal("job", "job_task", label="J1")
    )
