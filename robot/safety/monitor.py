"""The fail-safe speed monitor: turns separation measurements into the override of each tick."""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass

from robot.safety.law import ramp_limited, speed_override
from robot.safety.measurement import SeparationMeasurement
from robot.safety.parameters import SSMParameters


class MonitorStatus(enum.Enum):
    """Why the monitor chose the override of a tick."""

    FREE = "free"  # the law allows full speed
    LIMITED = "limited"  # the law slows the robot down (0 < s < 1)
    PROTECTIVE_STOP = "protective_stop"  # the law stops the robot: S <= C, or S <= S0 approaching
    NO_DATA = "no_data"  # no measurement of the worker
    STALE = "stale"  # the newest measurement is older than stale_after_s
    INVALID = "invalid"  # the measurement holds NaN or infinite values
    CLOCK_FAULT = "clock_fault"  # time went backwards, or a measurement is stamped in the future
    OVERRUN = "overrun"  # the control tick overran its budget


@dataclass(frozen=True)
class MonitorDecision:
    """The outcome of one tick: the override applied, what the law asked for, and why."""

    time_s: float
    override: float  # s applied this tick, after the ramp
    law_override: float  # s the law (or the fault rule) asked for, before the ramp
    status: MonitorStatus
    measurement: SeparationMeasurement | None  # the governing measurement, if any


@dataclass(frozen=True)
class MonitorReport:
    """What the monitor saw since it was created."""

    ticks: int
    stop_events: int  # transitions from moving (s > 0) to stopped (s = 0)
    stopped_ticks: int
    overruns: int
    no_data_ticks: int
    stale_ticks: int
    invalid_ticks: int
    clock_faults: int
    min_separation_m: float  # over valid measurements; inf when there was none
    min_separation_time_s: float  # NaN when there was none


class SpeedMonitor:
    """Fail-safe speed-and-separation monitor of one robot.

    It starts stopped (s = 0) and ramps up. Missing, stale, invalid or future-stamped data, time
    running backwards and tick overruns give s = 0; decreases apply at once, increases are limited
    to `ramp_up_per_s`.
    """

    def __init__(self, params: SSMParameters) -> None:
        self._params = params
        self._override = 0.0
        self._last_time_s: float | None = None
        self._overrun_time_s: float | None = None
        self._last_decision: MonitorDecision | None = None
        self._ticks = 0
        self._stop_events = 0
        self._stopped_ticks = 0
        self._overruns = 0
        self._status_ticks = dict.fromkeys(MonitorStatus, 0)
        self._min_separation_m = math.inf
        self._min_separation_time_s = math.nan

    @property
    def params(self) -> SSMParameters:
        """Return the parameters the monitor applies."""
        return self._params

    @property
    def override(self) -> float:
        """Return the override in force (the last tick's, or 0 after an overrun)."""
        return self._override

    @property
    def last_decision(self) -> MonitorDecision | None:
        """Return the last tick's decision, or None before the first tick."""
        return self._last_decision

    def update(
        self,
        now_s: float,
        measurement: SeparationMeasurement | Sequence[SeparationMeasurement] | None,
    ) -> float:
        """Return the override s in [0, 1] for the tick at `now_s` [s] (simulated or wall time)."""
        return self.evaluate(now_s, measurement).override

    def evaluate(
        self,
        now_s: float,
        measurement: SeparationMeasurement | Sequence[SeparationMeasurement] | None,
    ) -> MonitorDecision:
        """Decide the tick at `now_s` [s]; a sequence holds one measurement per pair, min s wins."""
        status, target, governing = self._target(now_s, measurement)
        if status is MonitorStatus.CLOCK_FAULT or self._last_time_s is None:
            override = 0.0
        else:
            override = ramp_limited(self._override, target, now_s - self._last_time_s, self._params)
        return self._commit(now_s, override, target, status, governing)

    def report_overrun(self, now_s: float) -> None:
        """Record that the tick at `now_s` [s] overran its budget: s = 0 for that tick."""
        self._overruns += 1
        self._overrun_time_s = now_s
        self._commit(now_s, 0.0, 0.0, MonitorStatus.OVERRUN, None, count_tick=False)

    def report(self) -> MonitorReport:
        """Return the counters and the minimum separation seen so far."""
        return MonitorReport(
            ticks=self._ticks,
            stop_events=self._stop_events,
            stopped_ticks=self._stopped_ticks,
            overruns=self._overruns,
            no_data_ticks=self._status_ticks[MonitorStatus.NO_DATA],
            stale_ticks=self._status_ticks[MonitorStatus.STALE],
            invalid_ticks=self._status_ticks[MonitorStatus.INVALID],
            clock_faults=self._status_ticks[MonitorStatus.CLOCK_FAULT],
            min_separation_m=self._min_separation_m,
            min_separation_time_s=self._min_separation_time_s,
        )

    def _target(
        self,
        now_s: float,
        measurement: SeparationMeasurement | Sequence[SeparationMeasurement] | None,
    ) -> tuple[MonitorStatus, float, SeparationMeasurement | None]:
        if not math.isfinite(now_s) or (
            self._last_time_s is not None and now_s < self._last_time_s
        ):
            return MonitorStatus.CLOCK_FAULT, 0.0, None
        if now_s == self._overrun_time_s:
            return MonitorStatus.OVERRUN, 0.0, None
        if measurement is None:
            return MonitorStatus.NO_DATA, 0.0, None
        pairs = (measurement,) if isinstance(measurement, SeparationMeasurement) else measurement
        if len(pairs) == 0:
            return MonitorStatus.NO_DATA, 0.0, None
        governing: SeparationMeasurement | None = None
        target = math.inf
        for pair in pairs:
            fault = self._fault_of(now_s, pair)
            if fault is not None:
                return fault, 0.0, pair
            s = speed_override(
                pair.distance_m,
                pair.approach_speed_mps,
                self._params,
                robot_point_speed_mps=pair.robot_point_speed_mps,
            )
            if s < target or (
                s == target and governing is not None and pair.distance_m < governing.distance_m
            ):
                target, governing = s, pair
            if pair.distance_m < self._min_separation_m:
                self._min_separation_m = pair.distance_m
                self._min_separation_time_s = pair.time_s
        if target <= 0.0:
            return MonitorStatus.PROTECTIVE_STOP, 0.0, governing
        if target >= 1.0:
            return MonitorStatus.FREE, 1.0, governing
        return MonitorStatus.LIMITED, target, governing

    def _fault_of(self, now_s: float, pair: SeparationMeasurement) -> MonitorStatus | None:
        speed = pair.robot_point_speed_mps
        if not (
            math.isfinite(pair.distance_m)
            and math.isfinite(pair.approach_speed_mps)
            and math.isfinite(pair.time_s)
            and (speed is None or math.isfinite(speed))
        ):
            return MonitorStatus.INVALID
        age_s = now_s - pair.time_s
        if age_s < 0.0:
            return MonitorStatus.CLOCK_FAULT
        if age_s > self._params.stale_after_s:
            return MonitorStatus.STALE
        return None

    def _commit(
        self,
        now_s: float,
        override: float,
        target: float,
        status: MonitorStatus,
        governing: SeparationMeasurement | None,
        *,
        count_tick: bool = True,
    ) -> MonitorDecision:
        if override == 0.0 and self._override > 0.0:
            self._stop_events += 1
        if count_tick:
            self._ticks += 1
            if override == 0.0:
                self._stopped_ticks += 1
            self._status_ticks[status] += 1
        self._override = override
        if math.isfinite(now_s):
            # After a backwards jump the new time becomes the baseline: one stopped tick, then
            # the ramp starts again from 0.
            self._last_time_s = now_s
        decision = MonitorDecision(now_s, override, target, status, governing)
        self._last_decision = decision
        return decision
