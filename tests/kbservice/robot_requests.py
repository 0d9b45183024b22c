"""Robot task requests as the executive sends them, for the robot ports' tests."""

from __future__ import annotations

from planner.executive import RobotTaskRequest

LUS = "https://soho-cell.org/ontologies/lus_cell#"


def robot_request(
    task_id: str = "t1",
    *,
    function: str | None = None,
    value: str = "v",
    expected_s: float = 30.0,
    bounds_s: tuple[float, float | None] = (10.0, 60.0),
    latest_end_s: float | None = None,
    until_released: bool = False,
) -> RobotTaskRequest:
    """Return the first plan's request of the case study's UR10e for `task_id`."""
    return RobotTaskRequest(
        task_id=task_id,
        token=task_id.rsplit("-", maxsplit=1)[-1],
        component="Cobot",
        agent=LUS + "ur10e",
        value=value,
        function=function,
        plan_version=1,
        requested_s=0.0,
        expected_s=expected_s,
        bounds_s=bounds_s,
        latest_end_s=latest_end_s,
        until_released=until_released,
    )
