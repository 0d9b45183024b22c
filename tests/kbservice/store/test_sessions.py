"""Session records: events in order, tasks, feedback counted once, interruption after a crash."""

from __future__ import annotations

from pathlib import Path

import pytest

from kbservice.errors import NotFoundError
from kbservice.store.database import Database
from kbservice.store.sessions import Report, SessionStatus, SessionStore, TaskStatus


@pytest.fixture
def store(tmp_path: Path) -> SessionStore:
    return SessionStore(Database(tmp_path / "records.sqlite3"))


def test_a_session_and_its_events_tasks_and_feedback(store: SessionStore) -> None:
    session = store.create(worker_iri="urn:w:anna", goals=[("1121", 2)], created_by="anna")
    assert session.status is SessionStatus.PLANNING and session.goals == (("1121", 2),)
    first = store.append_event(session.id, "session_planning", 0, None, {"goals": 2})
    second = store.append_event(session.id, "task_dispatched", 1, "x", {"value": "mount-p1"})
    assert (first.seq, second.seq) == (1, 2)
    assert [e.kind for e in store.events(session.id, after=1)] == ["task_dispatched"]
    task = store.add_task(
        session_id=session.id,
        executive_id="v1-t3",
        human=True,
        agent="urn:w:anna",
        value="mount-p1",
        function="urn:f:mount",
        plan_version=1,
        requested_s=3.0,
        expected_s=20.0,
    )
    assert task.id == f"{session.id}.v1-t3" and task.status is TaskStatus.REQUESTED
    assert store.record_feedback(task, Report.COMPLETED, actor="anna") is True
    assert store.record_feedback(task, Report.COMPLETED, actor="anna") is False  # twice: once
    assert [f.report for f in store.feedback(session.id)] == [Report.COMPLETED]
    store.set_task_status(task.id, TaskStatus.COMPLETED, ended_s=25.0)
    assert store.task(task.id).ended_s == 25.0
    store.update(session.id, status=SessionStatus.FINISHED, plan_version=1)
    finished = store.get(session.id)
    assert finished.status is SessionStatus.FINISHED and finished.ended_at is not None
    with pytest.raises(NotFoundError):
        store.task("nope")


def test_active_sessions_are_interrupted_with_their_executed_prefix_kept(
    store: SessionStore,
) -> None:
    running = store.create(worker_iri="urn:w:anna", goals=[("1121", 1)], created_by="anna")
    store.update(running.id, status=SessionStatus.RUNNING, plan_version=1)
    done = store.add_task(
        session_id=running.id,
        executive_id="v1-t1",
        human=True,
        agent="urn:w:anna",
        value="a",
        function=None,
        plan_version=1,
        requested_s=0.0,
        expected_s=1.0,
    )
    store.set_task_status(done.id, TaskStatus.COMPLETED, ended_s=1.0)
    open_task = store.add_task(
        session_id=running.id,
        executive_id="v1-t2",
        human=True,
        agent="urn:w:anna",
        value="b",
        function=None,
        plan_version=1,
        requested_s=1.0,
        expected_s=1.0,
    )
    finished = store.create(worker_iri="urn:w:anna", goals=[("1121", 1)], created_by="anna")
    store.update(finished.id, status=SessionStatus.FINISHED)
    interrupted = store.interrupt_active("the service stopped")
    assert [s.id for s in interrupted] == [running.id]
    assert store.get(running.id).status is SessionStatus.INTERRUPTED
    assert store.get(finished.id).status is SessionStatus.FINISHED
    assert store.task(done.id).status is TaskStatus.COMPLETED
    assert store.task(open_task.id).status is TaskStatus.CANCELLED
    assert store.events(running.id)[-1].kind == "session_interrupted"
