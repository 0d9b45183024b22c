"""Whether legal transitions can fill a gap on a unary timeline (the validator's own search)."""

from __future__ import annotations

import numpy as np

from planner.domain.model import StateVariable


def fillable(sv: StateVariable, before: str, after: str, gap: int, span: int) -> bool:
    """Return whether a path before → x1 → … → xk → after (k ≥ 1) of `sv`'s transitions has
    intermediate durations summing to exactly `gap` time units."""
    if gap < 0:
        return False
    values = {v.name: v for v in sv.values}
    bounds = {}
    for v in sv.values:
        upper = span if v.duration.upper is None else min(v.duration.upper, span)
        bounds[v.name] = (v.duration.lower, upper)

    def grow(sums: np.ndarray, value: str) -> np.ndarray:
        """Return the sums reachable by appending `value` to paths with totals `sums`."""
        lower, upper = bounds[value]
        counts = np.concatenate(([0], np.cumsum(sums.astype(np.int64))))
        t = np.arange(gap + 1)
        hi = np.clip(t - lower, -1, gap)  # window of earlier totals: [t − upper, t − lower]
        lo = np.clip(t - upper, 0, gap + 1)
        return (counts[hi + 1] - counts[np.minimum(lo, hi + 1)]) > 0

    start = np.zeros(gap + 1, dtype=bool)
    start[0] = True
    reach: dict[str, np.ndarray] = {}
    frontier = []
    for successor in dict.fromkeys(values[before].successor_names):
        reach[successor] = grow(start, successor)
        frontier.append(successor)
    while frontier:
        current = frontier.pop(0)
        for successor in dict.fromkeys(values[current].successor_names):
            grown = grow(reach[current], successor)
            old = reach.get(successor)
            new = grown if old is None else (old | grown)
            if old is None or bool((new != old).any()):
                reach[successor] = new
                if successor not in frontier:
                    frontier.append(successor)
    return any(after in values[x].successor_names and bool(sums[gap]) for x, sums in reach.items())
