"""What `compile` returns: the domain, the problem, the trace, the diagnostics and the durations."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from compiler.trace import Trace
from planner.domain import Domain, Problem


class Severity(StrEnum):
    """How much a diagnostic matters: a warning changes what the plan can be, info explains."""

    WARNING = "warning"
    INFO = "info"


class DiagnosticCode(StrEnum):
    """What a diagnostic is about (stable strings for tests, logs and the interface)."""

    DURATION_FROM_OTHER_WORKERS = "duration-from-other-workers"
    DURATION_FROM_NOMINAL = "duration-from-nominal"
    NO_EXPERTISE = "no-expertise-level"
    NO_UNCERTAINTY = "no-duration-uncertainty"
    CLAMPED_TO_HORIZON = "clamped-to-horizon"
    ALTERNATIVE_DROPPED = "alternative-dropped"
    NORM_IGNORED = "norm-ignored"
    OCCUPANCY_UNCOVERED = "occupancy-not-exclusive"
    SUPPORT_TOO_SHORT = "support-too-short"
    NAME_CHANGED = "name-changed"


@dataclass(frozen=True, slots=True)
class CompileDiagnostic:
    """Something the user should know about the compiled domain: what, about which IRIs, and
    what they can do about it."""

    severity: Severity
    code: DiagnosticCode
    message: str
    iris: tuple[str, ...] = ()
    hint: str = ""


class DurationSource(StrEnum):
    """Where a value's δ (expected duration) came from."""

    OWN_RECORDS = "own-records"  # the worker's mean of successful executions
    OTHER_WORKERS = "other-workers"  # the pooled mean of the other workers' successful executions
    NOMINAL = "nominal"  # the function's hasDuration


@dataclass(frozen=True, slots=True)
class DurationEstimate:
    """How an agent value's bounds were derived (Eq. 4 for the worker; δ ± u for robots).

    `delta_s` and `spread_s` are seconds; the value's bounds are round((δ − spread) / unit),
    round((δ + spread) / unit), its nominal round(δ / unit) (half up, lower bound at least 1).
    `omega` is the uncertainty index used (None for robots, whose spread is the function's
    uncertainty); `records` the number of executions δ averages.
    """

    component: str
    value: str
    function: str
    agent: str
    delta_s: float
    spread_s: float
    omega: float | None
    source: DurationSource
    records: int


@dataclass(frozen=True, slots=True)
class CompilationResult:
    """A compiled domain and problem, with the way back to the ontology."""

    domain: Domain
    problem: Problem
    trace: Trace
    diagnostics: tuple[CompileDiagnostic, ...]
    durations: tuple[DurationEstimate, ...]

    def duration_of(self, component: str, value: str) -> DurationEstimate:
        """Return how the bounds of `component.value` were derived; KeyError if it has none."""
        for estimate in self.durations:
            if estimate.component == component and estimate.value == value:
                return estimate
        raise KeyError(f"{component}.{value} is not an agent value of this domain")

    def warnings(self) -> tuple[CompileDiagnostic, ...]:
        """Return the diagnostics of severity warning."""
        return tuple(d for d in self.diagnostics if d.severity is Severity.WARNING)
