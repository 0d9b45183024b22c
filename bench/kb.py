"""Benchmark the knowledge base: cold and warm load + reason + query.

    .venv/bin/python bench/kb.py [--repeats N] [FILE …]

For each ontology it prints:
- cold, cache empty: a new process loads, reasons (starts Java) and extracts the typed knowledge;
- cold, cache hit: the same in a new process with the reasoning cached (no Java), wall time of the
  whole process including interpreter start-up;
- write: appending one performance record (quadstore + live index);
- warm full extraction: every typed answer rebuilt from the reasoned graph (after reasoning or an
  expertise change);
- warm extraction after a write: what `knowledge()` costs after a record (one profile re-read);
- warm lookup: a typed query on the extracted knowledge (a worker's statistics for a function).
Figures are medians over the repeats.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DEFAULTS = [
    REPO / "ontologies" / "lus_cell.owl",
    REPO.parent / "shared" / "reference" / "soho" / "soho_cembre_v0.6.owl",
]
CHILD = """
import sys, time
t0 = time.perf_counter()
import soho
kb = soho.load(sys.argv[1], cache_dir=sys.argv[2])
kb.reason()
k = kb.knowledge()
print(time.perf_counter() - t0, len(k.functions), k.reasoner.cached)
"""


def _child(path: Path, cache: Path) -> tuple[float, float, bool]:
    env = dict(os.environ, PYTHONPATH=str(REPO))
    start = time.perf_counter()
    out = subprocess.run(
        [sys.executable, "-c", CHILD, str(path), str(cache)],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    wall = time.perf_counter() - start
    return wall, float(out[0]), out[2] == "True"


def bench(path: Path, repeats: int) -> None:
    print(f"\n{path.name}")
    cold, cold_inner = [], []
    for _ in range(max(1, repeats // 2)):
        with tempfile.TemporaryDirectory() as cache:
            wall, inner, cached = _child(path, Path(cache))
            assert not cached
            cold.append(wall)
            cold_inner.append(inner)
    with tempfile.TemporaryDirectory() as cache:
        _child(path, Path(cache))
        hits = [_child(path, Path(cache)) for _ in range(repeats)]
    assert all(cached for _, _, cached in hits)
    print(
        f"  cold, cache empty (new process, Java):  {statistics.median(cold):7.3f} s wall "
        f"({statistics.median(cold_inner):.3f} s in load+reason+query)"
    )
    print(
        f"  cold, cache hit (new process, no Java): {statistics.median(w for w, _, _ in hits):7.3f}"
        f" s wall ({statistics.median(i for _, i, _ in hits):.3f} s in load+reason+query)"
    )

    sys.path.insert(0, str(REPO))
    import soho

    with tempfile.TemporaryDirectory() as cache:
        kb = soho.load(path, cache_dir=cache)
        kb.reason()
        knowledge = kb.knowledge()
        worker = knowledge.workers[0]
        function = next(iter(knowledge.functions))
        extraction, writes = [], []
        for _ in range(repeats * 4):
            start = time.perf_counter()
            kb.add_performance_record(worker=worker.iri, function=function, duration_s=20.0)
            middle = time.perf_counter()
            knowledge = kb.knowledge()
            extraction.append(time.perf_counter() - middle)
            writes.append(middle - start)
        full = []
        for _ in range(repeats * 4):
            kb._knowledge = None  # as after reasoning or an expertise change
            start = time.perf_counter()
            kb.knowledge()
            full.append(time.perf_counter() - start)
        lookups = []
        for _ in range(repeats * 100):
            start = time.perf_counter()
            kb.knowledge().worker(worker.iri).statistics_for(function)
            lookups.append(time.perf_counter() - start)
        write_ms = statistics.median(writes) * 1e3
        print(f"  write one performance record:           {write_ms:7.2f} ms")
        full_ms = statistics.median(full) * 1e3
        print(f"  warm full extraction (all answers):     {full_ms:7.2f} ms")
        extract_ms = statistics.median(extraction) * 1e3
        print(
            f"  warm extraction after a write:          {extract_ms:7.2f} ms"
            f" ({len(knowledge.functions)} functions, {len(knowledge.tasks)} tasks)"
        )
        print(
            f"  warm typed lookup:                      {statistics.median(lookups) * 1e6:7.2f} µs"
        )
        kb.close()


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter
    )
    parser.add_argument("files", nargs="*", type=Path, default=DEFAULTS)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    print(f"machine: {os.cpu_count()} cores, Python {sys.version.split()[0]}")
    print("(the cells' workers take part: each run writes performance records in memory only)")
    for path in args.files:
        if path.exists():
            bench(path, args.repeats)
        else:
            print(f"\n{path}: not found, skipped")


if __name__ == "__main__":
    main()
