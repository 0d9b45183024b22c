"""Temporal relations as distance constraints between token start and end points.

`A REL B` (A the source, B the target) means, for each `PointConstraint(frm, to, lower, upper)`,
`lower <= t[to] - t[frm] <= upper`, with PLATINUm's semantics (the same table as the planner's,
written out again here so the executive shares no code with the solver).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

from planner.domain.model import Bounds, RelationKind


class End(StrEnum):
    """Which end of a token a time point is."""

    START = "start"
    END = "end"


@dataclass(frozen=True, slots=True)
class PointConstraint:
    """`lower <= t[to] - t[frm] <= upper` between ends of source (A) and target (B)."""

    frm: tuple[str, End]  # ("A" | "B", end)
    to: tuple[str, End]
    lower: float
    upper: float


def _ub(bounds: Bounds) -> float:
    return math.inf if bounds.upper is None else float(bounds.upper)


def point_constraints(
    kind: RelationKind, bounds: tuple[Bounds, ...]
) -> tuple[PointConstraint, ...]:
    """Return the distance constraints of `A kind bounds B`; ValueError for unsupported kinds."""
    s, e = End.START, End.END
    a_s, a_e, b_s, b_e = ("A", s), ("A", e), ("B", s), ("B", e)

    def c(frm: tuple[str, End], to: tuple[str, End], b: Bounds) -> PointConstraint:
        return PointConstraint(frm, to, float(b.lower), _ub(b))

    zero = Bounds(0, 0)
    match kind:
        case RelationKind.MEETS:
            return (c(a_e, b_s, zero),)
        case RelationKind.MET_BY:
            return (c(b_e, a_s, zero),)
        case RelationKind.BEFORE:
            return (c(a_e, b_s, bounds[0]),)
        case RelationKind.AFTER:
            return (c(b_e, a_s, bounds[0]),)
        case RelationKind.EQUALS:
            return (c(a_s, b_s, zero), c(a_e, b_e, zero))
        case RelationKind.CONTAINS:
            return (c(a_s, b_s, bounds[0]), c(b_e, a_e, bounds[1]))
        case RelationKind.DURING:
            return (c(b_s, a_s, bounds[0]), c(a_e, b_e, bounds[1]))
        case RelationKind.STARTS_DURING:
            return (c(b_s, a_s, bounds[0]), c(a_s, b_e, bounds[1]))
        case RelationKind.ENDS_DURING:
            return (c(b_s, a_e, bounds[0]), c(a_e, b_e, bounds[1]))
        case RelationKind.START_START:
            return (c(a_s, b_s, bounds[0]),)
        case RelationKind.END_END:
            return (c(a_e, b_e, bounds[0]),)
    raise ValueError(f"relation {kind.value} has no meaning for the planner or the executive")


def single_pair_relation(frm: End, to: End) -> RelationKind | None:
    """Return the relation `X REL [l, u] Y` meaning exactly `l <= t[Y.to] - t[X.frm] <= u`.

    None for start → end pairs, which no single-range relation expresses.
    """
    if frm is End.START and to is End.START:
        return RelationKind.START_START
    if frm is End.END and to is End.END:
        return RelationKind.END_END
    if frm is End.END and to is End.START:
        return RelationKind.BEFORE
    return None
