"""The records database: WAL, migrations applied once, transactions all-or-nothing."""

from __future__ import annotations

from pathlib import Path

import pytest

from kbservice.settings import Synchronous
from kbservice.store.database import MIGRATIONS, Database


def test_opens_in_wal_mode_with_the_schema(tmp_path: Path) -> None:
    database = Database(tmp_path / "r.sqlite3", synchronous=Synchronous.FULL)
    assert database.fetch_one("PRAGMA journal_mode")[0] == "wal"  # type: ignore[index]
    assert database.fetch_one("PRAGMA synchronous")[0] == 2  # type: ignore[index]  # FULL
    assert database.fetch_one("PRAGMA user_version")[0] == len(MIGRATIONS)  # type: ignore[index]
    database.close()
    again = Database(tmp_path / "r.sqlite3")  # reopening does not re-apply migrations
    assert again.fetch_one("SELECT COUNT(*) FROM users")[0] == 0  # type: ignore[index]


def test_a_failed_transaction_leaves_nothing(tmp_path: Path) -> None:
    database = Database(tmp_path / "r.sqlite3")
    with pytest.raises(RuntimeError), database.transaction() as connection:
        connection.execute(
            "INSERT INTO audit (at, actor, role, action, subject, outcome) "
            "VALUES ('t', 'a', 'r', 'x', 's', 'allowed')"
        )
        raise RuntimeError("boom")
    assert database.fetch_one("SELECT COUNT(*) FROM audit")[0] == 0  # type: ignore[index]


def test_group_commit_commits_every_append_before_returning(tmp_path: Path) -> None:
    import threading

    path = tmp_path / "r.sqlite3"
    database = Database(path, synchronous=Synchronous.FULL)
    sql = (
        "INSERT INTO audit (at, actor, role, action, subject, outcome) "
        "VALUES (?, ?, 'r', 'x', 's', 'allowed')"
    )
    seen_by_other_connection: list[int] = []

    def append(i: int) -> None:
        database.append(sql, (str(i), f"actor{i}"))
        # Once append returns, the row is committed: another connection sees it.
        import sqlite3

        with sqlite3.connect(path) as other:
            rows = other.execute("SELECT COUNT(*) FROM audit WHERE at = ?", (str(i),)).fetchone()
            seen_by_other_connection.append(rows[0])

    threads = [threading.Thread(target=append, args=(i,)) for i in range(40)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert seen_by_other_connection == [1] * 40
    assert database.fetch_one("SELECT COUNT(*) FROM audit")[0] == 40  # type: ignore[index]
    with pytest.raises(Exception, match="no such table"):
        database.append("INSERT INTO nowhere VALUES (?)", (1,))
    database.close()


def test_an_async_append_is_committed_when_awaited(tmp_path: Path) -> None:
    import asyncio
    import sqlite3

    path = tmp_path / "r.sqlite3"
    database = Database(path)
    sql = (
        "INSERT INTO audit (at, actor, role, action, subject, outcome) "
        "VALUES (?, 'a', 'r', 'x', 's', 'allowed')"
    )

    async def main() -> None:
        await asyncio.gather(*(database.append_async(sql, (str(i),)) for i in range(20)))

    asyncio.run(main())
    with sqlite3.connect(path) as other:
        assert other.execute("SELECT COUNT(*) FROM audit").fetchone()[0] == 20
    database.close()
