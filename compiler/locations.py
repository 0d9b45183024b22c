"""Positions: binary-capacity locations as unary Free/Busy timelines, who owns a pallet's
occupancy of a position, and the human–robot risk that follows from where functions happen.

Occupancy. A pallet's stay on a position is one `<!>` (never unified) Busy token created by the
outermost conjunctive or simple task of its tree whose functions use the position (a disjunctive
task is never an owner: its rules pass the choice down). Every child of the owner whose subtree
uses the position lies DURING that token, so each function that requires the position (start and
end location of a pick-and-place) lies inside its own pallet's occupancy, by containment. Two
pallets' occupancies are distinct Busy tokens on one unary timeline, so they never overlap.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

import soho
from compiler.errors import short
from compiler.options import RiskModel
from compiler.result import CompileDiagnostic, DiagnosticCode, Severity

Iri = str


@dataclass(frozen=True, slots=True)
class LocationLine:
    """A binary location and the unary state variable of its Free/Busy states."""

    location: soho.Location
    component: str
    timeline: str


def function_locations(function: soho.Function) -> tuple[Iri, ...]:
    """Return the locations a function requires: start and end of a pick-and-place, else its own
    location (sorted, without duplicates)."""
    found = {function.start_location, function.end_location}
    if not function.is_pick_place:
        found.add(function.location)
    return tuple(sorted(loc for loc in found if loc is not None))


class Occupancy:
    """Which binary locations each task of one goal uses, and which tasks own an occupancy."""

    def __init__(
        self,
        *,
        knowledge: soho.CellKnowledge,
        binary: Mapping[Iri, LocationLine],
        order: tuple[Iri, ...],
        children: Mapping[Iri, tuple[Iri, ...]],
        locations_of: Callable[[Iri], tuple[Iri, ...]],
    ) -> None:
        tasks = knowledge.tasks
        self.diagnostics: list[CompileDiagnostic] = []
        diagnostics = self.diagnostics
        self.uses: dict[Iri, frozenset[Iri]] = {}
        for iri in reversed(order):  # children first
            found: set[Iri] = set()
            for child in children[iri]:
                if tasks[child].kind is soho.TaskKind.FUNCTION:
                    found.update(loc for loc in locations_of(child) if loc in binary)
                else:
                    found |= self.uses.get(child, frozenset())
            self.uses[iri] = frozenset(found)
        self.owned: dict[Iri, tuple[Iri, ...]] = {}
        covered_all: dict[Iri, frozenset[Iri]] = {}
        covered_any: dict[Iri, frozenset[Iri]] = {}
        parents: dict[Iri, list[Iri]] = {}
        for iri in order:
            for child in children[iri]:
                parents.setdefault(child, []).append(iri)
        for iri in order:  # parents first
            above = parents.get(iri, [])
            if above:
                every = frozenset.intersection(
                    *(covered_all[p] | frozenset(self.owned[p]) for p in above)
                )
                some = frozenset.union(*(covered_any[p] | frozenset(self.owned[p]) for p in above))
            else:
                every = some = frozenset()
            covered_all[iri], covered_any[iri] = every, some
            can_own = tasks[iri].kind in (soho.TaskKind.CONJUNCTIVE, soho.TaskKind.SIMPLE)
            mine = self.uses[iri] - some if can_own else frozenset()
            self.owned[iri] = tuple(sorted(mine, key=lambda loc: binary[loc].component))
            for loc in sorted((self.uses[iri] & some) - every):
                if can_own:
                    diagnostics.append(
                        CompileDiagnostic(
                            Severity.WARNING,
                            DiagnosticCode.OCCUPANCY_UNCOVERED,
                            f"{short(iri)} uses {short(loc)} both inside and outside a task "
                            f"that reserves {short(loc)} for its pallet; on the paths outside, "
                            "another pallet may share the position",
                            (iri, loc),
                            hint=f"reach {iri} only from tasks that use {loc} as a whole, or "
                            "split it per context",
                        )
                    )

    def users(self, children: Iterable[Iri], location: Iri) -> tuple[int, ...]:
        """Return the indices of the children that use `location`."""
        return tuple(i for i, c in enumerate(children) if location in self.uses.get(c, ()))


def risk_between(
    human: Sequence[Iri],
    robot: Sequence[Iri],
    poses: Mapping[Iri, soho.Pose],
    model: RiskModel,
) -> float:
    """Return the collision weight of a human and a robot function overlapping in time, given
    the locations each requires (see `RiskModel`)."""
    if set(human) & set(robot):
        return model.shared
    distances = [
        _distance(poses[x], poses[y]) for x in human for y in robot if x in poses and y in poses
    ]
    if not distances or model.radius_m <= 0:
        return 0.0
    d = min(distances)
    if d >= model.radius_m:
        return 0.0
    return round(model.neighbour * (1.0 - d / model.radius_m), 6)


def _distance(a: soho.Pose, b: soho.Pose) -> float:
    p, q = a.position, b.position
    return math.dist((p.x, p.y, p.z), (q.x, q.y, q.z))
