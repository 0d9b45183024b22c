"""Health, readiness, the served ontology and the audit log."""

from __future__ import annotations

from pydantic import Field

from kbservice.api.schemas.common import Public
from kbservice.cell import LoadState


class Health(Public):
    """The process answers."""

    status: str = "ok"
    version: str


class Readiness(Public):
    """Whether the knowledge base and the records are ready to serve."""

    ready: bool
    knowledge: LoadState
    detail: str
    error: str | None = Field(default=None, description="`not-ready` when not ready")
    hint: str = ""


class ServedOntologyPublic(Public):
    """What the cell serves now."""

    files: list[str]
    origin: str = Field(description="settings, upload or bundled")
    sha256: str
    loaded_at: str
    load_seconds: float
    goals: int
    workers: int
    functions: int
    reasoner: str


class UploadAccepted(Public):
    """An uploaded ontology that validated and is served now."""

    served: ServedOntologyPublic
    warnings: int = Field(description="validation warnings (the upload conforms)")


class AuditEntryPublic(Public):
    """One access to a worker's data."""

    id: int
    at: str
    actor: str
    role: str
    action: str
    subject: str
    outcome: str
    detail: str
