"""The canonical JSON form of domains and problems (schema version 1.0).

`domain_to_json(d)` is deterministic: fixed key order, every field written, IR order kept
(every tuple of the IR is ordered; rule order even carries meaning, the k-th alternative).
Reading checks the version first, then the committed JSON Schema, then the IR's own rules,
and names the JSON path of whatever fails.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

from planner.domain.canonical_json import dumps
from planner.domain.errors import DomainFormatError
from planner.domain.json_decode import DomainDecoder, ProblemDecoder
from planner.domain.json_encode import SCHEMA_VERSION, encode_domain, encode_problem
from planner.domain.json_schema import SchemaLocation, SchemaName, validate
from planner.domain.model import Domain, Problem

_VERSION = re.compile(r"(\d+)\.(\d+)\Z")


def domain_to_json(domain: Domain) -> str:
    """Return the canonical JSON text of `domain` (ends with a newline)."""
    return dumps(encode_domain(domain))


def problem_to_json(problem: Problem) -> str:
    """Return the canonical JSON text of `problem` (ends with a newline)."""
    return dumps(encode_problem(problem))


def domain_from_json(text: str, *, source: Path | str | None = None) -> Domain:
    """Return the domain a JSON text describes; raise DomainFormatError naming the JSON path."""
    document = _load(text, source, "domain")
    validate(document, SchemaLocation(SchemaName.DOMAIN), source=source)
    return DomainDecoder(source, "$").domain(document)


def problem_from_json(text: str, *, source: Path | str | None = None) -> Problem:
    """Return the problem a JSON text describes; raise DomainFormatError naming the JSON path."""
    document = _load(text, source, "problem")
    validate(document, SchemaLocation(SchemaName.PROBLEM), source=source)
    return ProblemDecoder(source, "$").problem(document)


def check_schema_version(
    version: object,
    *,
    source: Path | str | None,
    what: str,
    json_path: str,
    line: int | None = None,
) -> None:
    """Raise DomainFormatError unless `version` is one this reader understands ("1.0")."""
    if not isinstance(version, str) or not _VERSION.match(version):
        raise DomainFormatError(
            f'schema_version {version!r} is not a version number; write "{SCHEMA_VERSION}"',
            path=source,
            line=line,
            json_path=json_path,
        )
    if version == SCHEMA_VERSION:
        return
    major, minor = (int(part) for part in version.split("."))
    known_major, known_minor = (int(part) for part in SCHEMA_VERSION.split("."))
    if (major, minor) > (known_major, known_minor):
        raise DomainFormatError(
            f"this {what} was written for schema version {version}, newer than the "
            f"{SCHEMA_VERSION} this soho-cell reads; upgrade soho-cell, or export the {what} "
            f"again as version {SCHEMA_VERSION}",
            path=source,
            line=line,
            json_path=json_path,
        )
    raise DomainFormatError(
        f"schema version {version} is unknown (this soho-cell reads {SCHEMA_VERSION} only); "
        f'export the {what} again or set "schema_version": "{SCHEMA_VERSION}"',
        path=source,
        line=line,
        json_path=json_path,
    )


def _load(text: str, source: Path | str | None, what: str) -> Any:
    try:
        document = json.loads(text)
    except json.JSONDecodeError as error:
        raise DomainFormatError(
            f"not valid JSON: {error.msg}; a {what} file is one JSON object",
            path=source,
            line=error.lineno,
            column=error.colno,
        ) from None
    if not isinstance(document, dict):
        raise DomainFormatError(
            f"a {what} document is a JSON object, not {type(document).__name__}",
            path=source,
            json_path="$",
        )
    if "schema_version" not in document:
        raise DomainFormatError(
            f'the {what} has no schema_version; add "schema_version": "{SCHEMA_VERSION}"',
            path=source,
            json_path="$",
        )
    check_schema_version(
        document["schema_version"], source=source, what=what, json_path="$.schema_version"
    )
    return document
