"""`soho validate` over the hostile-input corpus: exit code, message, no traceback, ≤ 10 s each."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from tests.ontologies.hostile import HostileCase, load_manifest, materialize
from tests.support_cli import run_soho

CASES = load_manifest()
#: The issue's bound for one hostile input, Java start-up included.
MAX_SECONDS = 10.0


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("hostile-cache")


@pytest.mark.needs_java
@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_hostile_input_is_reported_clearly(case: HostileCase, cache: Path, tmp_path: Path) -> None:
    path = materialize(case, tmp_path)
    start = time.perf_counter()
    result = run_soho("validate", path, cache_dir=cache, timeout=60)
    elapsed = time.perf_counter() - start
    output = result.stdout + result.stderr
    assert "Traceback" not in output, output
    assert result.returncode == case.exit, f"{case.tell}\n--- got:\n{output}"
    lowered = output.lower()
    missing = [phrase for phrase in case.contains if phrase.lower() not in lowered]
    assert not missing, f"missing {missing}; should say: {case.tell}\n--- got:\n{output}"
    assert elapsed < MAX_SECONDS, f"took {elapsed:.1f} s"
