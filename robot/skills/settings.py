"""Everything tunable about task execution, in one frozen value."""

from __future__ import annotations

from dataclasses import dataclass, field

from robot.execution.control import ControlSettings
from robot.motion.planner import PlannerSettings
from robot.skills.ik import IKSettings
from robot.ssm import SSMParameters
from robot.timing.parametrize import TimingSettings


@dataclass(frozen=True, slots=True)
class ExecutorSettings:
    """Everything tunable about task execution."""

    planner: PlannerSettings = field(default_factory=PlannerSettings)
    timing: TimingSettings = field(default_factory=TimingSettings)
    control: ControlSettings = field(default_factory=ControlSettings)
    ik: IKSettings = field(default_factory=IKSettings)
    ssm: SSMParameters = field(default_factory=SSMParameters)
    planning_padding_m: float = 0.01  # clearance the planner keeps from obstacles
    goal_candidates: int = 4  # approach configurations handed to the planner per reach
    tool_approach_m: float = 0.10  # straight approach above a nut or a bracket
    straight_speed_mps: float = 0.25  # tool-point speed cap on straight moves
    prediction_horizon_s: float = 1.0  # the planner's worker prediction looks this far ahead
    hold_s: float = 5.0  # how long a stabilize task holds when the task does not say
    seat_press_m: float = 0.01  # press stroke seating a piece (pallet types without a bracket)
    unseat_lift_m: float = 0.02  # lift that frees a piece from its seat (no bracket)
    use_worker_process: bool = True  # plan in a crash-isolated process
    #: BIT* human-aware improvement per planned move while a worker is at work (a worker path
    #: was given); `planner.improve_time_s` applies otherwise. Wall-clock seconds.
    improve_with_worker_s: float = 0.3
