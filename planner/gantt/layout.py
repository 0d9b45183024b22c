"""Where each token goes on a Gantt chart: rows, lanes, colours, the time axis.

Rows follow Fig. 8 of the design paper: the goal timeline, the hierarchy levels, the worker,
the cobot, then the other timelines (positions). Functional tokens may overlap, so a row gets as
many lanes as it needs. Tokens sit at the plan's earliest-start schedule; their start and end
windows (the plan's flexibility) are drawn behind them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from planner.domain.model import AgentKind, Domain, TimelineRole
from planner.domain.plan import Plan, PlanTimeline, PlanToken, TokenKind

#: Fill colours by what a token is (colour-blind-safe Okabe–Ito hues).
COLOURS = {
    "human": "#e69f00",
    "robot": "#0072b2",
    "functional": "#8c96a0",
    "goal": "#56606a",
    "state": "#009e73",
    "fill": "#e4e4e4",
    "fact": "#c8c8c8",
}


@dataclass(frozen=True, slots=True)
class Bar:
    """One token on the chart."""

    token: PlanToken
    lane: int
    colour: str
    dark: bool  # whether the label needs light text


@dataclass(frozen=True, slots=True)
class Row:
    """One timeline: its label and its bars over one or more lanes."""

    label: str
    lanes: int
    bars: tuple[Bar, ...]


@dataclass(frozen=True, slots=True)
class Layout:
    """The whole chart: rows top to bottom and the time span shown."""

    title: str
    subtitle: str
    rows: tuple[Row, ...]
    start: int
    end: int

    def ticks(self, target: int = 10) -> list[int]:
        """Return round tick times over [start, end], about `target` of them."""
        span = max(self.end - self.start, 1)
        raw = span / target
        magnitude = 10 ** math.floor(math.log10(raw)) if raw >= 1 else 1
        step = next(m * magnitude for m in (1, 2, 5, 10) if m * magnitude >= raw)
        first = math.ceil(self.start / step) * step
        return list(range(int(first), self.end + 1, int(step)))


def _kind_of(timeline: PlanTimeline, domain: Domain | None) -> str:
    if timeline.role is TimelineRole.FUNCTIONAL:
        return "functional"
    if domain is not None:
        for agent in domain.annotations.agents:
            if agent.component == timeline.component:
                return "human" if agent.kind is AgentKind.HUMAN else "robot"
    contingent = {t.controllability.value for t in timeline.tokens if t.kind is TokenKind.REQUIRED}
    if contingent == {"u"}:
        return "human"
    if contingent == {"pc"}:
        return "robot"
    return "state"


def _order(kind: str, timeline: PlanTimeline) -> int:
    if kind == "functional":
        goals = any(t.kind is TokenKind.GOAL for t in timeline.tokens)
        return 0 if goals else 1
    return {"human": 2, "robot": 3, "state": 4}[kind]


def _lanes(tokens: tuple[PlanToken, ...]) -> list[tuple[PlanToken, int]]:
    """Pack tokens into the fewest lanes so that no two overlap in one lane."""
    lane_ends: list[int] = []
    placed = []
    for token in sorted(tokens, key=lambda t: (t.scheduled_start, -t.scheduled_end, t.id)):
        for lane, end in enumerate(lane_ends):
            if end <= token.scheduled_start:
                lane_ends[lane] = token.scheduled_end
                placed.append((token, lane))
                break
        else:
            lane_ends.append(token.scheduled_end)
            placed.append((token, len(lane_ends) - 1))
    return placed


def layout(plan: Plan, domain: Domain | None = None) -> Layout:
    """Return the chart layout of `plan` (the domain, when given, names the agents)."""
    kinds = {t.component: _kind_of(t, domain) for t in plan.timelines}
    ordered = sorted(
        enumerate(plan.timelines),
        key=lambda item: (_order(kinds[item[1].component], item[1]), item[0]),
    )
    rows = []
    for _, timeline in ordered:
        kind = kinds[timeline.component]
        bars = []
        placed = (
            _lanes(timeline.tokens) if kind == "functional" else [(t, 0) for t in timeline.tokens]
        )
        for token, lane in placed:
            if token.kind is TokenKind.FILL:
                colour = COLOURS["fill"]
            elif token.kind is TokenKind.FACT:
                colour = COLOURS["fact"]
            elif token.kind is TokenKind.GOAL:
                colour = COLOURS["goal"]
            else:
                colour = COLOURS[kind]
            dark = colour in (COLOURS["robot"], COLOURS["goal"], COLOURS["state"])
            bars.append(Bar(token, lane, colour, dark))
        lanes = 1 + max((b.lane for b in bars), default=0)
        rows.append(Row(timeline.component, lanes, tuple(bars)))
    end = max((t.scheduled_end for t in plan.tokens()), default=plan.origin + 1)
    metrics = plan.metrics
    subtitle = (
        f"{plan.status.value} · guarantee {plan.guarantee.value} · objective {plan.objective}"
        f" · makespan {metrics.makespan} (worst case {metrics.worst_case_makespan})"
        f" · risk {metrics.risk:g}"
    )
    return Layout(
        title=f"{plan.domain} / {plan.problem}",
        subtitle=subtitle,
        rows=tuple(rows),
        start=plan.origin,
        end=max(end, plan.origin + 1),
    )
