"""Demo users: one per worker plus a supervisor and an integrator, only on first start."""

from __future__ import annotations

from pathlib import Path

from kbservice.auth import Role, UserStore
from kbservice.auth.demo import DemoWorker, create_demo_users, demo_users_banner
from kbservice.store.database import Database


def test_demo_users_are_created_once_with_one_time_passwords(tmp_path: Path) -> None:
    users = UserStore(Database(tmp_path / "records.sqlite3"))
    workers = [DemoWorker("urn:w:b", "Bruno"), DemoWorker("urn:w:a", "Anna Maria")]
    created = create_demo_users(users, workers)
    assert [(u.username, u.role, u.worker_iri) for u in created] == [
        ("anna-maria", Role.WORKER, "urn:w:a"),
        ("bruno", Role.WORKER, "urn:w:b"),
        ("supervisor", Role.SUPERVISOR, None),
        ("integrator", Role.INTEGRATOR, None),
    ]
    assert len({u.password for u in created}) == 4
    for user in created:
        assert users.verify(user.username, user.password).must_change_password
    banner = demo_users_banner(created)
    assert all(u.password in banner for u in created)
    assert create_demo_users(users, workers) == []  # never again
