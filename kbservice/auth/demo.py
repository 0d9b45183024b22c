"""The demo users created on a cell's first start: one per worker, a supervisor, an integrator."""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from kbservice.auth.passwords import generate_password
from kbservice.auth.users import Role, UserStore


@dataclass(frozen=True, slots=True)
class DemoWorker:
    """A worker of the served knowledge base to give an account."""

    iri: str
    name: str


@dataclass(frozen=True, slots=True)
class DemoUser:
    """An account created with a one-time password (shown once, never stored in clear)."""

    username: str
    password: str
    role: Role
    worker_iri: str | None


def _username(name: str, taken: set[str]) -> str:
    base = re.sub(r"[^a-z0-9._-]+", "-", name.casefold()).strip("-._") or "worker"
    candidate, n = base[:60], 2
    while candidate in taken:
        candidate, n = f"{base[:56]}-{n}", n + 1
    taken.add(candidate)
    return candidate


def create_demo_users(users: UserStore, workers: Iterable[DemoWorker]) -> list[DemoUser]:
    """Create the demo accounts if there are no users at all; return them (empty otherwise)."""
    if users.count() > 0:
        return []
    taken = {"supervisor", "integrator"}
    plan: list[tuple[str, Role, str | None]] = [
        (_username(w.name, taken), Role.WORKER, w.iri)
        for w in sorted(workers, key=lambda w: w.name)
    ]
    plan += [("supervisor", Role.SUPERVISOR, None), ("integrator", Role.INTEGRATOR, None)]
    created = []
    for username, role, worker_iri in plan:
        password = generate_password()
        users.add(username, password, role=role, worker_iri=worker_iri, must_change_password=True)
        created.append(DemoUser(username, password, role, worker_iri))
    return created


def demo_users_banner(created: Iterable[DemoUser]) -> str:
    """Return the console text that shows the one-time passwords (printed once, not logged)."""
    lines = [
        "First start: demo users created. Their one-time passwords are shown only now;",
        "change them after logging in (or: soho users reset-password NAME).",
    ]
    for user in created:
        who = f" = {user.worker_iri}" if user.worker_iri else ""
        lines.append(f"  {user.username:<12} {user.role.value:<10} password: {user.password}{who}")
    return "\n".join(lines)
