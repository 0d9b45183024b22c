"""Gantt charts: one row per timeline in Fig. 8's order, labelled tokens, flexibility shaded."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from planner.domain.plan import Plan, PlanStatus
from planner.errors import PlannerError
from planner.examples import lus_domain
from planner.gantt import GanttFormat, layout, render_gantt, write_gantt
from planner.solve import solve
from tests.conftest import REPO

SVG = "{http://www.w3.org/2000/svg}"


@pytest.fixture(scope="module")
def solved() -> tuple:
    domain, problem = lus_domain(2)
    return domain, solve(domain, problem)


def test_rows_follow_the_paper_goal_levels_worker_cobot_positions(solved: tuple) -> None:
    domain, plan = solved
    rows = [r.label for r in layout(plan, domain).rows]
    assert rows[0] == "Goal"
    assert rows.index("ProductionG0L0") < rows.index("Worker") < rows.index("Cobot")
    assert rows.index("Cobot") < rows.index("Position1")
    goal_row = layout(plan, domain).rows[0]
    assert goal_row.lanes == 2  # the two pallets' goals overlap in time: two lanes


def test_svg_is_well_formed_with_a_labelled_bar_per_token(solved: tuple) -> None:
    domain, plan = solved
    svg = render_gantt(plan, domain=domain)
    assert isinstance(svg, str)
    root = ET.fromstring(svg)
    groups = [g for g in root.iter(f"{SVG}g") if "token" in g.get("class", "")]
    assert len(groups) == sum(1 for _ in plan.tokens())
    texts = {t.text for t in root.iter(f"{SVG}text")}
    assert {"Worker", "Cobot", "Goal", "place-p0-p1"} <= texts
    windows = [r for r in root.iter(f"{SVG}rect") if r.get("class") == "window"]
    assert windows, "flexible start/end windows are shaded"
    titles = [t.text or "" for t in root.iter(f"{SVG}title")]
    assert any("start window" in t and "rule" in t for t in titles)


def test_html_is_self_contained(solved: tuple) -> None:
    domain, plan = solved
    html = render_gantt(plan, domain=domain, format=GanttFormat.HTML)
    assert isinstance(html, str)
    assert html.startswith("<!DOCTYPE html>") and "<svg" in html and "<table>" in html
    without_namespace = html.replace('xmlns="http://www.w3.org/2000/svg"', "")
    assert "http://" not in without_namespace and "https://" not in without_namespace
    assert "<script" not in html and "<link" not in html


def test_png_is_a_png(solved: tuple, tmp_path: Path) -> None:
    domain, plan = solved
    path = write_gantt(plan, tmp_path / "plan.png", domain=domain)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_write_gantt_chooses_the_format_by_suffix(solved: tuple, tmp_path: Path) -> None:
    _, plan = solved
    assert write_gantt(plan, tmp_path / "p.svg").read_text(encoding="utf-8").startswith("<svg")
    assert "<!DOCTYPE html>" in write_gantt(plan, tmp_path / "p.html").read_text(encoding="utf-8")
    with pytest.raises(PlannerError, match=r"\.svg, \.png or \.html, not \.pdf"):
        write_gantt(plan, tmp_path / "p.pdf")


def test_a_plan_without_tokens_cannot_be_drawn() -> None:
    with pytest.raises(PlannerError, match="status infeasible"):
        render_gantt(Plan("D", "P", PlanStatus.INFEASIBLE, "makespan", 0, 10))


def test_svg_rendering_does_not_import_matplotlib() -> None:
    code = (
        "import sys\n"
        "from planner.examples import lus_domain\n"
        "from planner.solve import solve\n"
        "from planner.gantt import render_gantt\n"
        "d, p = lus_domain(1)\n"
        "render_gantt(solve(d, p), domain=d)\n"
        "print('matplotlib' in sys.modules)\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, check=True
    )
    assert result.stdout.strip() == "False"
