"""Helpers of the browser tests: log in through the page, follow and end sessions."""

from __future__ import annotations

import time
from typing import Any

from playwright.sync_api import Browser, BrowserContext, Page

from tests.kbservice.support import Cell
from tests.kbservice.web.conftest import IMAGES, TABLET

ACTIVE = ("planning", "running", "stopping")
TASK = '.task-panel[data-task-id^="s-"]'


def device(browser: Browser, *, viewport: dict[str, int] = TABLET) -> BrowserContext:
    """Return a new browser context: one device (its own cookies and storage)."""
    return browser.new_context(viewport=viewport, reduced_motion="reduce")  # type: ignore[arg-type]


def log_in(context: BrowserContext, cell: Cell, username: str) -> Page:
    """Open the interface and log in as `username`; return the page."""
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(cell.url)
    page.fill("#username", username)
    page.fill("#password", cell.passwords[username])
    page.click("form.login button[type=submit]")
    page.wait_for_selector(".goal-screen, .session", timeout=20_000)
    page.page_errors = errors  # type: ignore[attr-defined]
    return page


def start_batch(page: Page, goal: str, count: int) -> None:
    """Choose `count` pallets of `goal` on the goal screen and start the session."""
    page.wait_for_selector(f'.goal[data-goal="{goal}"]', timeout=20_000)
    page.fill(f'.goal[data-goal="{goal}"] input.count', str(count))
    page.click(".actions-row button.primary")
    page.wait_for_selector(".session", timeout=20_000)


def wait_for_task(page: Page, *, other_than: str = "", timeout_s: float = 60) -> str:
    """Wait until the task panel shows a human task (other than `other_than`); return its id."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        current = page.get_attribute(".task-panel", "data-task-id") or ""
        if current.startswith("s-") and current != other_than:
            page.wait_for_selector("button.done:enabled", timeout=10_000)
            return current
        page.wait_for_timeout(20)
    raise AssertionError(f"no new task on the page within {timeout_s} s")


def session_of(cell: Cell, headers: dict[str, str]) -> dict[str, Any]:
    """Return the newest session's detail."""
    sessions = cell.client.get("/api/sessions", headers=headers).json()
    detail = cell.client.get(f"/api/sessions/{sessions[0]['id']}", headers=headers).json()
    assert isinstance(detail, dict)
    return detail


def stop_sessions(cell: Cell) -> None:
    """Stop every active session and wait until it has ended (the cell is free again)."""
    headers = cell.login("supervisor")
    for session in cell.client.get("/api/sessions", headers=headers).json():
        if session["status"] in ACTIVE:
            cell.client.post(f"/api/sessions/{session['id']}/stop", headers=headers)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        sessions = cell.client.get("/api/sessions", headers=headers).json()
        if not any(s["status"] in ACTIVE for s in sessions):
            return
        time.sleep(0.05)
    raise AssertionError("a session did not stop within 30 s")


def screenshot(page: Page, name: str, *, selector: str | None = None) -> None:
    """Save docs/images/ui-<name>.png (the whole page, or one element)."""
    IMAGES.mkdir(parents=True, exist_ok=True)
    path = IMAGES / f"ui-{name}.png"
    if selector:
        page.locator(selector).screenshot(path=str(path), animations="disabled")
    else:
        page.evaluate("window.scrollTo(0, 0)")  # clicks scroll; a screen is shown from its top
        page.screenshot(path=str(path), animations="disabled")
