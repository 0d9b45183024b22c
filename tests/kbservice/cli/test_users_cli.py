"""`soho users add | list | remove | reset-password` against a data directory."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from kbservice.auth import UserStore
from kbservice.store.database import Database
from tests.support_cli import REPO, run_soho


def _soho_stdin(*args: str | Path, stdin: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "kbservice.cli", *map(str, args)],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "PYTHONPATH": str(REPO)},
        cwd=REPO,
        check=False,
    )


def test_add_list_reset_remove(tmp_path: Path) -> None:
    added = _soho_stdin(
        "users",
        "add",
        "boss",
        "--role",
        "supervisor",
        "--password-stdin",
        "--data-dir",
        tmp_path,
        stdin="a long enough secret\n",
    )
    assert added.returncode == 0, added.stderr
    assert "a long enough secret" not in added.stdout  # a given password is never echoed
    store = UserStore(Database(tmp_path / "records.sqlite3"))
    assert store.verify("boss", "a long enough secret").must_change_password is False

    listing = run_soho("users", "list", "--json", "--data-dir", tmp_path)
    assert json.loads(listing.stdout) == [
        {
            "username": "boss",
            "role": "supervisor",
            "worker": None,
            "password_change_required": False,
            "created_at": json.loads(listing.stdout)[0]["created_at"],
        }
    ]

    reset = run_soho("users", "reset-password", "boss", "--data-dir", tmp_path)
    assert reset.returncode == 0
    one_time = reset.stdout.split("one-time password: ")[1].strip()
    assert store.verify("boss", one_time).must_change_password is True

    assert run_soho("users", "remove", "boss", "--data-dir", tmp_path).returncode == 0
    assert "no users" in run_soho("users", "list", "--data-dir", tmp_path).stdout


@pytest.mark.slow
def test_mistakes_exit_2_with_a_message(tmp_path: Path) -> None:
    missing = run_soho("users", "add", "w1", "--role", "worker", "--data-dir", tmp_path)
    assert missing.returncode == 2 and "--worker" in missing.stderr
    iri = "https://soho-cell.org/ontologies/lus_cell#worker_anna"
    ok = run_soho("users", "add", "w1", "--role", "worker", "--worker", iri, "--data-dir", tmp_path)
    assert ok.returncode == 0 and "one-time password: " in ok.stdout
    again = run_soho(
        "users", "add", "W1", "--role", "worker", "--worker", iri, "--data-dir", tmp_path
    )
    assert again.returncode == 2 and "exists already" in again.stderr
    assert "Traceback" not in again.stderr
    gone = run_soho("users", "remove", "nobody", "--data-dir", tmp_path)
    assert gone.returncode == 2 and "no user 'nobody'" in gone.stderr


@pytest.mark.needs_java
@pytest.mark.slow
def test_a_worker_can_be_named_by_id_in_the_served_ontology(
    tmp_path: Path, service_cache: Path
) -> None:
    added = run_soho(
        "users",
        "add",
        "anna2",
        "--role",
        "worker",
        "--worker",
        "Anna",
        "--data-dir",
        tmp_path,
        "--cache-dir",
        service_cache,
    )
    assert added.returncode == 0, added.stderr
    assert "#worker_anna" in added.stdout
    unknown = run_soho(
        "users",
        "add",
        "zed",
        "--role",
        "worker",
        "--worker",
        "Zed",
        "--data-dir",
        tmp_path,
        "--cache-dir",
        service_cache,
    )
    assert unknown.returncode == 2 and "no worker 'Zed'" in unknown.stderr
