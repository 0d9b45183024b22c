"""The relation table: each relation's distance constraints, checked against its meaning."""

from __future__ import annotations

import pytest

from planner.domain.model import Bounds, RelationKind
from planner.executive.relations import End, point_constraints, single_pair_relation

A_S, A_E, B_S, B_E = ("A", End.START), ("A", End.END), ("B", End.START), ("B", End.END)


def holds(
    kind: RelationKind, bounds: tuple[Bounds, ...], a: tuple[float, float], b: tuple[float, float]
) -> bool:
    times = {A_S: a[0], A_E: a[1], B_S: b[0], B_E: b[1]}
    return all(
        pc.lower <= times[pc.to] - times[pc.frm] <= pc.upper
        for pc in point_constraints(kind, bounds)
    )


ANY = Bounds(0, None)


@pytest.mark.parametrize(
    ("kind", "bounds", "a", "b", "expected"),
    [
        (RelationKind.MEETS, (), (0, 5), (5, 9), True),
        (RelationKind.MEETS, (), (0, 5), (6, 9), False),
        (RelationKind.MET_BY, (), (5, 9), (0, 5), True),
        (RelationKind.BEFORE, (Bounds(2, 4),), (0, 5), (8, 9), True),
        (RelationKind.BEFORE, (Bounds(2, 4),), (0, 5), (10, 12), False),
        (RelationKind.AFTER, (ANY,), (8, 9), (0, 5), True),
        (RelationKind.AFTER, (ANY,), (0, 5), (8, 9), False),
        (RelationKind.EQUALS, (), (1, 4), (1, 4), True),
        (RelationKind.CONTAINS, (ANY, ANY), (0, 10), (2, 8), True),
        (RelationKind.CONTAINS, (ANY, ANY), (2, 8), (0, 10), False),
        (RelationKind.DURING, (ANY, ANY), (2, 8), (0, 10), True),
        (RelationKind.STARTS_DURING, (ANY, ANY), (3, 20), (0, 10), True),
        (RelationKind.STARTS_DURING, (ANY, ANY), (11, 20), (0, 10), False),
        (RelationKind.ENDS_DURING, (ANY, ANY), (-5, 4), (0, 10), True),
        (RelationKind.START_START, (Bounds(0, 1),), (0, 5), (1, 9), True),
        (RelationKind.END_END, (Bounds(0, 0),), (0, 5), (1, 5), True),
    ],
)
def test_relations_mean_what_ddl_says(
    kind: RelationKind,
    bounds: tuple[Bounds, ...],
    a: tuple[float, float],
    b: tuple[float, float],
    expected: bool,
) -> None:
    assert holds(kind, bounds, a, b) is expected


def test_relations_the_planner_rejects_are_rejected_here_too() -> None:
    with pytest.raises(ValueError, match="OVERLAPS"):
        point_constraints(RelationKind.OVERLAPS, (ANY,))


def test_single_pair_relations_express_exactly_one_distance() -> None:
    assert single_pair_relation(End.START, End.START) is RelationKind.START_START
    assert single_pair_relation(End.END, End.END) is RelationKind.END_END
    assert single_pair_relation(End.END, End.START) is RelationKind.BEFORE
    assert single_pair_relation(End.START, End.END) is None
    for frm, to in ((End.START, End.START), (End.END, End.END), (End.END, End.START)):
        kind = single_pair_relation(frm, to)
        assert kind is not None
        (pc,) = point_constraints(kind, (Bounds(3, 7),))
        assert (pc.frm, pc.to, pc.lower, pc.upper) == (("A", frm), ("B", to), 3, 7)
