"""The `// @soho-cell {…}` comment block: what DDL/PDL cannot say, as JSON on comment lines.

PLATINUm skips comments, so a file with the block stays a valid PLATINUm file; our reader finds
the block among the comment lines before the first declaration and restores what it holds.
The block is canonical JSON (ASCII only), one line per `//` line, ending with the line `// }`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from planner.domain.canonical_json import JsonValue, dumps
from planner.domain.errors import DomainFormatError
from planner.domain.json_schema import SchemaLocation, validate
from planner.domain.jsonio import check_schema_version

MARKER = "@soho-cell"


@dataclass(frozen=True, slots=True)
class CommentBlock:
    """A decoded, schema-valid block and the line it starts on."""

    document: dict[str, Any]
    line: int


def format_comment_block(document: JsonValue, *, heading: str) -> str:
    """Return the block as `//` lines (with a one-line `heading` comment above it)."""
    lines = dumps(document, ascii_only=True).splitlines()
    body = [f"// {MARKER} {lines[0]}", *(f"// {line}" for line in lines[1:])]
    return "\n".join([f"// {heading}", *body]) + "\n"


def find_comment_block(
    text: str, *, source: Path | str | None, schema: SchemaLocation, what: str
) -> CommentBlock | None:
    """Return the block in the leading comment lines of `text`, validated against `schema`."""
    lines = text.split("\n")
    for index, raw in enumerate(lines):
        line = raw.strip()
        if not line:
            continue
        if not line.startswith("//"):
            return None
        content = line[2:].strip()
        if content.startswith(MARKER):
            return _decode(
                lines,
                start=index,
                first=content[len(MARKER) :],
                source=source,
                schema=schema,
                what=what,
            )
    return None


def _decode(
    lines: list[str],
    *,
    start: int,
    first: str,
    source: Path | str | None,
    schema: SchemaLocation,
    what: str,
) -> CommentBlock:
    chunks = [first]
    if not first.strip().startswith("{") and not _parses(first):
        raise DomainFormatError(
            f"the {MARKER} block must start with '{{'; regenerate the file or delete the block",
            path=source,
            line=start + 1,
        )
    end = start
    if not _parses(first):
        for end in range(start + 1, len(lines)):
            line = lines[end].strip()
            if not line.startswith("//"):
                raise DomainFormatError(
                    f"the {MARKER} block that starts here never ends: its last line must be "
                    "'// }'; regenerate the file or delete the block",
                    path=source,
                    line=start + 1,
                )
            # Keep the JSON's own indentation: only the top-level closing brace is unindented.
            content = line[2:]
            chunks.append(content[1:] if content.startswith(" ") else content)
            if chunks[-1].rstrip() == "}":
                break
        if chunks[-1].rstrip() != "}":
            raise DomainFormatError(
                f"the {MARKER} block that starts here never ends: its last line must be '// }}'",
                path=source,
                line=start + 1,
            )
    try:
        document = json.loads("\n".join(chunks))
    except json.JSONDecodeError as error:
        raise DomainFormatError(
            f"the {MARKER} block is not valid JSON ({error.msg} on its line {error.lineno}); "
            "fix it, or delete the block (PLATINUm ignores it; only soho-cell extras are lost)",
            path=source,
            line=start + error.lineno,
        ) from None
    if not isinstance(document, dict):
        raise DomainFormatError(
            f"the {MARKER} block must be a JSON object", path=source, line=start + 1
        )
    check_schema_version(
        document.get("schema_version"),
        source=source,
        what=what,
        json_path=f"{MARKER} $.schema_version",
        line=start + 1,
    )
    validate(document, schema, source=source, root=f"{MARKER} $", line=start + 1)
    return CommentBlock(document, start + 1)


def _parses(text: str) -> bool:
    try:
        json.loads(text)
    except json.JSONDecodeError:
        return False
    return True
