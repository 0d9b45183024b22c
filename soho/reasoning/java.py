"""Find Java runtimes for the DL reasoners (HermiT needs Java ≥ 8, Pellet's bundle Java ≥ 25)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

_VERSION = re.compile(r'version "(\d+)(?:\.(\d+))?[^"]*"')


@dataclass(frozen=True, slots=True)
class JavaRuntime:
    """A Java executable and its major version."""

    executable: str
    major: int
    description: str  # first line of `java -version`


def _probe(executable: str) -> JavaRuntime | None:
    try:
        result = subprocess.run(
            [executable, "-version"], capture_output=True, text=True, timeout=20, check=False
        )
    except (OSError, subprocess.TimeoutExpired):
        return None
    output = (result.stderr or result.stdout).strip()
    match = _VERSION.search(output)
    if result.returncode != 0 or match is None:
        return None
    major = int(match.group(1))
    if major == 1 and match.group(2):  # "1.8.0_392" is Java 8
        major = int(match.group(2))
    return JavaRuntime(executable, major, output.splitlines()[0])


def _candidates() -> list[str]:
    found: list[str] = []
    for env in ("SOHO_JAVA", "JAVA_HOME"):
        value = os.environ.get(env)
        if value:
            path = Path(value)
            found.append(str(path / "bin" / "java") if path.is_dir() else value)
    on_path = shutil.which("java")
    if on_path:
        found.append(on_path)
    for root in (Path("/usr/lib/jvm"), Path("/opt/java"), Path("/usr/local/lib/jvm")):
        if root.is_dir():
            found.extend(str(p / "bin" / "java") for p in sorted(root.iterdir()))
    unique: dict[str, None] = {}
    for candidate in found:
        try:
            key = str(Path(candidate).resolve())
        except OSError:
            continue
        if Path(key).is_file() and os.access(key, os.X_OK):
            unique.setdefault(key)
    return list(unique)


@lru_cache(maxsize=1)
def find_java_runtimes() -> tuple[JavaRuntime, ...]:
    """Return every working Java runtime found, newest first (SOHO_JAVA / JAVA_HOME win ties)."""
    runtimes = [r for r in (_probe(c) for c in _candidates()) if r is not None]
    return tuple(sorted(runtimes, key=lambda r: -r.major))


def pick_java(minimum: int) -> JavaRuntime | None:
    """Return a runtime of at least `minimum` major version, or None."""
    for runtime in find_java_runtimes():
        if runtime.major >= minimum:
            return runtime
    return None
