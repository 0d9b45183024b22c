"""Goals, task trees, agents, functions and locations over HTTP, and the 15 original queries."""

from __future__ import annotations

from typing import Any

import pytest

import soho
from kbservice.cell.catalog import Catalog
from tests.kbservice.api.test_auth_api import _error
from tests.kbservice.support import Cell

LUS = "https://soho-cell.org/ontologies/lus_cell#"


@pytest.fixture(scope="module")
def headers(shared_cell: Cell) -> dict[str, str]:
    return shared_cell.login("integrator")


def _get(cell: Cell, path: str, headers: dict[str, str], **params: str) -> Any:
    response = cell.client.get(path, headers=headers, params=params)
    assert response.status_code == 200, response.text
    return response.json()


def _leaves(node: dict[str, Any]) -> set[str]:
    if not node["children"]:
        return {node["iri"]} if node["kind"] == "function" else set()
    return set().union(*(_leaves(c) for c in node["children"]))


def test_goals_carry_iris_names_labels_and_methods(
    shared_cell: Cell, headers: dict[str, str], catalog: Catalog
) -> None:
    goals = _get(shared_cell, "/api/goals", headers)
    assert [(g["iri"], g["label"]) for g in goals] == [
        (g.iri, g.label) for g in catalog.knowledge.goals
    ]
    assert goals[0]["name"] == "Process a 0218 pallet"
    assert goals[0]["methods"][0]["iri"].startswith(LUS)


def test_a_goals_task_tree_reaches_exactly_the_goals_functions(
    shared_cell: Cell, headers: dict[str, str], catalog: Catalog
) -> None:
    detail = _get(shared_cell, "/api/goals/1121", headers)  # by label
    assert detail["iri"] == f"{LUS}goal_1121"
    leaves = set().union(*(_leaves(t) for m in detail["methods"] for t in m["tasks"]))
    functions = {f["iri"] for f in _get(shared_cell, "/api/goals/goal_1121/functions", headers)}
    assert leaves == functions
    assert functions == {f.iri for f in catalog.goal_functions(catalog.goal("goal_1121"))}
    kinds = {n["kind"] for m in detail["methods"] for n in m["tasks"]}
    assert kinds <= {k.value for k in soho.TaskKind}


def test_agents_and_their_functions_by_goal(
    shared_cell: Cell, headers: dict[str, str], catalog: Catalog
) -> None:
    robots = _get(shared_cell, "/api/agents", headers, kind="robot")
    assert [r["id"] for r in robots] == ["ur10e"]
    assert robots[0]["capabilities"] and robots[0]["functions"] > 0
    everything = _get(shared_cell, "/api/agents/ur10e/functions", headers)
    for_goal = _get(shared_cell, "/api/agents/ur10e/functions", headers, goal="goal_0218")
    assert 0 < len(for_goal) < len(everything)
    needed = {f.iri for f in catalog.goal_functions(catalog.goal("goal_0218"))}
    assert {f["function"]["iri"] for f in for_goal} == {
        f["function"]["iri"] for f in everything
    } & needed
    assert {f["provenance"] for f in everything} == {"inferred"}  # from capabilities


def test_a_function_has_its_performers_target_locations_and_instructions(
    shared_cell: Cell, headers: dict[str, str], catalog: Catalog
) -> None:
    human = next(
        f
        for f in catalog.knowledge.functions.values()
        if f.performed_by(soho.AgentKind.HUMAN) and catalog.knowledge.instructions_for(f.iri)
    )
    body = _get(shared_cell, f"/api/functions/{human.iri.rsplit('#', 1)[1]}", headers)
    assert body["iri"] == human.iri and body["duration_s"] == human.duration
    assert {p["agent"]["iri"] for p in body["performers"]} == {p.agent for p in human.performers}
    assert body["instructions"] and body["instructions"][0]["plain"]
    assert (body["target"] or {}).get("iri") == human.target


def test_task_implementation_and_its_404(
    shared_cell: Cell, headers: dict[str, str], catalog: Catalog
) -> None:
    goal = catalog.goal("goal_0218")
    root = catalog.knowledge.methods[goal.methods[0]].tasks[0]
    local = root.rsplit("#", 1)[1]
    body = _get(shared_cell, f"/api/goals/goal_0218/tasks/{local}", headers)
    assert body["task"]["iri"] == root and body["goal"]["iri"] == goal.iri
    assert {f["iri"] for f in body["functions"]} == {f.iri for f in catalog.functions_below([root])}
    other = catalog.goal("goal_1121")
    foreign = catalog.knowledge.methods[other.methods[0]].tasks[0]
    if foreign not in catalog.goal_tasks(goal):
        response = shared_cell.client.get(
            f"/api/goals/goal_0218/tasks/{foreign.rsplit('#', 1)[1]}", headers=headers
        )
        _error(response, 404, "task-not-in-goal")


def test_locations_have_poses(shared_cell: Cell, headers: dict[str, str]) -> None:
    locations = _get(shared_cell, "/api/locations", headers)
    assert {loc["label"] for loc in locations} >= {"p0", "p1", "p2", "p3"}
    assert all(loc["pose"] is not None for loc in locations if loc["label"].startswith("p"))


def test_unknown_names_are_404_with_the_known_ones(
    shared_cell: Cell, headers: dict[str, str]
) -> None:
    body = _error(shared_cell.client.get("/api/goals/9999", headers=headers), 404, "unknown-goal")
    assert "goal_1121" in body["detail"]
    _error(shared_cell.client.get("/api/agents/r2d2", headers=headers), 404, "unknown-agent")
    response = shared_cell.client.get("/api/goals/goal_0218/functions?method=nope", headers=headers)
    _error(response, 404, "unknown-method")


# The original knowledge service's query kinds (`ApiQueryType`) and the route answering each
# (docs/api.md has the same table). The original answered two of them.
ORIGINAL_QUERIES = {
    "get_workers": "/api/agents?kind=human",
    "get_worker_profile": "/api/workers/worker_anna",
    "get_worker_skills": "/api/agents/worker_anna",
    "get_worker_functions": "/api/agents/worker_anna/functions",
    "get_worker_functions_by_goal": "/api/agents/worker_anna/functions?goal=goal_1121",
    "get_cobots": "/api/agents?kind=robot",
    "get_cobot_capabilities": "/api/agents/ur10e",
    "get_cobot_functions": "/api/agents/ur10e/functions",
    "get_cobot_functions_by_goal": "/api/agents/ur10e/functions?goal=goal_1121",
    "get_function_effects": "/api/functions/{function}",
    "get_goals": "/api/goals",
    "get_goal_methods": "/api/goals/goal_1121",
    "get_goal_tasks": "/api/goals/goal_1121",
    "get_goal_functions": "/api/goals/goal_1121/functions?method={method}",
    "get_task_implementation": "/api/goals/goal_1121/tasks/{task}?method={method}",
}


@pytest.mark.parametrize("query", sorted(ORIGINAL_QUERIES))
def test_every_original_query_kind_has_an_answering_route(
    query: str, shared_cell: Cell, catalog: Catalog
) -> None:
    goal = catalog.goal("goal_1121")
    method = catalog.knowledge.methods[goal.methods[0]]
    path = ORIGINAL_QUERIES[query].format(
        function=catalog.goal_functions(goal)[0].iri.rsplit("#", 1)[1],
        method=method.iri.rsplit("#", 1)[1],
        task=method.tasks[0].rsplit("#", 1)[1],
    )
    response = shared_cell.client.get(path, headers=shared_cell.login("anna"))
    assert response.status_code == 200, response.text
    body = response.json()
    assert body, f"{query}: {path} answered nothing"
    assert LUS in response.text  # full IRIs
