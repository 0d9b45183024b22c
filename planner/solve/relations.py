"""The distance constraints each DDL relation stands for (DDL.md §1.3, PLATINUm's TemporalFacade).

`A REL B` puts A (the relation's source, or the rule's trigger) in the reference role and B in
the target role. Each relation becomes constraints `lower ≤ t[y] − t[x] ≤ upper` between the
start (`START`) and end (`END`) points of A and B; `upper=None` is unbounded.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from planner.domain.model import Bounds, RelationKind


class Point(Enum):
    """Which time point of a token."""

    START = "start"
    END = "end"


class Role(Enum):
    """Which side of a relation."""

    A = "reference"
    B = "target"


@dataclass(frozen=True, slots=True)
class Distance:
    """`lower ≤ t[to] − t[frm] ≤ upper` between a point of A or B and a point of A or B."""

    frm: tuple[Role, Point]
    to: tuple[Role, Point]
    lower: int
    upper: int | None


_A_S, _A_E = (Role.A, Point.START), (Role.A, Point.END)
_B_S, _B_E = (Role.B, Point.START), (Role.B, Point.END)


def distances(kind: RelationKind, bounds: tuple[Bounds, ...]) -> tuple[Distance, ...]:
    """Return the distance constraints of `A kind bounds… B`; raise KeyError if unsupported."""
    first = bounds[0] if bounds else None
    second = bounds[1] if len(bounds) > 1 else None
    return tuple(
        Distance(frm, to, 0, 0) if which == 0 or b is None else Distance(frm, to, b.lower, b.upper)
        for frm, to, which in _TABLE[kind]
        for b in ((None, first, second)[which],)
    )


#: Per relation kind: (from point, to point, which bounds: 0 none (exactly 0), 1 first, 2 second).
_TABLE: dict[RelationKind, tuple[tuple[tuple[Role, Point], tuple[Role, Point], int], ...]] = {
    RelationKind.MEETS: ((_A_E, _B_S, 0),),
    RelationKind.MET_BY: ((_B_E, _A_S, 0),),
    RelationKind.BEFORE: ((_A_E, _B_S, 1),),
    RelationKind.AFTER: ((_B_E, _A_S, 1),),
    RelationKind.EQUALS: ((_A_S, _B_S, 0), (_A_E, _B_E, 0)),
    RelationKind.CONTAINS: ((_A_S, _B_S, 1), (_B_E, _A_E, 2)),
    RelationKind.DURING: ((_B_S, _A_S, 1), (_A_E, _B_E, 2)),
    RelationKind.STARTS_DURING: ((_B_S, _A_S, 1), (_A_S, _B_E, 2)),
    RelationKind.ENDS_DURING: ((_B_S, _A_E, 1), (_A_E, _B_E, 2)),
    RelationKind.START_START: ((_A_S, _B_S, 1),),
    RelationKind.END_END: ((_A_E, _B_E, 1),),
}
