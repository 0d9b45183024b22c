"""`/api/station`: the geometry of the station (the worker interface's top view)."""

from __future__ import annotations

from fastapi import APIRouter

from kbservice.api.deps import CurrentUser, ServiceDep
from kbservice.api.errors import errors
from kbservice.api.schemas.station import StationPublic, station_public

router = APIRouter(prefix="/api", tags=["knowledge"])


@router.get(
    "/station",
    operation_id="get_station",
    response_model=StationPublic,
    responses=errors(401),
    summary="The station's top view: locations and fixed objects with poses and sizes",
)
async def get_station(user: CurrentUser, service: ServiceDep) -> StationPublic:
    """Return the locations and the fixed objects (table, track, obstacles) in metres."""
    return station_public(service.knowledge.knowledge())
