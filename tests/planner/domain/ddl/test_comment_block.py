"""The `// @soho-cell` block: found, decoded, validated, and ignored by the DDL grammar."""

from __future__ import annotations

import re

import pytest

from planner.domain import (
    Controllability,
    DomainFormatError,
    FormatWarningKind,
    read_ddl,
    read_ddl_with_warnings,
    write_ddl,
)
from planner.domain.ddl.comment_block import find_comment_block
from planner.domain.ddl.parser import parse
from planner.domain.json_schema import SchemaLocation, SchemaName
from tests.planner.domain.examples import small_cell_domain

DOMAIN_BLOCK = SchemaLocation(SchemaName.DOMAIN, "ddlComment")
BODY = """DOMAIN cell {
\tTEMPORAL_MODULE temporal_module = [0, 100], 100;
\tCOMP_TYPE SingletonStateVariable W (_a(), Idle()) {
\t\tVALUE _a() [2, 8] MEETS { Idle(); }
\t\tVALUE Idle() [1, +INF] MEETS { _a(); }
\t}
\tCOMPONENT Worker {FLEXIBLE operations(primitive)} : W;
}
"""


def test_written_files_carry_the_block_and_still_parse_as_plain_ddl() -> None:
    text = write_ddl(small_cell_domain())
    block = find_comment_block(text, source=None, schema=DOMAIN_BLOCK, what="domain")
    assert block is not None and block.line == 3
    assert block.document["time_unit_seconds"] == 0.5
    assert block.document["values"]["WorkerType"]["pickplace-p0-p1"]["controllability"] == "u"
    # The grammar sees only comments there: blanking them out leaves the same syntax tree.
    blanked = re.sub(r"//[^\n]*", lambda m: " " * len(m.group()), text)
    assert "@soho-cell" not in blanked
    assert parse(text) == parse(blanked)


def test_a_single_line_block_restores_what_ddl_cannot_say() -> None:
    comment = (
        '// @soho-cell {"schema_version": "1.0", "time_unit_seconds": 2.0, '
        '"values": {"W": {"a": {"controllability": "u", "nominal": 5}}}}\n'
    )
    domain = read_ddl(comment + BODY)
    value = domain.state_variable("Worker").value("a")
    assert (value.controllability, value.nominal) == (Controllability.UNCONTROLLABLE, 5)
    assert domain.time_unit_seconds == 2.0


def test_without_a_block_the_defaults_apply() -> None:
    domain = read_ddl("// just a comment\n" + BODY)
    value = domain.state_variable("Worker").value("a")
    assert (value.controllability, value.nominal) == (Controllability.PARTIALLY_CONTROLLABLE, None)
    assert domain.time_unit_seconds == 1.0


def test_stale_entries_warn_and_are_ignored() -> None:
    comment = (
        '// @soho-cell {"schema_version": "1.0", "rule_order": [1, 0],\n'
        '//   "values": {"W": {"a": {"controllability": "c", "nominal": 50}, "gone": {}}}\n'
        "// }\n"
    )
    reading = read_ddl_with_warnings(comment + BODY)
    assert [w.kind for w in reading.warnings] == [FormatWarningKind.STALE_METADATA] * 4
    value = reading.domain.state_variable("Worker").value("a")
    assert (value.controllability, value.nominal) == (Controllability.PARTIALLY_CONTROLLABLE, None)


@pytest.mark.parametrize(
    ("comment", "line", "fragment"),
    [
        ('// @soho-cell {\n//   "schema_version": "1.0",\n', 1, "never ends"),
        ('// @soho-cell {\n//   "schema_version" "1.0"\n// }\n', 2, "not valid JSON"),
        ("// @soho-cell [1]\n", 1, "must be a JSON object"),
        ("// @soho-cell schema 1.0\n", 1, "must start with '{'"),
        ('// @soho-cell {"schema_version": "9.0"}\n', 1, "newer than the 1.0"),
        ('// @soho-cell {"schema_version": "1.0", "colour": 1}\n', 1, "'colour' was unexpected"),
        (
            '// @soho-cell {"schema_version": "1.0", "values": {"W": {"a": {"nominal": -1}}}}\n',
            1,
            "@soho-cell $.values.W.a.nominal",
        ),
    ],
)
def test_broken_blocks_are_errors_with_lines(comment: str, line: int, fragment: str) -> None:
    with pytest.raises(DomainFormatError) as caught:
        read_ddl(comment + BODY, source="c.ddl")
    assert caught.value.line == line
    assert fragment in str(caught.value)


def test_only_leading_comments_are_searched() -> None:
    text = BODY.replace("}\n", '// @soho-cell {"schema_version": "9.0"}\n}\n', 1)
    assert read_ddl(text).time_unit_seconds == 1.0
