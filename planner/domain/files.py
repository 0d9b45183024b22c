"""Domain and problem files, by suffix: `.json` (canonical JSON), `.ddl` / `.pdl` (PLATINUm)."""

from __future__ import annotations

from pathlib import Path

from planner.domain.ddl import (
    DomainReading,
    ProblemReading,
    read_ddl_with_warnings,
    read_pdl_with_warnings,
    write_ddl,
    write_pdl,
)
from planner.domain.errors import DomainError, DomainFormatError
from planner.domain.jsonio import (
    domain_from_json,
    domain_to_json,
    problem_from_json,
    problem_to_json,
)
from planner.domain.model import Domain, Problem

DOMAIN_SUFFIXES = (".json", ".ddl")
PROBLEM_SUFFIXES = (".json", ".pdl")


def read_domain_file(path: Path | str) -> Domain:
    """Return the domain in a `.json` or `.ddl` file; raise DomainFormatError naming the file."""
    return read_domain_file_with_warnings(path).domain


def read_domain_file_with_warnings(path: Path | str) -> DomainReading:
    """Return the domain in a `.json` or `.ddl` file with the DDL reader's warnings."""
    path = Path(path)
    suffix = _suffix(path, DOMAIN_SUFFIXES, "domain")
    text = _read(path)
    if suffix == ".json":
        return DomainReading(domain_from_json(text, source=path))
    return read_ddl_with_warnings(text, source=path)


def read_problem_file(path: Path | str, domain: Domain) -> Problem:
    """Return the problem in a `.json` or `.pdl` file, checked against `domain`."""
    return read_problem_file_with_warnings(path, domain).problem


def read_problem_file_with_warnings(path: Path | str, domain: Domain) -> ProblemReading:
    """Return the problem in a `.json` or `.pdl` file with the PDL reader's warnings."""
    path = Path(path)
    suffix = _suffix(path, PROBLEM_SUFFIXES, "problem")
    text = _read(path)
    if suffix == ".pdl":
        return read_pdl_with_warnings(text, domain, source=path)
    problem = problem_from_json(text, source=path)
    try:
        problem.check_against(domain)
    except DomainError as error:
        raise DomainFormatError(str(error), path=path) from None
    return ProblemReading(problem)


def write_domain_file(domain: Domain, path: Path | str) -> None:
    """Write `domain` to a `.json` or `.ddl` file (UTF-8)."""
    path = Path(path)
    suffix = _suffix(path, DOMAIN_SUFFIXES, "domain")
    text = domain_to_json(domain) if suffix == ".json" else write_ddl(domain)
    path.write_text(text, encoding="utf-8")


def write_problem_file(problem: Problem, domain: Domain, path: Path | str) -> None:
    """Write `problem` (for `domain`) to a `.json` or `.pdl` file (UTF-8)."""
    path = Path(path)
    suffix = _suffix(path, PROBLEM_SUFFIXES, "problem")
    text = problem_to_json(problem) if suffix == ".json" else write_pdl(problem, domain)
    path.write_text(text, encoding="utf-8")


def _suffix(path: Path, accepted: tuple[str, ...], what: str) -> str:
    suffix = path.suffix.lower()
    if suffix not in accepted:
        raise DomainFormatError(
            f"a {what} file must end in {' or '.join(accepted)}, not {path.suffix or '(none)'}",
            path=path,
        )
    return suffix


def _read(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8-sig")
    except OSError as error:
        raise DomainFormatError(f"cannot read the file: {error.strerror}", path=path) from None
    except UnicodeDecodeError as error:
        raise DomainFormatError(
            f"the file is not UTF-8 text (byte {error.start}); save it as UTF-8", path=path
        ) from None
