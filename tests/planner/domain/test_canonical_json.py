"""The canonical JSON layout: deterministic, readable, and plain JSON."""

from __future__ import annotations

import json

from planner.domain.canonical_json import dumps


def test_key_order_is_insertion_order_not_sorted() -> None:
    text = dumps({"b": 1, "a": {"z": [1, None], "y": "x"}, "c": [{"k": 1}]})
    assert json.loads(text) == {"b": 1, "a": {"z": [1, None], "y": "x"}, "c": [{"k": 1}]}
    assert text.index('"b"') < text.index('"a"') < text.index('"c"')
    assert text.index('"z"') < text.index('"y"')


def test_scalar_lists_and_small_objects_stay_on_one_line() -> None:
    text = dumps({"bounds": [[0, None], [1, 5]], "items": [{"value": "Idle", "arguments": []}]})
    assert '"bounds": [[0, null], [1, 5]]' in text
    assert '{"value": "Idle", "arguments": []}' in text
    assert text.endswith("}\n")


def test_long_objects_are_broken_over_lines() -> None:
    text = dumps({"o": {f"key{i}": "x" * 10 for i in range(10)}})
    assert text.count("\n") > 10


def test_ascii_only_escapes_everything_else() -> None:
    assert dumps({"t": "é\n\u2028"}, ascii_only=True).isascii()
    assert "é" in dumps({"t": "é"})
