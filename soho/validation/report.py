"""What validation found: violations and warnings with where, which rule and the fix."""

from __future__ import annotations

from dataclasses import dataclass

from soho.model import Diagnostic, Severity
from soho.query.view import local_name


@dataclass(frozen=True, slots=True)
class Violation:
    """One failed constraint: where (focus node, path, file, line), which rule, and the fix."""

    severity: Severity
    focus: str
    path: str | None
    rule: str  # shape name and constraint component, e.g. "FunctionDuration/MinCount"
    message: str
    hint: str
    value: str | None = None
    file: str | None = None
    line: int | None = None

    def as_diagnostic(self) -> Diagnostic:
        """Return the violation as a generic diagnostic."""
        where = f" ({local_name(self.path)})" if self.path else ""
        return Diagnostic(
            self.severity,
            f"shacl:{self.rule}",
            f"{local_name(self.focus)}{where}: {self.message}",
            self.hint,
            self.focus,
            self.file,
            self.line,
        )


@dataclass(frozen=True, slots=True)
class ValidationReport:
    """The result of validation; `conforms` is False when any violation (not warning) was found."""

    violations: tuple[Violation, ...]

    @property
    def conforms(self) -> bool:
        """Return whether no constraint of severity violation failed."""
        return not any(v.severity is Severity.ERROR for v in self.violations)

    @property
    def errors(self) -> tuple[Violation, ...]:
        """Return the violations of severity violation."""
        return tuple(v for v in self.violations if v.severity is Severity.ERROR)

    @property
    def warnings(self) -> tuple[Violation, ...]:
        """Return the violations of severity warning or info."""
        return tuple(v for v in self.violations if v.severity is not Severity.ERROR)
