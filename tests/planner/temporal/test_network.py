"""STN reasoning: consistency and minimal networks against scipy, errors, schedules and bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse import csr_array
from scipy.sparse.csgraph import NegativeCycleError, shortest_path

from planner.temporal import (
    InconsistentNetworkError,
    TemporalError,
    TemporalNetwork,
)

INF = math.inf


@st.composite
def stns(draw: st.DrawFn) -> TemporalNetwork:
    """Random STNs on up to 8 points with integer, half-open and infinite bounds."""
    size = draw(st.integers(2, 8))
    net = TemporalNetwork(f"t{i}" for i in range(size))
    for _ in range(draw(st.integers(0, 14))):
        a, b = draw(st.lists(st.integers(0, size - 1), min_size=2, max_size=2, unique=True))
        lower = draw(st.one_of(st.just(-INF), st.integers(-6, 8)))
        upper = draw(st.one_of(st.just(INF), st.integers(-6, 8)))
        if lower > upper:
            lower, upper = upper, lower
        net.add_constraint(f"t{a}", f"t{b}", lower, upper)
    return net


def scipy_distances(net: TemporalNetwork) -> np.ndarray | None:
    """All-pairs distances by scipy's Bellman–Ford/Johnson, or None on a negative cycle."""
    n = len(net)
    dense = np.full((n, n), INF)
    for c in net.constraints:
        a, b = net.index(c.source), net.index(c.target)
        dense[a, b] = min(dense[a, b], c.upper)
        dense[b, a] = min(dense[b, a], -c.lower)
    # A sparse matrix keeps zero-weight edges as explicit entries (dense input would drop them).
    rows, cols = np.nonzero(np.isfinite(dense) & ~np.eye(n, dtype=bool))
    weights = csr_array((dense[rows, cols], (rows, cols)), shape=(n, n))
    try:
        result: np.ndarray = shortest_path(weights, method="BF", directed=True)
    except NegativeCycleError:
        return None
    return result


@settings(max_examples=300, deadline=None, derandomize=True)
@given(stns())
def test_consistency_and_minimal_network_agree_with_scipy(net: TemporalNetwork) -> None:
    expected = scipy_distances(net)
    assert net.is_consistent() == (expected is not None)
    if expected is None:
        with pytest.raises(InconsistentNetworkError) as raised:
            net.minimal_network()
        assert raised.value.cycle, "the error names the points of a negative cycle"
    else:
        np.testing.assert_array_equal(net.minimal_network().matrix, expected)


def test_negative_cycle_is_named_with_its_constraints() -> None:
    net = TemporalNetwork()
    net.add_constraint("load", "screw", 5, 10)
    net.add_constraint("screw", "inspect", 5, 10)
    net.add_constraint("load", "inspect", 0, 8)
    assert not net.is_consistent()
    with pytest.raises(InconsistentNetworkError) as raised:
        net.minimal_network()
    message = str(raised.value)
    assert set(raised.value.cycle) == {"load", "screw", "inspect"}
    assert "inspect - load ∈ [0, 8]" in message and "sums to -2" in message


def test_infinite_bounds_leave_sides_open() -> None:
    net = TemporalNetwork()
    net.add_constraint("origin", "a", 0, INF)
    net.add_constraint("a", "b", 2, 3)
    net.add_constraint("origin", "c", -INF, 4)
    bounds = net.bounds("origin")
    assert bounds["a"] == (0, INF)
    assert bounds["b"] == (2, INF)
    assert bounds["c"] == (-INF, 4)
    with pytest.raises(TemporalError, match="c may be arbitrarily early"):
        net.earliest_schedule("origin")


def test_earliest_schedule_is_consistent_and_earliest() -> None:
    net = TemporalNetwork()
    net.add_constraint("origin", "pick", 0, INF)
    net.add_constraint("pick", "place", 3, 5)
    net.add_constraint("origin", "place", 6, 20)
    schedule = net.earliest_schedule("origin")
    assert schedule == {"origin": 0, "pick": 1, "place": 6}


def test_contingent_links_count_as_requirements_in_stn_reasoning() -> None:
    net = TemporalNetwork()
    net.add_contingent("start", "end", 2, 7)
    net.add_constraint("start", "end", 0, 5)
    assert net.is_consistent()
    assert net.minimal_network().interval("start", "end") == (2, 5)


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda n: n.add_constraint("a", "b", 3, 1), "lower bound must not exceed"),
        (lambda n: n.add_constraint("a", "a", 0, 1), "two different time points"),
        (lambda n: n.add_constraint("a", "b", math.nan, 1), "not a number"),
        (lambda n: n.add_contingent("a", "b", -1, 3), "0 <= lower <= upper < inf"),
        (lambda n: n.add_contingent("a", "b", 1, INF), "finite worst case"),
        (lambda n: n.add_timepoint(""), "non-empty"),
    ],
)
def test_invalid_elements_are_refused_with_the_fix(build, message: str) -> None:
    with pytest.raises(TemporalError, match=message):
        build(TemporalNetwork())


def test_a_point_ends_at_most_one_contingent_link_and_links_form_no_cycle() -> None:
    net = TemporalNetwork()
    net.add_contingent("a", "b", 1, 2)
    with pytest.raises(TemporalError, match="already ends"):
        net.add_contingent("c", "b", 1, 2)
    net.add_contingent("b", "c", 1, 2)
    with pytest.raises(TemporalError, match="cycle of contingent links"):
        net.add_contingent("c", "a", 1, 2)


def test_copy_is_independent_and_views_are_read_only() -> None:
    net = TemporalNetwork()
    net.add_constraint("a", "b", 1, 2)
    twin = net.copy()
    twin.add_constraint("b", "c", 1, 2)
    assert net.timepoints == ("a", "b") and len(twin) == 3
    assert isinstance(net.constraints, tuple)
    with pytest.raises(ValueError, match="read-only"):
        net.minimal_network().matrix[0, 0] = 1.0


def test_unknown_points_are_reported() -> None:
    net = TemporalNetwork(["a"])
    with pytest.raises(TemporalError, match="unknown time point 'z'"):
        net.bounds("z")
