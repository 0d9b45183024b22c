"""Gantt charts of plans, like Fig. 8 of the design paper: SVG, PNG and self-contained HTML."""

from __future__ import annotations

from enum import StrEnum
from html import escape
from pathlib import Path

from planner.domain.model import Domain
from planner.domain.plan import Plan
from planner.errors import PlannerError
from planner.gantt.layout import Layout, layout
from planner.gantt.svg import render_svg


class GanttFormat(StrEnum):
    """The formats a chart can be written in."""

    SVG = "svg"
    PNG = "png"
    HTML = "html"


def _html(chart: Layout, svg: str, plan: Plan) -> str:
    metrics = plan.metrics
    idle = ", ".join(f"{a.component} {a.idle}" for a in metrics.idle) or "–"
    rows = [
        ("status", plan.status.value),
        ("guarantee", f"{plan.guarantee.value}: {plan.guarantee_reason}"),
        ("objective", plan.objective),
        ("makespan (nominal / worst case)", f"{metrics.makespan} / {metrics.worst_case_makespan}"),
        ("collision risk", f"{metrics.risk:g}"),
        ("idle per agent", idle),
        ("bound / gap", f"{metrics.bound} / {metrics.gap}"),
    ]
    table = "".join(f"<tr><th>{escape(k)}</th><td>{escape(str(v))}</td></tr>" for k, v in rows)
    notes = "".join(f"<li>{escape(n)}</li>" for n in plan.notes)
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{escape(chart.title)}</title><style>"
        "body{font-family:DejaVu Sans,Arial,sans-serif;margin:16px;color:#222}"
        "table{border-collapse:collapse;margin:12px 0}th,td{border:1px solid #ccc;"
        "padding:3px 8px;text-align:left;font-size:13px}th{background:#f3f3f3}"
        "</style></head><body>"
        f'<h1 style="font-size:18px">{escape(chart.title)}</h1>'
        f"{svg}<table>{table}</table>"
        + (f'<h2 style="font-size:15px">Notes</h2><ul>{notes}</ul>' if notes else "")
        + '<p style="font-size:12px;color:#555">Bars: the earliest-start schedule with '
        "nominal durations. Grey bands: the windows the plan's temporal network allows for "
        "each start (upper band) and end (lower band).</p></body></html>\n"
    )


def render_gantt(
    plan: Plan, *, domain: Domain | None = None, format: GanttFormat = GanttFormat.SVG
) -> str | bytes:
    """Return the chart of `plan`: SVG or HTML text, or PNG bytes.

    The domain, when given, tells which timelines are the worker's and the cobot's.
    """
    if not plan.status.has_plan:
        raise PlannerError(
            f"plan {plan.problem} has status {plan.status.value}: it has no tokens to draw"
        )
    chart = layout(plan, domain)
    if format is GanttFormat.PNG:
        from planner.gantt.raster import render_png

        return render_png(chart)
    svg = render_svg(chart)
    return _html(chart, svg, plan) if format is GanttFormat.HTML else svg


def write_gantt(plan: Plan, path: Path | str, *, domain: Domain | None = None) -> Path:
    """Write the chart to `path`, in the format its suffix names (.svg, .png, .html)."""
    path = Path(path)
    suffix = path.suffix.lower().lstrip(".")
    try:
        kind = GanttFormat("html" if suffix == "htm" else suffix)
    except ValueError:
        raise PlannerError(
            f"{path}: a Gantt chart is written as .svg, .png or .html, "
            f"not {path.suffix or 'a file without suffix'}"
        ) from None
    content = render_gantt(plan, domain=domain, format=kind)
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    return path


__all__ = ["GanttFormat", "Layout", "layout", "render_gantt", "write_gantt"]
