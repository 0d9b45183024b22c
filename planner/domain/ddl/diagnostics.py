"""What reading a DDL/PDL file reports besides its result: warnings about tolerated quirks."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

from planner.domain.model import Domain, Problem


class FormatWarningKind(StrEnum):
    """The quirks of real files the reader accepts, each with the mapping it applied."""

    REDECLARED_COMPONENT = "redeclared-component"  # the last declaration wins
    REDECLARED_TYPE = "redeclared-type"  # COMP_TYPE: the last declaration wins
    REDECLARED_PARAMETER_TYPE = "redeclared-parameter-type"  # PAR_TYPE: the last wins
    DUPLICATE_VALUE = "duplicate-value"  # a value twice in a signature or VALUE blocks; collapsed
    DUPLICATE_SUCCESSOR = "duplicate-successor"  # an entry twice in MEETS { }; collapsed
    VALUE_WITHOUT_BLOCK = "value-without-block"  # in the signature, no VALUE block: dropped
    UNDECLARED_VALUE = "undeclared-value"  # a VALUE block for a value not in the signature
    UNUSED_TYPE = "unused-type"  # a COMP_TYPE no COMPONENT uses: not in the IR
    TIMELINE_MISMATCH = "timeline-mismatch"  # Component.other_timeline: the component's is used
    SHARED_EXTERNAL_TYPE = "shared-external-type"  # a type on external and other timelines
    NON_GOAL_RELATION = "non-goal-relation"  # a problem relation on a fact (PLATINUm: goals only)
    DOMAIN_NAME_MISMATCH = "domain-name-mismatch"  # PROBLEM (DOMAIN x) for a domain named y
    IGNORED_PART = "ignored-part"  # a PROBLEM after a DOMAIN (or the reverse) was not read
    STALE_METADATA = "stale-metadata"  # an @soho-cell entry that no longer fits the file


@dataclass(frozen=True, slots=True)
class FormatWarning:
    """One tolerated quirk: what, where, and what the reader did about it."""

    kind: FormatWarningKind
    subject: str  # the element concerned: a component, type, value or token name
    message: str
    path: Path | None = None
    line: int | None = None
    column: int | None = None

    def __str__(self) -> str:
        where = "" if self.path is None else str(self.path)
        if self.line is not None:
            where += f":{self.line}:{self.column}" if where else f"line {self.line}"
        return f"{where}: {self.message}" if where else self.message


@dataclass(frozen=True, slots=True)
class DomainReading:
    """A domain read from DDL, with the warnings the reading produced (in file order)."""

    domain: Domain
    warnings: tuple[FormatWarning, ...] = ()


@dataclass(frozen=True, slots=True)
class ProblemReading:
    """A problem read from PDL, with the warnings the reading produced (in file order)."""

    problem: Problem
    warnings: tuple[FormatWarning, ...] = ()
