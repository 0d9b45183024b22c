"""Login attempts per client address: a sliding one-minute window, in memory."""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable

from kbservice.errors import RateLimitedError

WINDOW_S = 60.0


class LoginThrottle:
    """Refuse a client's login attempts beyond `per_minute` in any sliding minute.

    Complements the per-account lock-out (which an attacker spreading guesses over many
    accounts never trips). Memory is bounded: addresses idle for a minute are forgotten.
    """

    def __init__(self, per_minute: int, *, now: Callable[[], float] = time.monotonic) -> None:
        self._limit = per_minute
        self._now = now
        self._attempts: dict[str, deque[float]] = {}
        self._lock = threading.Lock()

    def check(self, client: str) -> None:
        """Count one attempt from `client`; raise RateLimitedError past the limit."""
        now = self._now()
        with self._lock:
            if len(self._attempts) > 10_000:
                self._forget_idle(now)
            attempts = self._attempts.setdefault(client, deque())
            while attempts and attempts[0] <= now - WINDOW_S:
                attempts.popleft()
            if len(attempts) >= self._limit:
                raise RateLimitedError(
                    f"too many login attempts from this address ({self._limit} per minute)",
                    retry_after_s=attempts[0] + WINDOW_S - now,
                    hint="wait a minute before trying again",
                )
            attempts.append(now)

    def _forget_idle(self, now: float) -> None:
        for client in [c for c, a in self._attempts.items() if not a or a[-1] <= now - WINDOW_S]:
            del self._attempts[client]
