"""The way back: every state variable, value, rule and problem token → the ontology IRIs it came
from, so plans, errors and worker instructions speak the ontology's language.

Element keys: a state variable is its component (`Worker`), a value `Component.value`
(`Worker.mount-p1-1121-human`), a rule its id `Component.value#k` (as `Domain.rule_ids()`), a
problem token its id (`g0`).
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from enum import StrEnum
from typing import Any

TRACE_SCHEMA_VERSION = "1.0"


class TraceKind(StrEnum):
    """The kinds of IR element a trace entry describes."""

    STATE_VARIABLE = "state-variable"
    VALUE = "value"
    RULE = "rule"
    PROBLEM_TOKEN = "problem-token"


class TraceFormatError(ValueError):
    """A trace JSON text that does not describe a trace; names the entry and what is wrong."""


@dataclass(frozen=True, slots=True)
class TraceEntry:
    """One IR element and the IRIs it came from (the main one first), with a short note."""

    kind: TraceKind
    element: str
    iris: tuple[str, ...]
    note: str = ""


@dataclass(frozen=True, slots=True)
class Trace:
    """All entries of one compilation, sorted by kind and element."""

    entries: tuple[TraceEntry, ...]

    def entry(self, kind: TraceKind, element: str) -> TraceEntry:
        """Return the entry of `element`; KeyError names it if the trace has none."""
        for entry in self.entries:
            if entry.kind is kind and entry.element == element:
                return entry
        raise KeyError(f"the trace has no {kind.value} {element!r}")

    def iris_of(self, kind: TraceKind, element: str) -> tuple[str, ...]:
        """Return the IRIs `element` came from (the main one first)."""
        return self.entry(kind, element).iris

    def elements_from(self, iri: str) -> tuple[TraceEntry, ...]:
        """Return every entry that names `iri`."""
        return tuple(e for e in self.entries if iri in e.iris)

    def elements(self, kind: TraceKind) -> tuple[str, ...]:
        """Return the elements of one kind, in order."""
        return tuple(e.element for e in self.entries if e.kind is kind)

    def to_json(self) -> str:
        """Return the trace as JSON text (deterministic; ends with a newline)."""
        document = {
            "schema_version": TRACE_SCHEMA_VERSION,
            "entries": [
                {"kind": e.kind.value, "element": e.element, "iris": list(e.iris), "note": e.note}
                for e in self.entries
            ],
        }
        return json.dumps(document, indent=2, ensure_ascii=False) + "\n"

    @classmethod
    def from_json(cls, text: str) -> Trace:
        """Return the trace a `to_json` text describes; TraceFormatError says what is wrong."""
        try:
            document = json.loads(text)
        except json.JSONDecodeError as error:
            raise TraceFormatError(f"not JSON: {error}") from None
        if not isinstance(document, dict) or document.get("schema_version") != (
            TRACE_SCHEMA_VERSION
        ):
            raise TraceFormatError(
                f"expected an object with schema_version {TRACE_SCHEMA_VERSION!r}"
            )
        raw = document.get("entries")
        if not isinstance(raw, list):
            raise TraceFormatError("`entries` must be a list")
        return cls(tuple(_entry(item, index) for index, item in enumerate(raw)))

    @classmethod
    def of(cls, entries: Iterable[TraceEntry]) -> Trace:
        """Return a trace of `entries` in canonical order (kind, then element)."""
        order = {kind: index for index, kind in enumerate(TraceKind)}
        return cls(tuple(sorted(entries, key=lambda e: (order[e.kind], e.element))))


def _entry(item: Any, index: int) -> TraceEntry:
    where = f"entries[{index}]"
    if not isinstance(item, dict):
        raise TraceFormatError(f"{where} must be an object")
    try:
        kind = TraceKind(item["kind"])
    except (KeyError, ValueError):
        raise TraceFormatError(
            f"{where}.kind must be one of {[k.value for k in TraceKind]}"
        ) from None
    element, iris, note = item.get("element"), item.get("iris"), item.get("note", "")
    if not isinstance(element, str) or not element:
        raise TraceFormatError(f"{where}.element must be a non-empty string")
    if not isinstance(iris, list) or not all(isinstance(i, str) for i in iris):
        raise TraceFormatError(f"{where}.iris must be a list of strings")
    if not isinstance(note, str):
        raise TraceFormatError(f"{where}.note must be a string")
    return TraceEntry(kind, element, tuple(iris), note)
