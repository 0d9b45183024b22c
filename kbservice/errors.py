"""Errors of the cell service: one root, each with a stable code, an HTTP status and a fix.

The HTTP edge (`kbservice.api.errors`) turns every one of them, and the knowledge base's,
compiler's and planner's errors, into `{"error": code, "detail": …, "hint": …}`. Nothing below
the API layer knows about HTTP beyond the status number carried here.
"""

from __future__ import annotations

from collections.abc import Mapping


class ServiceError(Exception):
    """Root of the service's errors: `code` (stable, kebab-case), `status` (HTTP), `hint`."""

    code = "service-error"
    status = 400

    def __init__(self, detail: str, *, hint: str = "", code: str | None = None) -> None:
        super().__init__(detail)
        self.detail = detail
        self.hint = hint
        if code is not None:
            self.code = code

    def extra(self) -> Mapping[str, object]:
        """Return additional fields for the error body (e.g. a validation report)."""
        return {}


class BadRequestError(ServiceError):
    """A request the service understood but cannot carry out as asked."""

    code = "bad-request"
    status = 400


class UnauthorizedError(ServiceError):
    """No valid session token (missing, unknown, expired or revoked) or wrong credentials."""

    code = "unauthorized"
    status = 401


class ForbiddenError(ServiceError):
    """An authenticated user asking for something their role does not allow."""

    code = "forbidden"
    status = 403


class NotFoundError(ServiceError):
    """A worker, goal, agent, function, plan, session or task that does not exist."""

    code = "not-found"
    status = 404


class ConflictError(ServiceError):
    """A request that contradicts the current state (a user that exists, a running session)."""

    code = "conflict"
    status = 409


class UnprocessableError(ServiceError):
    """Input that is well-formed but invalid (an ontology that does not validate, a bad plan)."""

    code = "unprocessable"
    status = 422


class InvalidOntologyError(UnprocessableError):
    """An uploaded ontology that cannot be loaded, is inconsistent or does not validate."""

    code = "invalid-ontology"

    def __init__(
        self, detail: str, *, hint: str = "", report: Mapping[str, object] | None = None
    ) -> None:
        super().__init__(detail, hint=hint)
        self.report: Mapping[str, object] = report or {}

    def extra(self) -> Mapping[str, object]:
        """Return the validation report."""
        return {"report": self.report}


class RateLimitedError(ServiceError):
    """Too many attempts (logins); `retry_after_s` says when to try again."""

    code = "rate-limited"
    status = 429

    def __init__(self, detail: str, *, retry_after_s: float, hint: str = "") -> None:
        super().__init__(detail, hint=hint)
        self.retry_after_s = retry_after_s


class NotReadyError(ServiceError):
    """The knowledge base is still loading, or failed to load."""

    code = "not-ready"
    status = 503
