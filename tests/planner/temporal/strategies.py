"""Hypothesis strategies: tiny plan-like STNUs with integer bounds, as `Spec` and as networks."""

from __future__ import annotations

import math

from hypothesis import strategies as st

from planner.temporal import TemporalNetwork
from tests.planner.temporal.brute_force import Spec, as_lists

HORIZON = 12


@st.composite
def specs(draw: st.DrawFn) -> Spec:
    """Draw an origin, 1–4 controllable points, 1–3 contingent links (chains allowed), requirements.

    Half of the requirements tie a contingent end to a controllable point, where reacting to the
    observed end matters; every point lies within [0, HORIZON] of the origin.
    """
    controllable = draw(st.integers(1, 4))
    links_count = draw(st.integers(1, 3 if controllable < 4 else 2))
    size = 1 + controllable + links_count
    links: list[tuple[int, int, int, int]] = []
    for j in range(links_count):
        end = 1 + controllable + j
        activation = draw(
            st.sampled_from([*range(1 + controllable), *range(1 + controllable, end)])
        )
        lower = draw(st.integers(1, 3))
        links.append((activation, end, lower, lower + draw(st.integers(0, 3))))
    requirements: list[tuple[int, int, float, float]] = []
    ends = [end for _, end, _, _ in links]
    for _ in range(draw(st.integers(1, 4))):
        if draw(st.booleans()):
            x, y = draw(st.sampled_from(ends)), draw(st.integers(1, controllable))
            if draw(st.integers(0, 9)) < 3:
                x, y = y, x
        else:
            x, y = draw(st.lists(st.integers(0, size - 1), min_size=2, max_size=2, unique=True))
        lower: float = -math.inf if draw(st.integers(0, 19)) < 3 else draw(st.integers(-3, 4))
        base = lower if lower > -math.inf else draw(st.integers(-3, 4))
        upper: float = math.inf if draw(st.integers(0, 4)) == 0 else base + draw(st.integers(0, 7))
        requirements.append((x, y, lower, upper))
    requirements += [(0, p, 0, HORIZON) for p in range(1, size)]
    return Spec(size, tuple(links), tuple(requirements), HORIZON)


def network_of(spec: Spec) -> TemporalNetwork:
    """Build the `TemporalNetwork` a spec describes."""
    names, requirements = as_lists(spec)
    net = TemporalNetwork(names)
    for activation, end, lower, upper in spec.links:
        net.add_contingent(names[activation], names[end], lower, upper)
    for source, target, lower, upper in requirements:
        net.add_constraint(source, target, lower, upper)
    return net
