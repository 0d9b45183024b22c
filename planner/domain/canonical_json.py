"""Deterministic JSON text: fixed key order, one member per line, small items on one line.

`json.dumps(indent=…)` puts every list item on its own line, which turns each `[1, null]` bound
into four lines; this formatter keeps lists of scalars (and lists of such lists) on one line,
and objects of such members too when the line stays short, so the canonical files stay
readable and diff well. The layout depends only on the content, so the text is deterministic.
"""

from __future__ import annotations

import json

#: JSON values as the encoders build them (dicts keep insertion order, which is the key order).
JsonValue = None | bool | int | float | str | list["JsonValue"] | dict[str, "JsonValue"]

_INDENT = "  "
_WIDTH = 100


def dumps(value: JsonValue, *, ascii_only: bool = False) -> str:
    """Return `value` as canonical JSON text ending with a newline."""
    return _dump(value, 0, ascii_only) + "\n"


_ENCODERS = {
    ascii_only: json.JSONEncoder(ensure_ascii=ascii_only, allow_nan=False)
    for ascii_only in (False, True)
}


def _scalar(value: JsonValue, ascii_only: bool) -> str:
    return _ENCODERS[ascii_only].encode(value)


def _flat(value: JsonValue) -> bool:
    if isinstance(value, dict):
        return False
    if isinstance(value, list):
        return all(
            not isinstance(v, dict | list) or (isinstance(v, list) and _flat(v)) for v in value
        )
    return True


def _dump(value: JsonValue, depth: int, ascii_only: bool) -> str:
    if isinstance(value, dict):
        if not value:
            return "{}"
        if all(_flat(item) for item in value.values()):
            line = (
                "{"
                + ", ".join(
                    f"{_scalar(key, ascii_only)}: {_dump(item, depth, ascii_only)}"
                    for key, item in value.items()
                )
                + "}"
            )
            if len(_INDENT) * (depth + 1) + len(line) <= _WIDTH:
                return line
        inner = _INDENT * (depth + 1)
        members = (
            f"{inner}{_scalar(key, ascii_only)}: {_dump(item, depth + 1, ascii_only)}"
            for key, item in value.items()
        )
        return "{\n" + ",\n".join(members) + "\n" + _INDENT * depth + "}"
    if isinstance(value, list):
        if _flat(value):
            return "[" + ", ".join(_dump(item, depth, ascii_only) for item in value) + "]"
        inner = _INDENT * (depth + 1)
        items = (f"{inner}{_dump(item, depth + 1, ascii_only)}" for item in value)
        return "[\n" + ",\n".join(items) + "\n" + _INDENT * depth + "]"
    return _scalar(value, ascii_only)
