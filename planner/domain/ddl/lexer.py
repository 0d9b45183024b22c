"""Tokens of PLATINUm DDL v3 / PDL (DDL.md §1.1).

Words are all lexed as `ID`; keywords are recognised by the parser in context, so a name that
happens to be a keyword elsewhere (`goal`, `primitive`, a lower-case `meets`) stays a name.
"""

from __future__ import annotations

import re
from bisect import bisect_right
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

from planner.domain.errors import DomainFormatError


class TokenKind(StrEnum):
    """Lexical classes; punctuation tokens are their own text."""

    ID = "identifier"
    VAR = "variable"
    INT = "integer"
    PUNCT = "punctuation"
    EOF = "end of file"


# Whitespace and comments are skipped as the prefix of each token, so every match is a token.
_PATTERN = re.compile(
    r"""
    (?:[ \t\r\n\f\v]+|//[^\n]*|/\*.*?\*/)*
    (?:
        (?P<id>[A-Za-z_][A-Za-z0-9_\-@]*)
      | (?P<var>\?[A-Za-z_][A-Za-z0-9_\-@]*)
      | (?P<int>[0-9]+)
      | (?P<punct><=|>=|!=|[{}()\[\],;:.=<>+\-*!?])
      | (?P<end>\Z)
      | (?P<bad>.)
    )
    """,
    re.VERBOSE | re.DOTALL,
)
_KINDS = {"id": TokenKind.ID, "var": TokenKind.VAR, "int": TokenKind.INT, "punct": TokenKind.PUNCT}


@dataclass(frozen=True, slots=True)
class Tokens:
    """The token stream as parallel tuples (kind, text, offset), ending with EOF tokens."""

    kinds: tuple[TokenKind, ...]
    texts: tuple[str, ...]
    offsets: tuple[int, ...]
    text: str
    source: Path | str | None
    line_starts: tuple[int, ...]

    def position(self, offset: int) -> tuple[int, int]:
        """Return the (line, column) of a character offset, both counted from 1."""
        index = bisect_right(self.line_starts, offset) - 1
        return index + 1, offset - self.line_starts[index] + 1

    def error(self, offset: int, message: str) -> DomainFormatError:
        """Return a DomainFormatError located at `offset`."""
        line, column = self.position(offset)
        return DomainFormatError(message, path=self.source, line=line, column=column)


def tokenize(text: str, *, source: Path | str | None = None) -> Tokens:
    """Split DDL/PDL text into tokens; raise DomainFormatError on a character DDL does not use."""
    kinds: list[TokenKind] = []
    texts: list[str] = []
    offsets: list[int] = []
    line_starts = [0, *(m.end() for m in re.finditer("\n", text))]
    for match in _PATTERN.finditer(text):
        group = match.lastgroup
        if group == "end":
            break
        assert group is not None
        start = match.start(group)
        if group == "bad":
            tokens = Tokens((), (), (), text, source, tuple(line_starts))
            if text.startswith("/*", start):
                raise tokens.error(start, "this /* comment is never closed; add */ where it ends")
            raise tokens.error(
                start,
                f"unexpected character {text[start]!r}; DDL names use letters, digits, '_', '-' "
                "and '@'",
            )
        kinds.append(_KINDS[group])
        texts.append(match.group(group))
        offsets.append(start)
    # Three EOF tokens, so the parser may look two tokens ahead without bounds checks.
    kinds.extend((TokenKind.EOF,) * 3)
    texts.extend(("",) * 3)
    offsets.extend((len(text),) * 3)
    return Tokens(tuple(kinds), tuple(texts), tuple(offsets), text, source, tuple(line_starts))
