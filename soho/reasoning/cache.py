"""Cache of DL reasoning results, keyed by the content hash of everything that was reasoned over.

An unchanged ontology therefore never starts Java again. The cache holds plain JSON (inferred
triples, the reasoner's name and version, or the inconsistency found), one file per key.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

#: Bump when what we derive from the reasoner's output changes, to invalidate old entries.
CACHE_FORMAT = 2


@dataclass(frozen=True, slots=True)
class CachedReasoning:
    """A stored reasoning outcome."""

    reasoner: str
    java: str
    seconds: float
    consistent: bool
    triples: tuple[tuple[str, str, str], ...]
    unsatisfiable_classes: tuple[str, ...]
    clashes: tuple[str, ...]


def default_cache_dir() -> Path:
    """Return $SOHO_CACHE_DIR, else $XDG_CACHE_HOME/soho-cell, else ~/.cache/soho-cell."""
    explicit = os.environ.get("SOHO_CACHE_DIR")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "soho-cell"


class ReasoningCache:
    """A folder of cached reasoning outcomes; unreadable entries count as misses."""

    def __init__(self, folder: Path | None = None) -> None:
        self.folder = folder or default_cache_dir()

    def _path(self, key: str) -> Path:
        return self.folder / f"reasoning-{CACHE_FORMAT}-{key}.json"

    def get(self, key: str) -> CachedReasoning | None:
        """Return the entry for `key`, or None."""
        try:
            data = json.loads(self._path(key).read_text(encoding="utf-8"))
            return CachedReasoning(
                reasoner=data["reasoner"],
                java=data["java"],
                seconds=float(data["seconds"]),
                consistent=bool(data["consistent"]),
                triples=tuple((str(s), str(p), str(o)) for s, p, o in data["triples"]),
                unsatisfiable_classes=tuple(data["unsatisfiable_classes"]),
                clashes=tuple(data["clashes"]),
            )
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def put(self, key: str, entry: CachedReasoning) -> None:
        """Store `entry` atomically; a cache that cannot be written is silently skipped."""
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            with tempfile.NamedTemporaryFile(
                "w", dir=self.folder, delete=False, suffix=".tmp", encoding="utf-8"
            ) as handle:
                json.dump(asdict(entry), handle)
            os.replace(handle.name, self._path(key))
        except OSError:
            pass  # a read-only home must not stop reasoning; the next run just reasons again
