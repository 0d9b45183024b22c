"""`GET /api/station`: the geometry the worker interface's top view is drawn from."""

from __future__ import annotations

import soho
from tests.kbservice.api.test_auth_api import _error
from tests.kbservice.support import Cell


def test_the_station_lists_every_located_place_and_the_fixed_objects(
    shared_cell: Cell, case_study: soho.KnowledgeBase
) -> None:
    _error(shared_cell.client.get("/api/station"), 401)
    response = shared_cell.client.get("/api/station", headers=shared_cell.login("anna"))
    assert response.status_code == 200, response.text
    station = response.json()
    knowledge = case_study.knowledge()
    assert {loc["iri"] for loc in station["locations"]} == {loc.iri for loc in knowledge.locations}
    p2 = next(loc for loc in station["locations"] if loc["id"] == "position_p2")
    pose = next(loc for loc in knowledge.locations if loc.iri == p2["iri"]).pose
    assert pose is not None and p2["pose"]["x"] == pose.position.x
    shaped = {o.iri for o in knowledge.objects if o.pose is not None and o.shape is not None}
    assert {o["iri"] for o in station["objects"]} == shaped
    track = station["robot_track"]
    assert track is not None and "LinearTrack" in track["classes"]
    assert track["size"]["x"] > 1.0  # the robot's base travels along it (metres)
