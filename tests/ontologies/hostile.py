"""The hostile-input corpus under tests/data/hostile: read its manifest, write its generated files.

The CLI test (`soho validate` over every case) and the manifest's own tests both use this module.
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from tests.conftest import REPO

HOSTILE = REPO / "tests" / "data" / "hostile"
MANIFEST = HOSTILE / "manifest.toml"
EXIT_CODES = frozenset({0, 1, 2})
STAGES = {0: frozenset({""}), 1: frozenset({"validate"}), 2: frozenset({"read", "reason"})}
MIB = 1024 * 1024


@dataclass(frozen=True)
class HostileCase:
    """One hostile input and what `soho validate` must do with it."""

    file: str  # relative to the corpus folder; a trailing "/" marks a directory
    exit: int  # 0 valid (warnings allowed), 1 violations, 2 input error
    fails_at: str  # "read" | "reason" | "validate" | "" when exit is 0
    contains: tuple[str, ...]  # phrases the output must contain (case-insensitive)
    problem: str
    tell: str
    generated: Mapping[str, object] = field(default_factory=dict)

    @property
    def name(self) -> str:
        """Return the file name without a directory's trailing slash."""
        return self.file.rstrip("/")

    @property
    def line(self) -> int | None:
        """Return the line number a "<file>:<line>" phrase promises, if any."""
        prefix = self.name + ":"
        for phrase in self.contains:
            if phrase.startswith(prefix) and phrase[len(prefix) :].isdigit():
                return int(phrase[len(prefix) :])
        return None


def load_manifest(path: Path = MANIFEST) -> tuple[HostileCase, ...]:
    """Return the cases of a manifest, in file order."""
    with path.open("rb") as stream:
        data = tomllib.load(stream)
    if data.get("schema_version") != 1:
        raise ValueError(f"{path}: schema_version must be 1, found {data.get('schema_version')!r}")
    return tuple(
        HostileCase(
            file=entry["file"],
            exit=entry["exit"],
            fails_at=entry["fails_at"],
            contains=tuple(entry["contains"]),
            problem=entry["problem"],
            tell=entry["tell"],
            generated=entry.get("generated", {}),
        )
        for entry in data["case"]
    )


def check_manifest(cases: tuple[HostileCase, ...], folder: Path = HOSTILE) -> list[str]:
    """Return what is wrong with a manifest for `folder` (nothing when it is complete and sound)."""
    problems: list[str] = []
    names = [case.name for case in cases]
    problems += [
        f"{name}: listed twice" for name in sorted({n for n in names if names.count(n) > 1})
    ]
    present = {p.name for p in folder.iterdir() if p.name != "manifest.toml"}
    problems += [
        f"{name}: in the folder but not in the manifest" for name in sorted(present - set(names))
    ]
    for case in cases:
        where = case.name
        if case.exit not in EXIT_CODES:
            problems.append(f"{where}: exit {case.exit} is not one of 0, 1, 2")
        elif case.fails_at not in STAGES[case.exit]:
            problems.append(f"{where}: fails_at {case.fails_at!r} does not fit exit {case.exit}")
        if not case.contains or case.contains[0] != where:
            problems.append(f"{where}: the first phrase of contains must be the file name")
        if any(not phrase.strip() for phrase in case.contains):
            problems.append(f"{where}: an empty phrase in contains")
        trivial = [p for p in case.contains[1:] if p.lower() in where.lower()]
        if trivial:
            problems.append(f"{where}: {trivial} would be satisfied by the file name alone")
        if not case.problem.strip() or not case.tell.strip():
            problems.append(f"{where}: problem and tell must say something")
        path = folder / where
        if case.generated:
            base = case.generated.get("base")
            mib = case.generated.get("literal_mib")
            if path.exists():
                problems.append(f"{where}: generated, so it must not be committed")
            if not isinstance(base, str) or not (folder / base).is_file():
                problems.append(f"{where}: generated from a base file that does not exist")
            if not isinstance(mib, int) or mib < 1:
                problems.append(f"{where}: literal_mib must be a positive integer")
        elif case.file.endswith("/"):
            if not path.is_dir():
                problems.append(f"{where}: listed as a directory but is not one")
        elif not path.is_file():
            problems.append(f"{where}: listed but missing")
        elif path.stat().st_size > 16 * 1024:
            problems.append(f"{where}: {path.stat().st_size} bytes; keep committed cases minimal")
    return problems


def materialize(case: HostileCase, directory: Path, folder: Path = HOSTILE) -> Path:
    """Return the path to pass to the CLI: the committed file, or a generated one in `directory`."""
    if not case.generated:
        return folder / case.name
    base = folder / str(case.generated["base"])
    literal_mib = case.generated["literal_mib"]
    assert isinstance(literal_mib, int)
    target = directory / case.name
    with target.open("w", encoding="utf-8") as out:
        out.write(base.read_text(encoding="utf-8"))
        out.write('\n:goal rdfs:comment """')
        chunk = "x" * MIB
        for _ in range(literal_mib):
            out.write(chunk)
        out.write('""" .\n')
    return target
