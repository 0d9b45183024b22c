"""Run the `soho` command line in a subprocess, as a user would."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def run_soho(
    *args: str | Path, cache_dir: Path | None = None, timeout: float = 120, cwd: Path | None = None
) -> subprocess.CompletedProcess[str]:
    """Run `soho ARGS…` (as `python -m kbservice.cli`) and return the finished process."""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO)
    env.pop("SOHO_DEBUG", None)
    if cache_dir is not None:
        env["SOHO_CACHE_DIR"] = str(cache_dir)
    return subprocess.run(
        [sys.executable, "-m", "kbservice.cli", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        cwd=cwd or REPO,
        check=False,
    )
