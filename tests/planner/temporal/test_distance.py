"""All-pairs shortest paths: vectorised Floyd–Warshall and the O(n²) incremental update."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from planner.temporal.distance import floyd_warshall, tighten


def reference_apsp(weights: np.ndarray) -> np.ndarray:
    """Plain triple-loop Floyd–Warshall."""
    d = weights.copy()
    n = len(d)
    for k in range(n):
        for i in range(n):
            for j in range(n):
                d[i, j] = min(d[i, j], d[i, k] + d[k, j])
    return d


nonnegative = arrays(
    np.float64,
    st.tuples(st.integers(1, 7)).map(lambda s: (s[0], s[0])),
    elements=st.one_of(st.just(math.inf), st.integers(0, 9).map(float)),
)


def with_zero_diagonal(matrix: np.ndarray) -> np.ndarray:
    out = matrix.copy()
    np.fill_diagonal(out, 0.0)
    return out


@settings(max_examples=200, deadline=None, derandomize=True)
@given(nonnegative)
def test_vectorised_floyd_warshall_matches_the_triple_loop(matrix: np.ndarray) -> None:
    weights = with_zero_diagonal(matrix)
    np.testing.assert_array_equal(floyd_warshall(weights), reference_apsp(weights))


@settings(max_examples=200, deadline=None, derandomize=True)
@given(nonnegative, st.data())
def test_incremental_tightening_equals_recomputing(matrix: np.ndarray, data: st.DataObject) -> None:
    weights = with_zero_diagonal(matrix)
    n = len(weights)
    i = data.draw(st.integers(0, n - 1))
    j = data.draw(st.integers(0, n - 1))
    w = float(data.draw(st.integers(-5, 5)))
    distances = floyd_warshall(weights)
    updated = distances.copy()
    consistent = tighten(updated, i, j, w)
    weights[i, j] = min(weights[i, j], w)
    recomputed = floyd_warshall(weights)
    assert consistent == bool(np.min(np.diagonal(recomputed)) >= 0)
    if consistent:
        np.testing.assert_array_equal(updated, recomputed)
    else:
        np.testing.assert_array_equal(updated, distances)
