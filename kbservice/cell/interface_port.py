"""The worker's side of a live session: tasks go to every device through the event stream,
and whichever device confirms first is heard (the executive hears each report once)."""

from __future__ import annotations

import threading

from planner.executive import HumanFeedback, HumanTaskRequest


class InterfaceWorker:
    """A `HumanPort` whose reports come from HTTP (`POST /api/tasks/{id}/…`).

    The executive publishes `task_dispatched` before it calls `request`, so a device may report
    on a task before its feedback sink is registered; such reports wait here and are delivered
    when it is.
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._sinks: dict[str, HumanFeedback] = {}
        self._early: dict[str, list[tuple[str, float | None, str]]] = {}
        self._cancelled: set[str] = set()

    def request(self, task: HumanTaskRequest, feedback: HumanFeedback) -> None:
        """Register the task's feedback sink (the devices learn of it from the events)."""
        with self._lock:
            self._sinks[task.task_id] = feedback
            early = self._early.pop(task.task_id, [])
        for report, accuracy, reason in early:
            _deliver(feedback, task.task_id, report, accuracy, reason)

    def cancel(self, task_id: str, *, reason: str) -> None:
        """Withdraw a task: later reports on it are refused."""
        with self._lock:
            self._sinks.pop(task_id, None)
            self._early.pop(task_id, None)
            self._cancelled.add(task_id)

    def cancelled(self, task_id: str) -> bool:
        """Return whether the executive withdrew this task."""
        with self._lock:
            return task_id in self._cancelled

    def report(
        self, task_id: str, report: str, *, accuracy: float | None = None, reason: str = ""
    ) -> None:
        """Hand a device's report to the executive (or keep it until the task is registered)."""
        with self._lock:
            sink = self._sinks.get(task_id)
            if sink is None:
                self._early.setdefault(task_id, []).append((report, accuracy, reason))
                return
            if report in ("completed", "failed"):
                self._sinks.pop(task_id, None)
        _deliver(sink, task_id, report, accuracy, reason)


def _deliver(
    sink: HumanFeedback, task_id: str, report: str, accuracy: float | None, reason: str
) -> None:
    if report == "started":
        sink.started(task_id)
    elif report == "completed":
        sink.completed(task_id, accuracy=accuracy)
    elif report == "failed":
        sink.failed(task_id, reason=reason or "reported as failed")
    elif report == "cannot_do":
        sink.cannot_do(task_id, reason=reason or "the worker cannot do this task")
    else:  # pragma: no cover - the API offers only the reports above
        raise ValueError(f"unknown report {report!r}")
