"""Benchmark the worker interface's multi-device sync in real Chromium.

    .venv/bin/python bench/ui_sync.py [--pallets 3] [--time-scale 20]

Serves a cell on loopback (the bundled case study, the robot stand-in, a fast session clock),
opens two browser contexts logged in as the same worker (a tablet and a phone), runs a batch
and confirms every human task on the tablet. For each confirmation it records when the
`task_completed` event was committed (its `at`) and when each device's task panel changed
(a MutationObserver, wall clock of the same machine), and prints p50, p95 and max of the delay
per device, and of the whole round trip (click on the tablet → the phone updated). The budget
is 200 ms from the event (issue 8). Bounded: one batch (about 10 s per pallet at 20x).
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import tempfile
import time
from datetime import datetime
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from playwright.sync_api import Page, sync_playwright

from tests.kbservice.conftest import cell_settings
from tests.kbservice.support import start_cell
from tests.kbservice.web.conftest import CHROMIUM, CHROMIUM_ARGS, PHONE, TABLET
from tests.kbservice.web.test_sync import WATCH_TASK_PANEL

ACTIVE = ("planning", "running", "stopping")


def log_in(page: Page, url: str, username: str, password: str) -> None:
    page.goto(url)
    page.fill("#username", username)
    page.fill("#password", password)
    page.click("form.login button[type=submit]")
    page.wait_for_selector(".goal-screen, .session", timeout=30_000)


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--pallets", type=int, default=3)
    parser.add_argument("--time-scale", type=float, default=20.0)
    args = parser.parse_args()
    data = Path(tempfile.mkdtemp(prefix="ui-sync-"))
    cache = Path(os.environ.get("SOHO_CACHE_DIR", data / "cache"))
    settings = cell_settings(data, cache, time_scale=args.time_scale, no_show_timeout_s=3600.0)
    delays: dict[str, list[float]] = {"tablet": [], "phone": [], "click→phone": []}
    with start_cell(settings) as cell, sync_playwright() as playwright:
        browser = playwright.chromium.launch(
            executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS
        )
        tablet = browser.new_context(viewport=TABLET).new_page()  # type: ignore[arg-type]
        phone = browser.new_context(viewport=PHONE).new_page()  # type: ignore[arg-type]
        log_in(tablet, cell.url, "anna", cell.passwords["anna"])
        tablet.fill('.goal[data-goal="1121"] input.count', str(args.pallets))
        tablet.click(".actions-row button.primary")
        tablet.wait_for_selector(".session")
        log_in(phone, cell.url, "anna", cell.passwords["anna"])
        phone.wait_for_selector(".session")
        for page in (tablet, phone):
            page.wait_for_selector(".task-panel")
            page.evaluate(WATCH_TASK_PANEL)
        headers = cell.login("anna")
        deadline = time.monotonic() + 60 + 30 * args.pallets
        confirmed: list[tuple[str, float]] = []
        while time.monotonic() < deadline:
            if tablet.locator("[data-testid=session-end]:visible").count():
                break
            task = tablet.get_attribute(".task-panel", "data-task-id") or ""
            if task.startswith("s-") and task not in {t for t, _ in confirmed}:
                tablet.wait_for_selector("button.done:enabled")
                clicked = tablet.evaluate("Date.now()")
                tablet.click("button.done")
                confirmed.append((task, float(clicked)))
                phone.wait_for_function("id => id in window.__left", arg=task, timeout=10_000)
            tablet.wait_for_timeout(20)
        session = confirmed[0][0].split(".", maxsplit=1)[0] if confirmed else ""
        history = cell.client.get(
            f"/api/sessions/{session}/history", headers=headers, params={"limit": 1000}
        ).json()
        at = {
            e["task"]: datetime.fromisoformat(e["at"]).timestamp() * 1000
            for e in history
            if e["kind"] == "task_completed"
        }
        for task, clicked in confirmed:
            left = {
                name: page.evaluate("id => window.__left[id] ?? null", task)
                for name, page in (("tablet", tablet), ("phone", phone))
            }
            if task not in at or None in left.values():
                continue
            delays["tablet"].append(left["tablet"] - at[task])
            delays["phone"].append(left["phone"] - at[task])
            delays["click→phone"].append(left["phone"] - clicked)
        browser.close()
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, {platform.platform()}")
    print(f"tasks confirmed on the tablet: {len(confirmed)} ({args.pallets} pallets)")
    for name, values in delays.items():
        if not values:
            continue
        print(
            f"{name:>12}: p50 {statistics.median(values):6.1f} ms  "
            f"p95 {percentile(values, 0.95):6.1f} ms  max {max(values):6.1f} ms  (n={len(values)})"
        )


if __name__ == "__main__":
    main()
