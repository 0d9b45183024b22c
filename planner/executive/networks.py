"""From a plan to a dispatcher: with its dynamic-controllability guarantee, or without one.

A plan the planner could not make dynamically controllable (NOT_CONTROLLABLE) may still run,
as PLATINUm ran its pseudo-controllable plans: on the plain temporal network, contingent ends
still observed and never pre-empted, with no waits (those come from the DC check), so that an
observation the network cannot absorb becomes a repair instead of a stuck shift.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from planner.domain.plan import Plan
from planner.executive.errors import PlanNotExecutableError
from planner.temporal import (
    DispatchableNetwork,
    Dispatcher,
    NotControllableError,
    TemporalNetwork,
    Wait,
)

#: The guarantee announced for a plan dispatched without a controllability guarantee.
AS_SIMPLE_NETWORK = (
    "none: not dynamically controllable ({reason}); dispatched on its simple temporal network, "
    "so an observation it cannot absorb triggers a repair"
)


def plan_network(plan: Plan) -> TemporalNetwork:
    """Return the plan's network (requirements and contingent links)."""
    if plan.network is None:
        raise PlanNotExecutableError(
            f"plan for {plan.problem} ({plan.status.value}) has no temporal network: only a plan "
            "with tokens (optimal, feasible) can be executed"
        )
    net = TemporalNetwork(plan.network.timepoints)
    for c in plan.network.constraints:
        net.add_constraint(c.source, c.target, c.lower, c.upper)
    for link in plan.network.contingent:
        net.add_contingent(link.source, link.target, link.lower, link.upper)
    return net


@dataclass(frozen=True)
class _PlainNetwork(DispatchableNetwork):
    """A dispatchable form without waits: they come from dynamic controllability, which this
    network lacks (a wait could then contradict a deadline and block the plan for good)."""

    @property
    def waits(self) -> tuple[Wait, ...]:
        return ()


def _without_guarantee(net: TemporalNetwork) -> DispatchableNetwork:
    """Return the network in dispatchable form with no controllability reasoning: distances of
    the plain STN (contingent links as requirements), contingent ends still observed."""
    graph = net.distance_graph()
    n = len(net)
    weights = np.full((n, n), math.inf)
    np.fill_diagonal(weights, 0.0)
    np.minimum.at(weights, (graph.sources, graph.targets), graph.weights)
    return _PlainNetwork(network=net, derived=(), weights=weights, found_waits=())


def dispatcher_for(plan: Plan, *, accept_uncontrollable: bool) -> tuple[Dispatcher, str]:
    """Return a dispatcher for the plan and the guarantee it runs with.

    Raise PlanNotExecutableError for a plan without a network, an inconsistent one, or (unless
    `accept_uncontrollable`) one that is not dynamically controllable.
    """
    net = plan_network(plan)
    try:
        return Dispatcher(net), plan.guarantee.value
    except NotControllableError as error:
        if not accept_uncontrollable:
            raise PlanNotExecutableError(
                f"plan for {plan.problem} cannot be dispatched: {error}"
            ) from error
        if not net.is_consistent():
            raise PlanNotExecutableError(
                f"plan for {plan.problem} cannot be dispatched: its temporal network is "
                "inconsistent"
            ) from error
        reason = str(error).removeprefix("cannot dispatch this network: ")
        return Dispatcher(_without_guarantee(net)), AS_SIMPLE_NETWORK.format(reason=reason)
