"""The OpenAPI document: stable operation ids, a response model on every route, error bodies."""

from __future__ import annotations

from typing import Any

import pytest

from tests.kbservice.support import Cell

#: Clients generate code from these ids: renaming one is a breaking change.
STABLE_OPERATION_IDS = {
    "change_password",
    "compile",
    "create_plan",
    "get_plan",
    "get_plan_gantt",
    "get_agent",
    "get_function",
    "get_goal",
    "get_ontology",
    "get_performance_matrix",
    "get_session",
    "get_task",
    "get_task_implementation",
    "get_worker",
    "get_worker_performance",
    "health",
    "list_agent_functions",
    "list_agents",
    "list_audit",
    "list_goal_functions",
    "list_goals",
    "list_locations",
    "list_session_events",
    "list_sessions",
    "list_workers",
    "login",
    "logout",
    "me",
    "ready",
    "start_session",
    "stop_session",
    "stream_session_events",
    "task_completed",
    "task_failed",
    "task_started",
    "update_preferences",
    "upload_ontology",
}


@pytest.fixture(scope="module")
def openapi(shared_cell: Cell) -> dict[str, Any]:
    return shared_cell.client.get("/api/openapi.json").json()  # type: ignore[no-any-return]


def _operations(openapi: dict[str, Any]) -> list[tuple[str, str, dict[str, Any]]]:
    return [
        (path, method, operation)
        for path, item in openapi["paths"].items()
        for method, operation in item.items()
    ]


def test_operation_ids_are_the_stable_ones(openapi: dict[str, Any]) -> None:
    ids = [op["operationId"] for _, _, op in _operations(openapi)]
    assert len(ids) == len(set(ids))
    assert set(ids) >= STABLE_OPERATION_IDS


def test_every_route_is_under_api_with_a_typed_success_response(openapi: dict[str, Any]) -> None:
    for path, method, operation in _operations(openapi):
        assert path.startswith("/api/"), path
        success = next(v for k, v in operation["responses"].items() if k.startswith("2"))
        content = success.get("content", {})
        schema = next(iter(content.values()), {}).get("schema", {})
        streamed = {"image/svg+xml", "text/event-stream"} & set(content)
        assert schema.get("$ref") or schema.get("type") == "array" or streamed, (
            f"{method.upper()} {path} has no response model"
        )


def test_authenticated_routes_document_the_error_bodies(openapi: dict[str, Any]) -> None:
    for path, method, operation in _operations(openapi):
        if operation["operationId"] in {"health", "ready"}:
            continue
        for status in ("401", "422"):
            if status == "401" and operation["operationId"] == "login":
                continue
            schema = operation["responses"][status]["content"]["application/json"]["schema"]
            assert schema["$ref"].endswith("/ErrorBody"), (method, path, status)
