"""Logging of the cell service: one line per record, secrets redacted whatever their source.

The service itself never logs a password or a token; the filter is the second line of defence
against a client that puts one in a URL (`?token=…`) or a library that logs a header.
"""

from __future__ import annotations

import logging
import re

_SECRET = re.compile(
    r"(?i)(bearer\s+|(?:token|password|secret|soho_token)[\"']?\s*[=:]\s*[\"']?)[^\s&\"',;]+"
)


def redact(text: str) -> str:
    """Return `text` with token and password values replaced by `***`."""
    return _SECRET.sub(lambda m: f"{m.group(1)}***", text)


class RedactSecrets(logging.Filter):
    """Rewrite a record's message with `redact` (the record's arguments are folded in first)."""

    def filter(self, record: logging.LogRecord) -> bool:
        """Redact and keep the record."""
        message = record.getMessage()
        cleaned = redact(message)
        if cleaned != message:
            record.msg, record.args = cleaned, None
        return True


def configure_logging(level: str = "INFO") -> None:
    """Log to stderr with timestamps, through the redacting filter (uvicorn's loggers too)."""
    handler = logging.StreamHandler()
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)-7s %(name)s: %(message)s"))
    handler.addFilter(RedactSecrets())
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level)
    for name in ("uvicorn", "uvicorn.error", "uvicorn.access"):
        logger = logging.getLogger(name)
        logger.handlers[:] = []
        logger.propagate = True
