"""The event hub: events published from other threads reach every subscriber, in order."""

from __future__ import annotations

import asyncio
import threading

from kbservice.cell.hub import EventHub
from kbservice.store.sessions import EventRecord


def _event(seq: int, session: str = "s-1") -> EventRecord:
    return EventRecord(session, seq, "t", "task_dispatched", 1, None, {"n": seq})


def test_events_from_another_thread_reach_every_subscriber_in_order() -> None:
    hub = EventHub()

    async def main() -> tuple[list[int], list[int], list[int]]:
        first, second = hub.subscribe("s-1"), hub.subscribe("s-1")
        other = hub.subscribe("s-2")

        def publisher() -> None:
            for seq in range(1, 51):
                hub.publish(_event(seq))
            hub.close("s-1")
            hub.close("s-2")

        threading.Thread(target=publisher).start()
        got_first = [e.seq async for e in first.events()]
        got_second = [e.seq async for e in second.events()]
        got_other = [e.seq async for e in other.events()]
        for subscription in (first, second, other):
            hub.unsubscribe(subscription)
        return got_first, got_second, got_other

    first, second, other = asyncio.run(main())
    assert first == second == list(range(1, 51))
    assert other == []
    assert hub.subscribers("s-1") == 0
