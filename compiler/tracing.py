"""Build the trace of a compilation from the layout, the rules and the problem tokens."""

from __future__ import annotations

from collections.abc import Sequence

import soho
from compiler.errors import short
from compiler.layout import IDLE, Layout
from compiler.rules import TracedRule
from compiler.trace import Trace, TraceEntry, TraceKind
from planner.domain import Domain

Iri = str


def build_trace(
    domain: Domain,
    layout: Layout,
    rules: Sequence[TracedRule],
    problem_tokens: Sequence[tuple[str, tuple[Iri, ...], str]],
) -> Trace:
    """Return the trace of every state variable, value, rule and problem token."""
    entries: list[TraceEntry] = []
    sv, value = TraceKind.STATE_VARIABLE, TraceKind.VALUE
    for line in layout.location_lines:
        iri = line.location.iri
        entries.append(
            TraceEntry(sv, line.component, (iri,), f"binary location {line.location.label}")
        )
        for state in ("Free", "Busy"):
            entries.append(TraceEntry(value, f"{line.component}.{state}", (iri,), state.lower()))
    goals = tuple(sorted(layout.goal_values))
    entries.append(TraceEntry(sv, "Goal", goals, "the requested goal types"))
    entries.append(TraceEntry(value, f"Goal.{IDLE}", goals, "no goal pursued"))
    for goal, name in layout.goal_values.items():
        entries.append(TraceEntry(value, f"Goal.{name}", (goal,), "a pallet of this type"))
    estimates = {(e.agent, e.function): e for e in layout.estimates()}
    for agent in layout.agents:
        entries.append(TraceEntry(sv, agent.component, (agent.iri,), f"{agent.kind} agent"))
        entries.append(TraceEntry(value, f"{agent.component}.{IDLE}", (agent.iri,), "idle"))
        for function, name in layout.values[agent.iri].items():
            e = estimates[agent.iri, function]
            spread = f"ω = {e.omega:g}" if e.omega is not None else f"± {e.spread_s:g} s"
            note = f"δ = {e.delta_s:.3f} s ({e.source}, {e.records} records), {spread}"
            entries.append(
                TraceEntry(value, f"{agent.component}.{name}", (function, agent.iri), note)
            )
    for goal, level, component, names in layout.levels:
        entries.append(TraceEntry(sv, component, (goal,), f"level {level} of {short(goal)}"))
        entries.append(TraceEntry(value, f"{component}.{IDLE}", (goal,), "idle"))
        for task, name in names.items():
            kind = layout.knowledge.tasks[task].kind
            entries.append(TraceEntry(value, f"{component}.{name}", (task, goal), _kind_note(kind)))
    for (rule_id, _), traced in zip(domain.rule_ids(), rules, strict=True):
        entries.append(
            TraceEntry(TraceKind.RULE, rule_id, tuple(dict.fromkeys(traced.iris)), traced.note)
        )
    for token, iris, note in problem_tokens:
        entries.append(TraceEntry(TraceKind.PROBLEM_TOKEN, token, iris, note))
    return Trace.of(entries)


def _kind_note(kind: soho.TaskKind) -> str:
    return f"{kind} task" if kind is not soho.TaskKind.FUNCTION else "function"
