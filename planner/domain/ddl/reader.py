"""Read PLATINUm DDL (domains) and PDL (problems) into the IR.

`read_ddl`/`read_pdl` return the IR; the `…_with_warnings` forms also return the quirks they
tolerated (re-declared components, duplicate values, …), each with its line.
"""

from __future__ import annotations

from pathlib import Path

from planner.domain.ddl.comment_block import find_comment_block
from planner.domain.ddl.context import BuildContext
from planner.domain.ddl.diagnostics import DomainReading, FormatWarningKind, ProblemReading
from planner.domain.ddl.domain_builder import build_domain
from planner.domain.ddl.lexer import tokenize
from planner.domain.ddl.parser import parse_tokens
from planner.domain.ddl.problem_builder import build_problem
from planner.domain.errors import DomainFormatError
from planner.domain.json_schema import SchemaLocation, SchemaName
from planner.domain.model import Domain, Problem


def read_ddl(text: str, *, source: Path | str | None = None) -> Domain:
    """Return the domain a DDL text declares; raise DomainFormatError with file, line, column."""
    return read_ddl_with_warnings(text, source=source).domain


def read_pdl(text: str, domain: Domain, *, source: Path | str | None = None) -> Problem:
    """Return the problem a PDL text declares for `domain`; raise DomainFormatError."""
    return read_pdl_with_warnings(text, domain, source=source).problem


def read_ddl_with_warnings(text: str, *, source: Path | str | None = None) -> DomainReading:
    """Return the domain a DDL text declares and the warnings reading it produced."""
    tokens = tokenize(text, source=source)
    parsed = parse_tokens(tokens)
    ctx = BuildContext(tokens)
    if parsed.domain is None:
        raise DomainFormatError(
            "this file holds a PROBLEM, not a DOMAIN; read it as PDL with its domain",
            path=source,
            line=1,
        )
    if parsed.problem is not None:
        ctx.warn(
            FormatWarningKind.IGNORED_PART,
            parsed.problem.name,
            f"the PROBLEM {parsed.problem.name} after the domain is not read; read it as PDL",
            parsed.problem.offset,
        )
    block = find_comment_block(
        text, source=source, schema=SchemaLocation(SchemaName.DOMAIN, "ddlComment"), what="domain"
    )
    comment_offset = 0 if block is None else tokens.line_starts[block.line - 1]
    domain = build_domain(
        parsed.domain,
        None if block is None else block.document,
        ctx,
        comment_offset=comment_offset,
    )
    return DomainReading(domain, tuple(ctx.warnings))


def read_pdl_with_warnings(
    text: str, domain: Domain, *, source: Path | str | None = None
) -> ProblemReading:
    """Return the problem a PDL text declares for `domain` and the warnings it produced."""
    tokens = tokenize(text, source=source)
    parsed = parse_tokens(tokens)
    ctx = BuildContext(tokens)
    if parsed.problem is None:
        raise DomainFormatError(
            "this file holds a DOMAIN but no PROBLEM; read it as DDL",
            path=source,
            line=1,
        )
    if parsed.domain is not None:
        ctx.warn(
            FormatWarningKind.IGNORED_PART,
            parsed.domain.name,
            f"the DOMAIN {parsed.domain.name} before the problem is not read; the problem is "
            f"read against domain {domain.name}",
            parsed.domain.offset,
        )
    block = find_comment_block(
        text,
        source=source,
        schema=SchemaLocation(SchemaName.PROBLEM, "pdlComment"),
        what="problem",
    )
    problem = build_problem(parsed.problem, domain, None if block is None else block.document, ctx)
    return ProblemReading(problem, tuple(ctx.warnings))
