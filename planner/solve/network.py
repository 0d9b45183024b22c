"""Build a plan's temporal network from its structure.

Time points are the origin and each token's start and end (gap-filling tokens get none: the
order constraint between their neighbours says all they mean). Constraints, each with its reason:
every token within the horizon and its problem windows; each controllable duration within its
bounds, each contingent duration as a contingent link; each relation's distances; the order of
consecutive tokens on primitive timelines with the fill path's gap bounds; and the human/robot
separations the solver chose to avoid risky overlaps.
"""

from __future__ import annotations

from planner.domain.plan import ORIGIN, ContingentLink, NetworkConstraint, PlanNetwork
from planner.solve.relations import Point, Role, distances
from planner.solve.structure import Structure


def _point(token: str, point: Point) -> str:
    return f"{token}.{point.value}"


def build_network(structure: Structure, *, origin: int, horizon: int) -> PlanNetwork:
    """Return the temporal network of `structure` (times relative to `origin`)."""
    span = horizon - origin
    timepoints = [ORIGIN]
    constraints: list[NetworkConstraint] = []
    contingent: list[ContingentLink] = []

    def clamp(upper: int | None) -> int:
        return span if upper is None else min(upper, span)

    for token in structure.tokens:
        start, end = _point(token.id, Point.START), _point(token.id, Point.END)
        timepoints += [start, end]
        c = token.candidate
        start_window, end_window = (0, span), (0, span)
        if c.problem_token is not None:
            window = c.problem_token.start
            start_window = (max(window.lower - origin, 0), clamp(_relative(window.upper, origin)))
            window = c.problem_token.end
            end_window = (max(window.lower - origin, 0), clamp(_relative(window.upper, origin)))
        constraints.append(
            NetworkConstraint(ORIGIN, start, *start_window, f"window of {token.id} start")
        )
        constraints.append(NetworkConstraint(ORIGIN, end, *end_window, f"window of {token.id} end"))
        lower, upper = token.duration
        value = c.value
        if token.controllability.contingent:
            contingent.append(ContingentLink(start, end, lower, upper, token.id))
        else:
            constraints.append(
                NetworkConstraint(start, end, lower, upper, f"duration of {token.id} ({value})")
            )

    for relation in structure.relations:
        ends = {Role.A: relation.source, Role.B: relation.target}
        label = (
            f"{relation.source} {relation.kind.value} {relation.target}"
            f" ({'rule ' + relation.rule if relation.rule else 'problem'})"
        )
        for d in distances(relation.kind, relation.bounds):
            constraints.append(
                NetworkConstraint(
                    _point(ends[d.frm[0]], d.frm[1]),
                    _point(ends[d.to[0]], d.to[1]),
                    d.lower,
                    clamp(d.upper),
                    label,
                )
            )

    for order in structure.orders:
        fill = " → ".join(step.value for step in order.fill) or "direct transition"
        constraints.append(
            NetworkConstraint(
                _point(order.before, Point.END),
                _point(order.after, Point.START),
                order.gap[0],
                order.gap[1],
                f"order on {order.component}: {order.before} then {order.after} ({fill})",
            )
        )
    for separation in structure.separations:
        constraints.append(
            NetworkConstraint(
                _point(separation.before, Point.END),
                _point(separation.after, Point.START),
                0,
                span,
                f"risk separation: {separation.before} before {separation.after}",
            )
        )
    return PlanNetwork(
        timepoints=tuple(timepoints),
        constraints=tuple(constraints),
        contingent=tuple(contingent),
    )


def _relative(upper: int | None, origin: int) -> int | None:
    return None if upper is None else upper - origin
