"""Gantt charts as SVG text, written directly (no plotting library on the core path)."""

from __future__ import annotations

from html import escape

from planner.gantt.layout import Bar, Layout

LABEL_WIDTH = 170  # px for the timeline names
CHART_WIDTH = 960  # px for the time axis
LANE = 24  # px per lane
HEADER = 52  # px for the title lines
AXIS = 30  # px for the time axis at the bottom
CHAR = 6.6  # px per character of 11 px text, for fitting labels


def _x(layout: Layout, time: float) -> float:
    span = max(layout.end - layout.start, 1)
    clipped = min(max(time, layout.start), layout.end)
    return LABEL_WIDTH + (clipped - layout.start) / span * CHART_WIDTH


def _label(text: str, width: float) -> str:
    room = int((width - 6) / CHAR)
    if room >= len(text):
        return text
    return "" if room < 3 else text[: room - 1] + "…"


def _bar(layout: Layout, bar: Bar, top: float) -> list[str]:
    token = bar.token
    y = top + bar.lane * LANE
    parts = []
    # flexibility: the windows the network allows for the start and the end
    for window, offset in ((token.start, 3), (token.end, LANE - 7)):
        upper = layout.end if window.upper is None else window.upper
        if upper > window.lower:
            x0, x1 = _x(layout, window.lower), _x(layout, upper)
            parts.append(
                f'<rect class="window" x="{x0:.1f}" y="{y + offset:.1f}" '
                f'width="{max(x1 - x0, 1):.1f}" height="4"/>'
            )
    x0, x1 = _x(layout, token.scheduled_start), _x(layout, token.scheduled_end)
    width = max(x1 - x0, 1.5)
    title = (
        f"{token.id}: {token.component}.{token.value} ({token.kind.value}, "
        f"{token.controllability.value})\nscheduled [{token.scheduled_start}, "
        f"{token.scheduled_end}]; start window {token.start}; end window {token.end}; "
        f"duration {token.duration}" + (f"\nrule {token.rule}" if token.rule else "")
    )
    text = _label(token.value, width)
    parts.append(
        f'<g class="token {token.kind.value}"><title>{escape(title)}</title>'
        f'<rect x="{x0:.1f}" y="{y + 4:.1f}" width="{width:.1f}" height="{LANE - 10}" '
        f'rx="2" fill="{bar.colour}"/>'
        + (
            f'<text x="{x0 + 3:.1f}" y="{y + LANE / 2 + 3:.1f}" '
            f'class="{"light" if bar.dark else "dark"}">{escape(text)}</text>'
            if text
            else ""
        )
        + "</g>"
    )
    return parts


STYLE = (
    "text{font-family:DejaVu Sans,Arial,sans-serif;font-size:11px}"
    ".title{font-size:14px;font-weight:bold}.sub{fill:#444}"
    ".row{font-weight:bold;fill:#222}.dark{fill:#111}.light{fill:#fff}"
    ".window{fill:#7a7a7a;opacity:.28}.grid{stroke:#ddd;stroke-width:1}"
    ".sep{stroke:#bbb;stroke-width:1}.axis{fill:#333}"
)


def render_svg(layout: Layout) -> str:
    """Return the chart as a standalone SVG document."""
    height = HEADER + sum(r.lanes for r in layout.rows) * LANE + AXIS
    width = LABEL_WIDTH + CHART_WIDTH + 20
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" role="img" aria-label="{escape(layout.title)}">',
        f"<style>{STYLE}</style>",
        f'<rect width="{width}" height="{height}" fill="#fff"/>',
        f'<text class="title" x="8" y="18">{escape(layout.title)}</text>',
        f'<text class="sub" x="8" y="36">{escape(layout.subtitle)}</text>',
    ]
    bottom = height - AXIS
    for tick in layout.ticks():
        x = _x(layout, tick)
        out.append(f'<line class="grid" x1="{x:.1f}" y1="{HEADER}" x2="{x:.1f}" y2="{bottom}"/>')
        out.append(
            f'<text class="axis" x="{x:.1f}" y="{bottom + 16}" text-anchor="middle">{tick}</text>'
        )
    top = HEADER
    for row in layout.rows:
        name = escape(_label(row.label, LABEL_WIDTH - 10))
        out.append(f'<text class="row" x="8" y="{top + LANE / 2 + 4:.1f}">{name}</text>')
        for bar in row.bars:
            out.extend(_bar(layout, bar, top))
        top += row.lanes * LANE
        out.append(f'<line class="sep" x1="0" y1="{top}" x2="{width}" y2="{top}"/>')
    out.append("</svg>")
    return "\n".join(out) + "\n"
