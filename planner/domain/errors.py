"""Errors of the planning-domain IR and its file formats."""

from __future__ import annotations

from pathlib import Path


class DomainError(Exception):
    """An invalid domain, problem or plan; the message names the element and what to change."""


class DomainFormatError(DomainError):
    """A domain or problem file that cannot be read; names the file and line."""

    def __init__(self, message: str, *, path: Path | str | None = None, line: int | None = None):
        where = ""
        if path is not None:
            where = f"{path}:{line}: " if line is not None else f"{path}: "
        super().__init__(where + message)
        self.path = None if path is None else Path(path)
        self.line = line
        self.reason = message
