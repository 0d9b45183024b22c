"""`soho serve`: starts the bundled case study, logs the URLs, prints the demo passwords once,
keeps secrets out of its log, and shuts down cleanly."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from tests.support_cli import REPO

pytestmark = [pytest.mark.needs_java, pytest.mark.slow]


def _serve(data_dir: Path, cache: Path, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "kbservice.cli",
            "serve",
            "--port",
            "0",
            "--data-dir",
            str(data_dir),
            "--cache-dir",
            str(cache),
            *args,
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env={**os.environ, "PYTHONPATH": str(REPO), "SOHO_SYNCHRONOUS": "normal"},
        cwd=REPO,
    )


def _read_until(process: subprocess.Popen[str], pattern: str, lines: list[str]) -> re.Match[str]:
    deadline = time.monotonic() + 90
    assert process.stdout is not None
    while time.monotonic() < deadline:
        line = process.stdout.readline()
        if not line:
            raise AssertionError("soho serve exited:\n" + "".join(lines))
        lines.append(line)
        found = re.search(pattern, line)
        if found:
            return found
    raise AssertionError(f"no line matching {pattern!r}:\n" + "".join(lines))


def test_serve_runs_the_case_study_and_keeps_secrets_out_of_the_log(
    tmp_path: Path, service_cache: Path
) -> None:
    process = _serve(tmp_path / "data", service_cache)
    lines: list[str] = []
    try:
        url = _read_until(process, r"worker interface: (http://127\.0\.0\.1:\d+)/", lines)[1]
        _read_until(process, r"API docs: http://127\.0\.0\.1:\d+/api/docs", lines)
        supervisor = _read_until(process, r"supervisor\s+supervisor password: (\S+)", lines)[1]
        _read_until(process, r"integrator\s+integrator password:", lines)
        banner_end = len(lines)
        with httpx.Client(base_url=url, timeout=30) as client:
            login = client.post(
                "/api/auth/login", json={"username": "supervisor", "password": supervisor}
            )
            assert login.status_code == 200, login.text
            headers = {"Authorization": f"Bearer {login.json()['token']}"}
            # a one-time password opens nothing but its own replacement
            refused = client.get("/api/workers", headers=headers)
            assert refused.status_code == 403, refused.text
            assert refused.json()["error"] == "password-change-required"
            own = "the supervisor's own password"
            changed = client.post(
                "/api/auth/password",
                headers=headers,
                json={"current_password": supervisor, "new_password": own},
            )
            assert changed.status_code == 200, changed.text
            login = client.post("/api/auth/login", json={"username": "supervisor", "password": own})
            token = login.json()["token"]
            headers = {"Authorization": f"Bearer {token}"}
            assert client.get("/api/workers", headers=headers).status_code == 200
            client.get("/api/me", params={"token": token})  # a careless client, in the URL
            assert client.get("/").status_code == 200
        process.send_signal(signal.SIGINT)
        output, _ = process.communicate(timeout=60)
        lines.append(output)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    assert process.returncode == 0
    log = "".join(lines[banner_end:])
    assert "GET /api/workers" in log and "cell service closed" in log
    assert token not in log and supervisor not in log and own not in log
    assert "token=***" in log


def test_sigterm_stops_the_service_cleanly(tmp_path: Path, service_cache: Path) -> None:
    process = _serve(tmp_path, service_cache)
    lines: list[str] = []
    try:
        _read_until(process, r"knowledge base ready", lines)
        process.terminate()
        output, _ = process.communicate(timeout=60)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    assert process.returncode == 0 and "cell service closed" in output


def test_serve_refuses_a_missing_ontology(tmp_path: Path, service_cache: Path) -> None:
    process = _serve(tmp_path, service_cache, "--ontology", str(tmp_path / "nope.owl"))
    output, _ = process.communicate(timeout=60)
    assert process.returncode == 2 and "nope.owl: no such file" in output
