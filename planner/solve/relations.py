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

    def d(frm: tuple[Role, Point], to: tuple[Role, Point], b: Bounds | None) -> Distance:
        if b is None:
            return Distance(frm, to, 0, 0)
        return Distance(frm, to, b.lower, b.upper)

    table: dict[RelationKind, tuple[Distance, ...]] = {
        RelationKind.MEETS: (d(_A_E, _B_S, None),),
        RelationKind.MET_BY: (d(_B_E, _A_S, None),),
        RelationKind.BEFORE: (d(_A_E, _B_S, first),),
        RelationKind.AFTER: (d(_B_E, _A_S, first),),
        RelationKind.EQUALS: (d(_A_S, _B_S, None), d(_A_E, _B_E, None)),
        RelationKind.CONTAINS: (d(_A_S, _B_S, first), d(_B_E, _A_E, second)),
        RelationKind.DURING: (d(_B_S, _A_S, first), d(_A_E, _B_E, second)),
        RelationKind.STARTS_DURING: (d(_B_S, _A_S, first), d(_A_S, _B_E, second)),
        RelationKind.ENDS_DURING: (d(_B_S, _A_E, first), d(_A_E, _B_E, second)),
        RelationKind.START_START: (d(_A_S, _B_S, first),),
        RelationKind.END_END: (d(_A_E, _B_E, first),),
    }
    return table[kind]
