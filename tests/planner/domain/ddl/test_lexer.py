"""DDL's lexical rules (DDL.md §1.1): hyphens and '@' in names, variables, comments, positions."""

from __future__ import annotations

import pytest

from planner.domain import DomainFormatError
from planner.domain.ddl.lexer import TokenKind, tokenize


def _texts(text: str) -> list[tuple[TokenKind, str]]:
    tokens = tokenize(text)
    return [
        (kind, text)
        for kind, text in zip(tokens.kinds, tokens.texts, strict=True)
        if kind is not TokenKind.EOF
    ]


def test_hyphens_and_at_signs_belong_to_names() -> None:
    assert _texts("_pickplace-R1C1 MET-BY screw@pose a - b") == [
        (TokenKind.ID, "_pickplace-R1C1"),
        (TokenKind.ID, "MET-BY"),
        (TokenKind.ID, "screw@pose"),
        (TokenKind.ID, "a"),
        (TokenKind.PUNCT, "-"),
        (TokenKind.ID, "b"),
    ]


def test_variables_numbers_and_operators() -> None:
    assert _texts("?t1Start <= 2*?x != [1, + INF] <?>") == [
        (TokenKind.VAR, "?t1Start"),
        (TokenKind.PUNCT, "<="),
        (TokenKind.INT, "2"),
        (TokenKind.PUNCT, "*"),
        (TokenKind.VAR, "?x"),
        (TokenKind.PUNCT, "!="),
        (TokenKind.PUNCT, "["),
        (TokenKind.INT, "1"),
        (TokenKind.PUNCT, ","),
        (TokenKind.PUNCT, "+"),
        (TokenKind.ID, "INF"),
        (TokenKind.PUNCT, "]"),
        (TokenKind.PUNCT, "<"),
        (TokenKind.PUNCT, "?"),
        (TokenKind.PUNCT, ">"),
    ]


def test_comments_are_skipped_and_positions_count_from_one() -> None:
    tokens = tokenize("// header\nDOMAIN /* a\nblock */ d\r\n\t{")
    assert [t for t in tokens.texts if t] == ["DOMAIN", "d", "{"]
    assert [tokens.position(o) for o in tokens.offsets[:3]] == [(2, 1), (3, 10), (4, 2)]
    assert tokens.kinds[-1] is TokenKind.EOF


def test_an_unknown_character_is_located() -> None:
    with pytest.raises(DomainFormatError) as caught:
        tokenize("DOMAIN d {\n  x # y\n}", source="d.ddl")
    assert (caught.value.line, caught.value.column) == (2, 5)
    assert "unexpected character '#'" in str(caught.value)


def test_an_unclosed_block_comment_is_located() -> None:
    with pytest.raises(DomainFormatError, match=r"d.ddl:2:3: this /\* comment is never closed"):
        tokenize("DOMAIN\n  /* forever", source="d.ddl")
