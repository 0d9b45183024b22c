"""The integrator guide and the architecture page stay true to the code.

Every `soho` command and option they show exists in the real argument parser, every repository
path and dotted module name they name exists, and every relative link (with its #anchor)
resolves. The checkers themselves are tested on small pages with known defects.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from kbservice.cli.main import build_parser
from tests.conftest import REPO
from tests.docs.checks import (
    Page,
    command_lines,
    command_problems,
    flag_problems,
    github_slug,
    link_problems,
    module_problems,
    path_problems,
    read_page,
    route_problems,
    served_routes,
)

DOCS = ("docs/integrator-guide.md", "docs/architecture.md")


@pytest.fixture(scope="module")
def parser() -> argparse.ArgumentParser:
    return build_parser()


@pytest.fixture(params=DOCS)
def page(request: pytest.FixtureRequest) -> Page:
    return read_page(REPO / request.param)


def test_the_pages_exist_and_show_commands() -> None:
    guide = read_page(REPO / "docs/integrator-guide.md")
    shown = {line.split()[1] for line in command_lines(guide)}
    # The guide promises these; losing one of them is losing a section.
    assert {
        "validate",
        "inspect",
        "doctor",
        "compile",
        "plan",
        "simulate",
        "serve",
        "users",
    } <= shown


def test_every_soho_command_and_option_exists(page: Page, parser: argparse.ArgumentParser) -> None:
    problems = [p for line in command_lines(page) for p in command_problems(line, parser)]
    assert not problems, "\n".join(problems)


def test_every_option_named_in_prose_exists(page: Page, parser: argparse.ArgumentParser) -> None:
    problems = flag_problems(page, parser)
    assert not problems, "\n".join(problems)


def test_every_repository_path_exists(page: Page) -> None:
    problems = path_problems(page, REPO)
    assert not problems, "\n".join(problems)


def test_every_module_name_exists(page: Page) -> None:
    problems = module_problems(page, REPO)
    assert not problems, "\n".join(problems)


def test_every_relative_link_resolves(page: Page) -> None:
    problems = link_problems(page)
    assert not problems, "\n".join(problems)


def test_every_http_route_named_exists(tmp_path: Path) -> None:
    from kbservice.api.app import create_app
    from kbservice.settings import Settings

    app = create_app(Settings(data_dir=tmp_path / "data"))  # not started: nothing is loaded
    try:
        served = served_routes(app.openapi())
    finally:
        app.state.service.close()
    assert ("POST", "/api/sessions") in served
    for doc in DOCS:
        problems = route_problems((REPO / doc).read_text(encoding="utf-8"), served)
        assert not problems, f"{doc}: " + "\n".join(problems)


def test_route_checker_expands_alternatives_and_finds_missing_routes() -> None:
    served = {("POST", "/api/tasks/{}/started"), ("POST", "/api/tasks/{}/completed")}
    text = "`POST /api/tasks/{id}/started|completed|abandoned`, `GET /api/nowhere`."
    assert route_problems(text, served) == [
        "GET /api/nowhere is not a route of the service",
        "POST /api/tasks/{}/abandoned is not a route of the service",
    ]


# --- the checkers find what they are meant to find ------------------------------------------


def _page(tmp_path: Path, text: str, name: str = "page.md") -> Page:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return read_page(path)


def test_command_checker_finds_unknown_options_and_subcommands(
    tmp_path: Path, parser: argparse.ArgumentParser
) -> None:
    page = _page(
        tmp_path,
        "Run `soho validate --json FILE`, `soho validate --no-such-flag FILE`.\n\n"
        "```console\n$ soho compile x.owl --goal 0218 --worker Anna --verbose\n"
        "$ soho users add dora --role supervisor --colour red\n$ soho frobnicate\n"
        "soho: error: not a command line (output)\nsoho plan: optimal (output)\n```\n",
    )
    lines = command_lines(page)
    assert len(lines) == 5
    problems = [p for line in lines for p in command_problems(line, parser)]
    assert len(problems) == 3, problems
    assert any("--no-such-flag" in p for p in problems)
    assert any("users add has no option --colour" in p for p in problems)
    assert any("no subcommand 'frobnicate'" in p for p in problems)


def test_flag_checker_knows_every_subcommands_options(
    tmp_path: Path, parser: argparse.ArgumentParser
) -> None:
    page = _page(tmp_path, "Use `--occupied LOC[@S]`, `--password-stdin`, `--teleport`.\n")
    problems = flag_problems(page, parser)
    assert problems == ["`--teleport`: no soho command has the option --teleport"]


def test_path_and_module_checkers_find_missing_names(tmp_path: Path) -> None:
    page = _page(
        tmp_path,
        "`kbservice/cli/main.py`, `kbservice/cli/nothing.py`, `README.md`, `my_cell.owl`, "
        "`soho.load`, `soho.owl`, `kbservice.cli.main`, `planner.solve`, `robot.scene.nowhere`, "
        "`kbservice.cli.main.no_such_function`.\n",
    )
    assert path_problems(page, REPO) == [
        "`kbservice/cli/nothing.py` does not exist in the repository"
    ]
    assert module_problems(page, REPO) == [
        "`robot.scene.nowhere`: robot.scene defines no 'nowhere'",
        "`kbservice.cli.main.no_such_function`: kbservice.cli.main defines no 'no_such_function'",
    ]


def test_link_checker_finds_missing_files_and_anchors(tmp_path: Path) -> None:
    (tmp_path / "other.md").write_text("# Other page\n\n## 4.1 The task tree (0218)\n")
    page = _page(
        tmp_path,
        "# Top\n\n[a](other.md) [b](other.md#41-the-task-tree-0218) [c](missing.md) "
        "[d](other.md#nowhere) [e](#top) [f](https://example.com/x)\n",
    )
    assert link_problems(page) == [
        "link (missing.md) points to a missing file",
        "link (other.md#nowhere): other.md has no heading #nowhere",
    ]


def test_github_slugs() -> None:
    assert github_slug("6. Hostile inputs (`tests/data/hostile/`) and the checks") == (
        "6-hostile-inputs-testsdatahostile-and-the-checks"
    )
    assert github_slug("5.4 A cycle in precedences (exit 0 from validate, 2 from compile)") == (
        "54-a-cycle-in-precedences-exit-0-from-validate-2-from-compile"
    )
