"""`/api/goals…`, `/api/agents…`, `/api/functions/{id}`, `/api/locations`: the cell's model.

Every answer carries full IRIs and readable names; ids in paths are IRI local names (the IRI,
name or label work too). docs/api.md maps the original service's 15 query kinds onto these.

The routes are coroutines: they read the frozen snapshot and never block, so they run on the
event loop without a hop to the thread pool.
"""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

import soho
from kbservice.api.deps import CurrentUser, ServiceDep
from kbservice.api.errors import errors
from kbservice.api.schemas.knowledge import (
    AgentFunction,
    AgentPublic,
    FunctionPublic,
    GoalDetail,
    GoalSummary,
    LocationPublic,
    TaskImplementation,
    agent_public,
    function_public,
    goal_detail,
    goal_summary,
    location_public,
    opt_ref,
    ref,
    task_node,
)
from kbservice.errors import NotFoundError

router = APIRouter(prefix="/api", tags=["knowledge"])
_ERRORS = errors(401, 404)


@router.get(
    "/goals",
    operation_id="list_goals",
    response_model=list[GoalSummary],
    responses=errors(401),
    summary="The production goals (`get_goals`)",
)
async def list_goals(user: CurrentUser, service: ServiceDep) -> list[GoalSummary]:
    """Return every goal with its methods."""
    catalog = service.knowledge.catalog()
    return [goal_summary(catalog, g) for g in catalog.knowledge.goals]


@router.get(
    "/goals/{goal_id}",
    operation_id="get_goal",
    response_model=GoalDetail,
    responses=_ERRORS,
    summary="A goal with its methods and task trees (`get_goal_methods`, `get_goal_tasks`)",
)
async def get_goal(goal_id: str, user: CurrentUser, service: ServiceDep) -> GoalDetail:
    """Return the goal, each method with its task tree down to the functions."""
    catalog = service.knowledge.catalog()
    return goal_detail(catalog, catalog.goal(goal_id))


@router.get(
    "/goals/{goal_id}/functions",
    operation_id="list_goal_functions",
    response_model=list[FunctionPublic],
    responses=_ERRORS,
    summary="The functions a goal needs (`get_goal_functions`)",
)
async def list_goal_functions(
    goal_id: str,
    user: CurrentUser,
    service: ServiceDep,
    method: Annotated[str | None, Query(description="only this method's functions")] = None,
) -> list[FunctionPublic]:
    """Return the functions in the goal's task trees."""
    catalog = service.knowledge.catalog()
    goal = catalog.goal(goal_id)
    chosen = None if method is None else catalog.method(goal, method)
    return [function_public(catalog, f) for f in catalog.goal_functions(goal, chosen)]


@router.get(
    "/goals/{goal_id}/tasks/{task_id}",
    operation_id="get_task_implementation",
    response_model=TaskImplementation,
    responses=_ERRORS,
    summary="How a task of a goal is carried out (`get_task_implementation`)",
)
async def get_task_implementation(
    goal_id: str,
    task_id: str,
    user: CurrentUser,
    service: ServiceDep,
    method: Annotated[str | None, Query(description="look only in this method")] = None,
) -> TaskImplementation:
    """Return the task's subtree and the functions that implement it."""
    catalog = service.knowledge.catalog()
    goal = catalog.goal(goal_id)
    chosen = None if method is None else catalog.method(goal, method)
    task = catalog.task(task_id)
    if task.iri not in catalog.goal_tasks(goal, chosen):
        where = f"method {chosen.name}" if chosen else f"goal {goal.name}"
        raise NotFoundError(
            f"task {task.name} is not part of {where}",
            code="task-not-in-goal",
            hint=f"GET /api/goals/{goal_id} shows the goal's task trees",
        )
    return TaskImplementation(
        goal=ref(catalog, goal.iri),
        method=opt_ref(catalog, chosen.iri if chosen else None),
        task=task_node(catalog, task.iri),
        functions=[function_public(catalog, f) for f in catalog.functions_below([task.iri])],
    )


@router.get(
    "/agents",
    operation_id="list_agents",
    response_model=list[AgentPublic],
    responses=errors(401),
    summary="Workers and robots (`get_workers`, `get_cobots`)",
)
async def list_agents(
    user: CurrentUser,
    service: ServiceDep,
    kind: Annotated[soho.AgentKind | None, Query(description="only humans or robots")] = None,
) -> list[AgentPublic]:
    """Return the agents with their capabilities."""
    catalog = service.knowledge.catalog()
    return [
        agent_public(catalog, a) for a in catalog.knowledge.agents if kind is None or a.kind is kind
    ]


@router.get(
    "/agents/{agent_id}",
    operation_id="get_agent",
    response_model=AgentPublic,
    responses=_ERRORS,
    summary="An agent's capabilities (`get_worker_skills`, `get_cobot_capabilities`)",
)
async def get_agent(agent_id: str, user: CurrentUser, service: ServiceDep) -> AgentPublic:
    """Return one agent."""
    catalog = service.knowledge.catalog()
    return agent_public(catalog, catalog.agent(agent_id))


@router.get(
    "/agents/{agent_id}/functions",
    operation_id="list_agent_functions",
    response_model=list[AgentFunction],
    responses=_ERRORS,
    summary="What an agent can perform, optionally for one goal "
    "(`get_worker_functions[_by_goal]`, `get_cobot_functions[_by_goal]`)",
)
async def list_agent_functions(
    agent_id: str,
    user: CurrentUser,
    service: ServiceDep,
    goal: Annotated[str | None, Query(description="only the functions this goal needs")] = None,
) -> list[AgentFunction]:
    """Return the agent's functions, each asserted or inferred from capabilities."""
    catalog = service.knowledge.catalog()
    agent = catalog.agent(agent_id)
    chosen = None if goal is None else catalog.goal(goal)
    return [
        AgentFunction(function=function_public(catalog, f), provenance=p)
        for f, p in catalog.agent_functions(agent, chosen)
    ]


@router.get(
    "/functions/{function_id}",
    operation_id="get_function",
    response_model=FunctionPublic,
    responses=_ERRORS,
    summary="A function: duration, performers, target and locations (`get_function_effects`)",
)
async def get_function(function_id: str, user: CurrentUser, service: ServiceDep) -> FunctionPublic:
    """Return one function with its instructions."""
    catalog = service.knowledge.catalog()
    return function_public(catalog, catalog.function(function_id))


@router.get(
    "/locations",
    operation_id="list_locations",
    response_model=list[LocationPublic],
    responses=errors(401),
    summary="The production locations with their poses (for the station's top view)",
)
async def list_locations(user: CurrentUser, service: ServiceDep) -> list[LocationPublic]:
    """Return every location."""
    return [location_public(loc) for loc in service.knowledge.knowledge().locations]
