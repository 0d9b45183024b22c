"""PLATINUm DDL v3 (domains) and PDL (problems): reader, writer, and the reader's warnings."""

from planner.domain.ddl.diagnostics import (
    DomainReading,
    FormatWarning,
    FormatWarningKind,
    ProblemReading,
)
from planner.domain.ddl.reader import (
    read_ddl,
    read_ddl_with_warnings,
    read_pdl,
    read_pdl_with_warnings,
)
from planner.domain.ddl.writer import write_ddl, write_pdl

__all__ = [
    "DomainReading",
    "FormatWarning",
    "FormatWarningKind",
    "ProblemReading",
    "read_ddl",
    "read_ddl_with_warnings",
    "read_pdl",
    "read_pdl_with_warnings",
    "write_ddl",
    "write_pdl",
]
