"""The committed JSON Schemas (draft 2020-12); validation naming the JSON path and the fix."""

from __future__ import annotations

import json
from dataclasses import dataclass
from enum import StrEnum
from functools import cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from planner.domain.errors import DomainFormatError

if TYPE_CHECKING:
    from jsonschema import Draft202012Validator
    from jsonschema.exceptions import ValidationError


class SchemaName(StrEnum):
    """The committed schemas, by file stem."""

    DOMAIN = "domain"
    PROBLEM = "problem"


@dataclass(frozen=True, slots=True)
class SchemaLocation:
    """A schema, or one of its `$defs`, to validate a document or a fragment against."""

    schema: SchemaName
    definition: str | None = None


def schema_text(name: SchemaName) -> str:
    """Return the committed schema file's text."""
    return (resources.files("planner.domain") / "schema" / f"{name.value}.schema.json").read_text(
        encoding="utf-8"
    )


@cache
def _schema(name: SchemaName) -> dict[str, Any]:
    return cast(dict[str, Any], json.loads(schema_text(name)))


@cache
def _validator(location: SchemaLocation) -> Draft202012Validator:
    # jsonschema is imported on first use: importing the IR should not pay for it (~50 ms).
    from jsonschema import Draft202012Validator

    schema = _schema(location.schema)
    definitions = schema["$defs"]
    root = schema if location.definition is None else definitions[location.definition]
    return Draft202012Validator({"$schema": schema["$schema"], **_inline(root, definitions)})


def _inline(node: Any, definitions: dict[str, Any]) -> Any:
    """Return `node` with every `{"$ref": "#/$defs/x"}` replaced by the definition itself.

    The schemas are not recursive, so this terminates; validating the inlined tree is about
    twice as fast as resolving thousands of references in a large domain.
    """
    if isinstance(node, dict):
        if set(node) == {"$ref"} and node["$ref"].startswith("#/$defs/"):
            return _inline(definitions[node["$ref"].removeprefix("#/$defs/")], definitions)
        return {k: _inline(v, definitions) for k, v in node.items() if k != "$defs"}
    if isinstance(node, list):
        return [_inline(item, definitions) for item in node]
    return node


def json_path(parts: tuple[str | int, ...], *, root: str = "$") -> str:
    """Return a JSONPath such as `$.state_variables[3].values[0].duration`."""
    text = root
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else f".{part}"
    return text


def validate(
    document: object,
    location: SchemaLocation,
    *,
    source: Path | str | None = None,
    root: str = "$",
    line: int | None = None,
) -> None:
    """Raise DomainFormatError (path, JSON path, fix) if `document` does not match the schema."""
    from jsonschema.exceptions import best_match

    error = best_match(_validator(location).iter_errors(document))
    if error is None:
        return
    raise DomainFormatError(
        _explain(error),
        path=source,
        line=line,
        json_path=json_path(tuple(error.absolute_path), root=root),
    )


def _explain(error: ValidationError) -> str:
    schema = error.schema if isinstance(error.schema, dict) else {}
    kind = error.validator
    if kind == "required":
        return f"{error.message}; add it"
    if kind == "additionalProperties":
        allowed = sorted(schema.get("properties", {}))
        return f"{error.message}; remove it or fix its spelling (allowed: {', '.join(allowed)})"
    if kind == "pattern":
        hint = schema.get("description") or f"match {error.validator_value}"
        return f"{error.message}: {hint}"
    if kind in ("enum", "const"):
        return f"{error.message}; use one of the listed values"
    if kind == "type":
        return f"{error.message}; give a value of type {error.validator_value}"
    if kind in ("minItems", "maxItems", "items", "prefixItems"):
        hint = schema.get("description", "")
        return f"{error.message}{'; ' + hint if hint else ''}"
    return error.message
