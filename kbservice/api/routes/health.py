"""`/api/health` (the process answers) and `/api/ready` (the knowledge base is loaded)."""

from __future__ import annotations

from importlib import metadata

from fastapi import APIRouter
from fastapi.responses import JSONResponse

from kbservice.api.deps import ServiceDep
from kbservice.api.schemas.service import Health, Readiness
from kbservice.cell import LoadState

router = APIRouter(prefix="/api", tags=["service"])


def _version() -> str:
    try:
        return metadata.version("soho-cell")
    except metadata.PackageNotFoundError:
        return "0.1.0"


@router.get("/health", operation_id="health", response_model=Health, summary="Liveness")
def health() -> Health:
    """Return ok while the process serves requests."""
    return Health(version=_version())


@router.get(
    "/ready",
    operation_id="ready",
    response_model=Readiness,
    responses={503: {"model": Readiness, "description": "not ready yet, or loading failed"}},
    summary="Readiness: the knowledge base is loaded and reasoned",
)
def ready(service: ServiceDep) -> JSONResponse:
    """Return 200 when ready, else 503 with the state (loading, or failed and why)."""
    state = service.knowledge.state
    is_ready = service.ready
    detail = {
        LoadState.LOADING: "loading and reasoning the ontology",
        LoadState.READY: "ready" if is_ready else "creating the first users",
        LoadState.FAILED: service.knowledge.failure,
    }[state]
    readiness = Readiness(
        ready=is_ready,
        knowledge=state,
        detail=detail,
        error=None if is_ready else "not-ready",
        hint="" if is_ready else "wait and retry; a failed load names the file to fix",
    )
    return JSONResponse(readiness.model_dump(mode="json"), status_code=200 if is_ready else 503)
