"""Fan-out of session events to live subscribers (WebSocket and SSE clients) on any loop.

Events are appended to the records first (`SessionStore.append_event`), then published here;
a subscriber that connects late replays the records and then follows the hub, so every device
of a worker sees the same sequence, with no gap and no duplicate.
"""

from __future__ import annotations

import asyncio
import threading
from collections.abc import AsyncIterator
from dataclasses import dataclass, field

from kbservice.store.sessions import EventRecord

#: Events a slow subscriber may fall behind by before it is cut off (it reconnects and replays).
QUEUE_LIMIT = 1000


@dataclass(eq=False)
class Subscription:
    """One live subscriber: a queue on the subscriber's own event loop."""

    session_id: str
    loop: asyncio.AbstractEventLoop
    queue: asyncio.Queue[EventRecord | None] = field(
        default_factory=lambda: asyncio.Queue(QUEUE_LIMIT + 1)
    )
    overflowed: bool = False

    def offer(self, event: EventRecord | None) -> None:
        """Enqueue (on the subscriber's loop); None ends the stream."""
        if self.queue.qsize() >= QUEUE_LIMIT and event is not None:
            self.overflowed = True
            event = None
        self.queue.put_nowait(event)

    async def events(self) -> AsyncIterator[EventRecord]:
        """Yield published events until the hub closes the stream."""
        while True:
            event = await self.queue.get()
            if event is None:
                return
            yield event


class EventHub:
    """Publish from any thread; subscribe from any event loop."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._subscribers: dict[str, set[Subscription]] = {}

    def subscribe(self, session_id: str) -> Subscription:
        """Return a subscription to a session's events (call on the subscriber's loop)."""
        subscription = Subscription(session_id, asyncio.get_running_loop())
        with self._lock:
            self._subscribers.setdefault(session_id, set()).add(subscription)
        return subscription

    def unsubscribe(self, subscription: Subscription) -> None:
        """Forget a subscription."""
        with self._lock:
            subscribers = self._subscribers.get(subscription.session_id)
            if subscribers is not None:
                subscribers.discard(subscription)
                if not subscribers:
                    del self._subscribers[subscription.session_id]

    def publish(self, event: EventRecord) -> None:
        """Deliver an event to every subscriber of its session."""
        self._deliver(event.session_id, event)

    def close(self, session_id: str) -> None:
        """End every stream of a session (after its last event)."""
        self._deliver(session_id, None)

    def subscribers(self, session_id: str) -> int:
        """Return how many live subscribers a session has."""
        with self._lock:
            return len(self._subscribers.get(session_id, ()))

    def _deliver(self, session_id: str, event: EventRecord | None) -> None:
        with self._lock:
            targets = tuple(self._subscribers.get(session_id, ()))
        for subscription in targets:
            try:
                subscription.loop.call_soon_threadsafe(subscription.offer, event)
            except RuntimeError:  # the subscriber's loop is closed: it is gone
                self.unsubscribe(subscription)
