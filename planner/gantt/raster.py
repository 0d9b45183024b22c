"""Gantt charts as PNG (matplotlib, imported only when a PNG is asked for)."""

from __future__ import annotations

import io

from planner.gantt.layout import Layout


def render_png(layout: Layout, *, dpi: int = 110) -> bytes:
    """Return the chart as PNG bytes."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib import pyplot as plt
    from matplotlib.patches import Rectangle

    lanes = sum(r.lanes for r in layout.rows)
    figure, axes = plt.subplots(figsize=(12, 1.2 + 0.32 * lanes))
    try:
        y = lanes
        labels, positions = [], []
        for row in layout.rows:
            labels.append(row.label)
            positions.append(y - 0.5)
            for bar in row.bars:
                token = bar.token
                lane_y = y - 1 - bar.lane
                for window, offset in ((token.start, 0.1), (token.end, 0.75)):
                    upper = layout.end if window.upper is None else min(window.upper, layout.end)
                    if upper > window.lower:
                        axes.add_patch(
                            Rectangle(
                                (window.lower, lane_y + offset),
                                upper - window.lower,
                                0.15,
                                color="#7a7a7a",
                                alpha=0.28,
                                linewidth=0,
                            )
                        )
                width = max(token.scheduled_end - token.scheduled_start, 0.05)
                axes.add_patch(
                    Rectangle(
                        (token.scheduled_start, lane_y + 0.2),
                        width,
                        0.6,
                        color=bar.colour,
                        linewidth=0,
                    )
                )
                span = layout.end - layout.start
                if width > len(token.value) * span / 160:
                    axes.text(
                        token.scheduled_start + span * 0.003,
                        lane_y + 0.5,
                        token.value,
                        va="center",
                        fontsize=7,
                        color="white" if bar.dark else "black",
                        clip_on=True,
                    )
            y -= row.lanes
            axes.axhline(y, color="#bbbbbb", linewidth=0.6)
        axes.set_xlim(layout.start, layout.end)
        axes.set_ylim(0, lanes)
        axes.set_yticks(positions, labels)
        axes.set_xlabel("time")
        axes.set_title(f"{layout.title}\n{layout.subtitle}", fontsize=9, loc="left")
        axes.grid(axis="x", color="#dddddd")
        figure.tight_layout()
        buffer = io.BytesIO()
        figure.savefig(buffer, format="png", dpi=dpi)
        return buffer.getvalue()
    finally:
        plt.close(figure)
