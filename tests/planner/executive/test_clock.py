"""Clocks: the simulated clock runs callbacks in time order and jumps; the wall clock waits."""

from __future__ import annotations

import threading
import time

import pytest

from planner.executive import SimulatedClock, SimulationStalledError, WallClock


def test_simulated_clock_runs_callbacks_in_time_order_and_jumps_to_the_deadline() -> None:
    clock = SimulatedClock(start=5.0)
    seen: list[tuple[str, float]] = []
    clock.call_at(20.0, lambda: seen.append(("b", clock.now())))
    clock.call_at(10.0, lambda: seen.append(("a", clock.now())))
    clock.call_at(10.0, lambda: seen.append(("a2", clock.now())))  # same time: FIFO
    clock.call_at(1.0, lambda: seen.append(("past", clock.now())))  # the past runs now
    clock.wait(15.0, threading.Event())
    assert seen == [("past", 5.0), ("a", 10.0), ("a2", 10.0)]
    assert clock.now() == 15.0
    clock.wait(100.0, threading.Event())
    assert seen[-1] == ("b", 20.0)
    assert clock.now() == 100.0


def test_simulated_clock_returns_when_a_callback_sets_the_wakeup() -> None:
    clock = SimulatedClock()
    wakeup = threading.Event()
    clock.call_at(3.0, wakeup.set)
    later = clock.call_at(4.0, lambda: None)
    clock.wait(50.0, wakeup)
    assert clock.now() == 3.0
    assert clock.pending == 1
    later.cancel()
    assert clock.pending == 0


def test_cancelled_callbacks_do_not_run() -> None:
    clock = SimulatedClock()
    ran: list[int] = []
    handle = clock.call_later(2.0, lambda: ran.append(1))
    handle.cancel()
    clock.wait(10.0, threading.Event())
    assert ran == []


def test_waiting_forever_with_nothing_scheduled_is_a_stall_not_a_hang() -> None:
    clock = SimulatedClock()
    with pytest.raises(SimulationStalledError, match="wait forever"):
        clock.wait(float("inf"), threading.Event())


def test_wall_clock_waits_until_the_deadline_or_the_wakeup() -> None:
    clock = WallClock()
    wakeup = threading.Event()
    start = clock.now()
    clock.wait(start + 0.05, wakeup)
    assert clock.now() - start >= 0.045
    threading.Timer(0.02, wakeup.set).start()
    start = clock.now()
    clock.wait(start + 5.0, wakeup)
    assert clock.now() - start < 1.0
    time.sleep(0)
