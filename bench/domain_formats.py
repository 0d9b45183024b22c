"""Time reading and writing the planning-domain formats on the SHAREWORK reference files.

Usage: .venv/bin/python bench/domain_formats.py [--repeat N]
Prints, per file, the median wall time (ms) of: DDL read, DDL write, JSON write, JSON read.
Reads ../shared/reference/platinum (or $SOHO_REFERENCE/platinum).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from collections.abc import Callable
from functools import partial
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from planner.domain import (  # noqa: E402
    domain_from_json,
    domain_to_json,
    read_ddl,
    write_ddl,
)

REFERENCE = Path(os.environ.get("SOHO_REFERENCE", REPO.parent / "shared" / "reference"))
FILES = ("prod_knowledge_cembre_v0.6.ddl", "hrc_cembre_v1.3.ddl", "hrc_goizper_v2.0.ddl")


def _median_ms(action: Callable[[], object], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        action()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1000


def main() -> None:
    """Print the timing table."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=30)
    args = parser.parse_args()
    header = ("file", "lines", "read DDL", "write DDL", "to JSON", "from JSON")
    print(f"{header[0]:34} {header[1]:>6} " + " ".join(f"{h:>9}" for h in header[2:]))
    for name in FILES:
        path = REFERENCE / "platinum" / name
        if not path.is_file():
            print(f"{name}: not found under {REFERENCE}/platinum (set SOHO_REFERENCE)")
            continue
        text = path.read_text(encoding="utf-8")
        domain = read_ddl(text)
        json_text = domain_to_json(domain)
        actions: list[Callable[[], object]] = [
            partial(read_ddl, text),
            partial(write_ddl, domain),
            partial(domain_to_json, domain),
            partial(domain_from_json, json_text),
        ]
        figures = [_median_ms(action, args.repeat) for action in actions]
        lines = text.count("\n") + 1
        print(f"{name:34} {lines:>6} " + " ".join(f"{f:>9.1f}" for f in figures) + "  ms, median")


if __name__ == "__main__":
    main()
