"""`kill -9` in the middle of a burst of task completions, then a restart: every completion that
was answered 2xx is there, and the session is reported interrupted with its executed prefix."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import httpx
import pytest

from tests.kbservice.support import api_client, choose_own_password, free_port
from tests.support_cli import REPO

pytestmark = [pytest.mark.slow, pytest.mark.needs_java]


def _serve(data_dir: Path, cache: Path, port: int) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "kbservice.cli",
            "serve",
            "--port",
            str(port),
            "--data-dir",
            str(data_dir),
            "--cache-dir",
            str(cache),
            "--log-level",
            "WARNING",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env={
            **os.environ,
            "PYTHONPATH": str(REPO),
            "SOHO_TIME_SCALE": "50",
            "SOHO_ROBOT": "standin",  # durability of the records, not the robot's physics
            "SOHO_SYNCHRONOUS": "full",
        },
        cwd=REPO,
    )


def _wait_ready(url: str, process: subprocess.Popen[str]) -> None:
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        assert process.poll() is None, "soho serve exited"
        try:
            if httpx.get(f"{url}/api/ready", timeout=5).status_code == 200:
                return
        except httpx.TransportError:
            pass
        time.sleep(0.1)
    raise AssertionError("soho serve did not become ready")


def _passwords(process: subprocess.Popen[str]) -> dict[str, str]:
    assert process.stdout is not None
    found: dict[str, str] = {}
    while "integrator" not in found:
        line = process.stdout.readline()
        assert line, "soho serve exited before printing the demo passwords"
        match = re.search(r"^\s*(\S+)\s+\S+\s+password: (\S+)", line)
        if match:
            found[match[1]] = match[2]
    threading.Thread(target=process.stdout.read, daemon=True).start()  # keep the pipe drained
    return found


def test_every_acknowledged_completion_survives_kill_9(tmp_path: Path, service_cache: Path) -> None:
    port = free_port()
    url = f"http://127.0.0.1:{port}"
    first = _serve(tmp_path, service_cache, port)
    try:
        passwords = _passwords(first)
        _wait_ready(url, first)
        client = api_client(url)
        passwords["anna"] = choose_own_password(client, "anna", passwords["anna"])
        token = client.post(
            "/api/auth/login", json={"username": "anna", "password": passwords["anna"]}
        ).json()["token"]
        anna = {"Authorization": f"Bearer {token}"}
        session_id = client.post(
            "/api/sessions",
            headers=anna,
            json={"worker": "worker_anna", "goals": [{"goal": "1121", "count": 2}]},
        ).json()["id"]

        acknowledged: list[str] = []
        lock = threading.Lock()
        stop = threading.Event()

        def device() -> None:
            """One of two devices confirming every current task as fast as it can."""
            own = api_client(url)
            while not stop.is_set():
                try:
                    session = own.get(f"/api/sessions/{session_id}", headers=anna).json()
                    for task in session.get("current", []):
                        if task["human"]:
                            answer = own.post(f"/api/tasks/{task['id']}/completed", headers=anna)
                            if answer.is_success and answer.json()["accepted"]:
                                with lock:
                                    acknowledged.append(task["id"])
                except (httpx.TransportError, ValueError):
                    return  # the server is gone
            own.close()

        devices = [threading.Thread(target=device) for _ in range(2)]
        for thread in devices:
            thread.start()
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            with lock:
                if len(acknowledged) >= 4:
                    break
            time.sleep(0.005)
        os.kill(first.pid, signal.SIGKILL)  # while both devices are still sending
        first.wait(timeout=30)
        stop.set()
        for thread in devices:
            thread.join(timeout=30)
        client.close()
    finally:
        if first.poll() is None:
            first.kill()
            first.wait()
    assert len(acknowledged) >= 4, "the session never offered four human tasks"

    second = _serve(tmp_path, service_cache, port)
    try:
        threading.Thread(target=second.stdout.read, daemon=True).start()  # type: ignore[union-attr]
        _wait_ready(url, second)
        with api_client(url) as client:
            token = client.post(
                "/api/auth/login", json={"username": "anna", "password": passwords["anna"]}
            ).json()["token"]
            anna = {"Authorization": f"Bearer {token}"}
            session = client.get(f"/api/sessions/{session_id}", headers=anna).json()
            assert session["status"] == "interrupted", session
            assert "stopped while the session was active" in session["reason"]
            executed = {t["id"] for t in session["executed"]}
            assert set(acknowledged) <= executed
            for task_id in acknowledged:
                task = client.get(f"/api/tasks/{task_id}", headers=anna).json()
                assert task["session"] == session_id
            history = client.get(f"/api/sessions/{session_id}/history", headers=anna).json()
            assert history[-1]["kind"] == "session_interrupted"
            late = client.post(f"/api/tasks/{acknowledged[0]}/completed", headers=anna)
            assert late.status_code == 409 and late.json()["error"] == "session-ended"
    finally:
        second.terminate()
        second.wait(timeout=60)
