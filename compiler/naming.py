"""DDL identifiers from ontology names: sanitized, unique within their scope, deterministic."""

from __future__ import annotations

import re

from planner.domain.model import IDENTIFIER

_INVALID = re.compile(r"[^A-Za-z0-9_\-@]+")


def identifier(text: str, *, fallback: str = "x") -> str:
    """Return `text` as a DDL identifier: invalid runs become `_`, a bad first character gets a
    letter in front, and the `_` prefix (DDL's contingency marker) is avoided."""
    name = _INVALID.sub("_", text.strip())
    name = name.lstrip("_")
    if not name:
        name = fallback
    if not re.match(r"[A-Za-z]", name):
        name = f"{fallback}{name}"
    return name


class NameScope:
    """Allocates distinct identifiers in one scope (the values of one state variable, the
    components of a domain); a clash gets `-2`, `-3`, … in allocation order."""

    def __init__(self, reserved: tuple[str, ...] = ()) -> None:
        self._taken: set[str] = set(reserved)

    def allocate(self, wanted: str) -> str:
        """Return `wanted` (sanitized) or the first free variant of it, and reserve it."""
        if wanted not in self._taken and IDENTIFIER.match(wanted) and wanted[0] != "_":
            self._taken.add(wanted)
            return wanted
        base = identifier(wanted)
        name = base
        k = 2
        while name in self._taken:
            name = f"{base}-{k}"
            k += 1
        self._taken.add(name)
        assert IDENTIFIER.match(name), name
        return name
