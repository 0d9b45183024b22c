"""Temporal networks with uncertainty: consistency, controllability and dispatching.

A plan's time points and constraints form an STNU (`TemporalNetwork`): requirement constraints
the planner must meet and contingent links whose durations the person (nature) chooses. The
checks say which guarantee a plan has, strongest first: strong, dynamic, pseudo, none.

Semantics of dynamic controllability are Morris's: an execution strategy may react to a
contingent end at the very instant it is observed (a robot may start exactly when the person's
task ends). Contingent lower bounds of 0 are accepted; the brute-force cross-check covers lower
bounds >= 1, where one instant holds a single observe-then-react round.
"""

from planner.temporal.dispatch import Dispatcher
from planner.temporal.distance import DistanceMatrix
from planner.temporal.dynamic import check_dynamic_controllability
from planner.temporal.errors import (
    DispatchError,
    InconsistentNetworkError,
    NotControllableError,
    ObservationOutOfBoundsError,
    TemporalError,
)
from planner.temporal.network import Constraint, Contingent, TemporalNetwork, Time
from planner.temporal.results import (
    Controllability,
    ControllabilityResult,
    DispatchableNetwork,
    EdgeKind,
    Wait,
    WitnessEdge,
)
from planner.temporal.static import check_pseudo_controllability, check_strong_controllability


def classify(net: TemporalNetwork) -> Controllability:
    """Return the strongest guarantee that holds: STRONG, DYNAMIC, PSEUDO or NONE."""
    if check_strong_controllability(net).controllable:
        return Controllability.STRONG
    if check_dynamic_controllability(net).controllable:
        return Controllability.DYNAMIC
    if check_pseudo_controllability(net).controllable:
        return Controllability.PSEUDO
    return Controllability.NONE


__all__ = [
    "Constraint",
    "Contingent",
    "Controllability",
    "ControllabilityResult",
    "DispatchError",
    "DispatchableNetwork",
    "Dispatcher",
    "DistanceMatrix",
    "EdgeKind",
    "InconsistentNetworkError",
    "NotControllableError",
    "ObservationOutOfBoundsError",
    "TemporalError",
    "TemporalNetwork",
    "Time",
    "Wait",
    "WitnessEdge",
    "check_dynamic_controllability",
    "check_pseudo_controllability",
    "check_strong_controllability",
    "classify",
]
