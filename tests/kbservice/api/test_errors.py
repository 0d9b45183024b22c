"""Every failure answers `{error, detail, hint}`; no traceback ever reaches a client."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from kbservice.api.app import create_app
from kbservice.service import CellService
from tests.kbservice.api.test_auth_api import _error
from tests.kbservice.conftest import cell_settings
from tests.kbservice.support import Cell, api_client


def test_unknown_routes_and_methods(shared_cell: Cell) -> None:
    _error(shared_cell.client.get("/api/nothing-here"), 404, "no-such-route")
    _error(shared_cell.client.delete("/api/goals"), 405, "method-not-allowed")


def test_malformed_json_is_422_with_the_error_body(shared_cell: Cell) -> None:
    response = shared_cell.client.post(
        "/api/auth/login", content=b"{not json", headers={"content-type": "application/json"}
    )
    assert _error(response, 422, "invalid-request")["fields"]


def test_untrusted_host_headers_are_refused(shared_cell: Cell) -> None:
    response = shared_cell.client.get("/api/health", headers={"host": "attacker.example"})
    assert "attacker.example" in _error(response, 400, "untrusted-host")["detail"]


def test_security_headers_and_no_caching_of_api_answers(shared_cell: Cell) -> None:
    response = shared_cell.client.get("/api/health")
    assert response.headers["x-content-type-options"] == "nosniff"
    assert response.headers["cache-control"] == "no-store"
    assert response.headers["x-frame-options"] == "DENY"


@pytest.fixture
def broken_app(tmp_path: Path, service_cache: Path) -> Iterator[TestClient]:
    settings = cell_settings(tmp_path, service_cache, demo_users=False)
    app = create_app(settings, service=CellService(settings, announce=lambda _: None))

    @app.get("/api/boom")
    def boom() -> None:
        raise RuntimeError("secret internal state")

    with TestClient(app, raise_server_exceptions=False) as client:
        yield client


def test_an_internal_error_is_500_with_an_incident_id_and_no_traceback(
    broken_app: TestClient,
) -> None:
    response = broken_app.get("/api/boom")
    body = _error(response, 500, "internal-error")
    assert "incident" in body["detail"]
    assert "Traceback" not in response.text and "secret internal state" not in response.text


def test_the_worker_page_and_the_offline_api_docs_are_served(shared_cell: Cell) -> None:
    with api_client(shared_cell.url) as client:
        page = client.get("/")
        assert page.status_code == 200 and "/api/docs" in page.text
        docs = client.get("/api/docs")
        assert docs.status_code == 200 and "/api/docs/static/swagger-ui-bundle.js" in docs.text
        assert "cdn" not in docs.text.lower()
        assert client.get("/api/docs/static/swagger-ui-bundle.js").status_code == 200


def test_cors_is_off_by_default_and_follows_the_settings(
    tmp_path: Path, service_cache: Path
) -> None:
    origin = "http://tablet.station-3.local"
    preflight = {"Origin": origin, "Access-Control-Request-Method": "GET"}
    for origins, allowed in (((), False), ((origin,), True)):
        settings = cell_settings(
            tmp_path / str(allowed), service_cache, demo_users=False, cors_origins=origins
        )
        app = create_app(settings, service=CellService(settings, announce=lambda _: None))
        with TestClient(app) as client:
            response = client.options("/api/goals", headers=preflight)
            assert (response.headers.get("access-control-allow-origin") == origin) is allowed
            assert client.get("/api/health", headers={"Origin": origin}).status_code == 200
