"""Errors of the knowledge base. Each names the file, line or IRI and says what to do."""

from __future__ import annotations

from pathlib import Path


class SohoError(Exception):
    """Root of the knowledge base's errors."""

    def __init__(self, message: str, *, hint: str = "") -> None:
        super().__init__(message)
        self.message = message
        self.hint = hint

    def __str__(self) -> str:
        return f"{self.message}\n  hint: {self.hint}" if self.hint else self.message


class InputError(SohoError):
    """A file that cannot be read as an ontology: missing, unreadable, unparseable, unknown."""

    def __init__(
        self,
        message: str,
        *,
        path: Path | str | None = None,
        line: int | None = None,
        column: int | None = None,
        hint: str = "",
    ) -> None:
        where = ""
        if path is not None:
            where = str(path)
            if line is not None:
                where += f":{line}"
                if column is not None:
                    where += f":{column}"
            where += ": "
        super().__init__(where + message, hint=hint)
        self.path = None if path is None else Path(path)
        self.line = line
        self.column = column


class InconsistentOntologyError(SohoError):
    """The reasoner proved the ontology inconsistent; `clashes` names what contradicts what."""

    def __init__(self, message: str, *, clashes: tuple[str, ...] = (), hint: str = "") -> None:
        detail = "".join(f"\n  - {c}" for c in clashes)
        super().__init__(message + detail, hint=hint)
        self.clashes = clashes


class ReasonerError(SohoError):
    """The reasoner could not run (no Java, a crash, a timeout)."""


class QueryError(SohoError):
    """A query named something the knowledge base does not hold."""
