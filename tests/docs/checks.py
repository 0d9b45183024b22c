"""What the documentation tests look for in a Markdown page, and how they check it.

Kept apart from the tests so that each check is itself tested on small made-up pages: a checker
that finds nothing would pass on any documentation.
"""

from __future__ import annotations

import argparse
import ast
import re
import shlex
from dataclasses import dataclass
from pathlib import Path

#: Top-level entries of the repository a backticked path may start with.
REPOSITORY_ROOTS = (
    "soho",
    "compiler",
    "planner",
    "robot",
    "kbservice",
    "ontologies",
    "docs",
    "tests",
    "bench",
    "scripts",
)
REPOSITORY_FILES = ("README.md", "pyproject.toml", "Makefile", "LICENSE")
PACKAGES = ("soho", "compiler", "planner", "robot", "kbservice")
#: `soho.owl` is a file name, not a module.
FILE_SUFFIXES = frozenset(
    {
        *("owl", "owx", "ttl", "nt", "jsonld", "xml", "json", "jsonl", "md", "py", "ddl"),
        *("pdl", "svg", "png", "html", "toml", "txt", "sqlite3"),
    }
)

_FENCE = re.compile(r"^\s*(```|~~~)")
_CODE_SPAN = re.compile(r"(?<!`)`([^`\n]+)`(?!`)")
_LINK = re.compile(r"(?<!!)\[[^\]\n]*\]\(([^)\s]+)\)")
_FLAG = re.compile(r"(?<![\w-])(--?[A-Za-z][\w-]*)")
_PATH = re.compile(
    r"^(?:(?:" + "|".join(REPOSITORY_ROOTS) + r")/[\w./-]*|" + "|".join(REPOSITORY_FILES) + r")$"
)
_DOTTED = re.compile(r"^(?:" + "|".join(PACKAGES) + r")(?:\.[A-Za-z_]\w*)+$")
#: Where a command line shown in the docs ends (pipes and other shell operators).
_COMMAND_END = re.compile(r"\s(?:\||&&|;|>|2>)\s")


@dataclass(frozen=True, slots=True)
class Page:
    """A Markdown page split into prose (code spans) and code-block lines."""

    path: Path
    code_spans: tuple[str, ...]
    block_lines: tuple[str, ...]
    links: tuple[str, ...]
    headings: tuple[str, ...]


def read_page(path: Path) -> Page:
    """Return the code spans, code-block lines, link targets and headings of a Markdown file."""
    spans: list[str] = []
    blocks: list[str] = []
    links: list[str] = []
    headings: list[str] = []
    in_block = False
    for line in path.read_text(encoding="utf-8").splitlines():
        if _FENCE.match(line):
            in_block = not in_block
            continue
        if in_block:
            blocks.append(line)
            continue
        if line.startswith("#"):
            headings.append(line.lstrip("#").strip())
        spans.extend(_CODE_SPAN.findall(line))
        links.extend(_LINK.findall(line))
    return Page(path, tuple(spans), tuple(blocks), tuple(links), tuple(headings))


def command_lines(page: Page) -> list[str]:
    """Return every `soho …` command the page shows: console lines and inline code."""
    found = []
    for line in page.block_lines:
        stripped = line.strip()
        # In a code block only `$ `-prompted lines are commands; the rest is their output.
        if stripped.startswith("$ soho "):
            found.append(stripped[2:])
    found.extend(span for span in page.code_spans if span.startswith("soho "))
    return [
        _COMMAND_END.split(command, maxsplit=1)[0].replace("…", " ").strip() for command in found
    ]


def _subparsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    return {}


def _options(parser: argparse.ArgumentParser) -> set[str]:
    return {option for action in parser._actions for option in action.option_strings}


def all_options(parser: argparse.ArgumentParser) -> set[str]:
    """Return every option string of the parser and of all its subcommands."""
    options = _options(parser)
    for sub in _subparsers(parser).values():
        options |= all_options(sub)
    return options


def command_problems(command: str, parser: argparse.ArgumentParser) -> list[str]:
    """Return what is wrong with one documented `soho …` command (empty: it exists as written)."""
    try:
        words = shlex.split(command)
    except ValueError:
        words = command.split()
    assert words and words[0] == "soho", command
    current, path = parser, ["soho"]
    for word in words[1:]:
        choices = _subparsers(current)
        if not choices:
            break
        if word not in choices:
            return [f"`{command}`: {' '.join(path)} has no subcommand {word!r}"]
        current, path = choices[word], [*path, word]
    known = _options(current)
    problems = []
    for flag in _FLAG.findall(command):
        if flag not in known:
            problems.append(f"`{command}`: {' '.join(path)} has no option {flag}")
    return problems


def flag_problems(page: Page, parser: argparse.ArgumentParser) -> list[str]:
    """Return the inline code spans that name an option no `soho` command has."""
    known = all_options(parser)
    problems = []
    for span in page.code_spans:
        if span.startswith("soho ") or not span.startswith("-"):
            continue
        for flag in _FLAG.findall(span):
            if flag not in known:
                problems.append(f"`{span}`: no soho command has the option {flag}")
    return problems


def path_problems(page: Page, repo: Path) -> list[str]:
    """Return the repository paths the page names in code spans that do not exist."""
    problems = []
    for span in page.code_spans:
        if _PATH.match(span) and not (repo / span.rstrip("/")).exists():
            problems.append(f"`{span}` does not exist in the repository")
    return problems


def _module_file(repo: Path, parts: list[str]) -> Path | None:
    base = repo.joinpath(*parts)
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _defined_names(source: Path) -> set[str]:
    """Return names a module defines or exports lazily (string keys of its export tables)."""
    tree = ast.parse(source.read_text(encoding="utf-8"))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            names.add(node.name)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
        elif isinstance(node, ast.alias):
            names.add((node.asname or node.name).split(".")[0])
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            names.add(node.value)
    return names


def module_problems(page: Page, repo: Path) -> list[str]:
    """Return the dotted names (`kbservice.cli.main`, `soho.load`) that name nothing in the code."""
    problems = []
    for span in page.code_spans:
        if not _DOTTED.match(span) or span.rsplit(".", 1)[1] in FILE_SUFFIXES:
            continue
        parts = span.split(".")
        for cut in range(len(parts), 0, -1):
            module = _module_file(repo, parts[:cut])
            if module is not None:
                break
        rest = parts[cut:]
        if module is None:
            problems.append(f"`{span}`: no such module")
        elif rest and rest[0] not in _defined_names(module):
            problems.append(f"`{span}`: {'.'.join(parts[:cut])} defines no {rest[0]!r}")
    return problems


def github_slug(heading: str) -> str:
    """Return the anchor GitHub gives a heading."""
    text = heading.replace("`", "").strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(page: Page) -> set[str]:
    """Return the heading anchors of a page (duplicates numbered as GitHub does)."""
    seen: dict[str, int] = {}
    result = set()
    for heading in page.headings:
        slug = github_slug(heading)
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        result.add(slug if count == 0 else f"{slug}-{count}")
    return result


def link_problems(page: Page) -> list[str]:
    """Return the relative links (and their #anchors) that do not resolve."""
    problems = []
    for target in page.links:
        if re.match(r"^[a-z][a-z0-9+.-]*:", target):
            continue  # http:, https:, mailto:
        file_part, _, fragment = target.partition("#")
        resolved = (page.path.parent / file_part).resolve() if file_part else page.path
        if not resolved.exists():
            problems.append(f"link ({target}) points to a missing file")
            continue
        if fragment and resolved.suffix == ".md" and fragment not in anchors(read_page(resolved)):
            problems.append(f"link ({target}): {resolved.name} has no heading #{fragment}")
    return problems


_ROUTE = re.compile(r"\b(GET|POST|PATCH|PUT|DELETE) (/api/[^\s`),;]+)")


def _route_key(path: str) -> str:
    return re.sub(r"\{[^}]*\}", "{}", path.rstrip("/."))


def mentioned_routes(text: str) -> set[tuple[str, str]]:
    """Return the (method, path) pairs a page names, `…/a|b` expanded, parameters as `{}`."""
    routes = set()
    for method, path in _ROUTE.findall(text):
        head, _, last = path.rpartition("/")
        for option in last.split("|"):
            routes.add((method, _route_key(f"{head}/{option}")))
    return routes


def route_problems(text: str, served: set[tuple[str, str]]) -> list[str]:
    """Return the routes a page names that the app does not serve."""
    return [
        f"{method} {path} is not a route of the service"
        for method, path in sorted(mentioned_routes(text))
        if (method, path) not in served
    ]


def served_routes(openapi: dict[str, object]) -> set[tuple[str, str]]:
    """Return the (method, path) pairs of an OpenAPI document, parameters as `{}`."""
    served = set()
    paths = openapi.get("paths", {})
    assert isinstance(paths, dict)
    for path, operations in paths.items():
        for method in operations:
            served.add((method.upper(), _route_key(path)))
    return served
