"""Session tokens expire, can be revoked, and are stored only as digests."""

from __future__ import annotations

from pathlib import Path

import pytest

from kbservice.auth import LoginThrottle, Role, TokenStore, UserStore
from kbservice.errors import RateLimitedError, UnauthorizedError
from kbservice.store.database import Database
from tests.kbservice.auth.test_users import PASSWORD, FakeTime


@pytest.fixture
def setup(tmp_path: Path) -> tuple[TokenStore, UserStore, Database, FakeTime]:
    clock = FakeTime()
    database = Database(tmp_path / "records.sqlite3")
    users = UserStore(database, now=clock)
    users.add("boss", PASSWORD, role=Role.SUPERVISOR)
    return TokenStore(database, users, ttl_s=600, now=clock), users, database, clock


def test_a_token_authenticates_its_user_until_it_expires(
    setup: tuple[TokenStore, UserStore, Database, FakeTime],
) -> None:
    tokens, users, _, clock = setup
    issued = tokens.issue(users.get("boss"))
    assert issued.expires_at == clock.now + 600
    assert tokens.authenticate(issued.token).username == "boss"
    clock.now += 601
    with pytest.raises(UnauthorizedError, match="expired"):
        tokens.authenticate(issued.token)


def test_revoked_and_unknown_tokens_are_refused(
    setup: tuple[TokenStore, UserStore, Database, FakeTime],
) -> None:
    tokens, users, _, _ = setup
    first, second = tokens.issue(users.get("boss")), tokens.issue(users.get("boss"))
    assert tokens.revoke(first.token) is True
    assert tokens.revoke(first.token) is False
    with pytest.raises(UnauthorizedError, match="revoked"):
        tokens.authenticate(first.token)
    assert tokens.authenticate(second.token).username == "boss"  # only that one
    with pytest.raises(UnauthorizedError, match="not valid"):
        tokens.authenticate("made-up")
    assert tokens.revoke_all(users.get("boss")) == 1


def test_only_a_digest_of_the_token_is_stored(
    setup: tuple[TokenStore, UserStore, Database, FakeTime],
) -> None:
    tokens, users, database, _ = setup
    issued = tokens.issue(users.get("boss"))
    stored = [r["token_hash"] for r in database.fetch_all("SELECT token_hash FROM tokens")]
    assert issued.token not in stored and len(stored[0]) == 64


def test_the_login_throttle_limits_attempts_per_address_per_minute() -> None:
    now = [0.0]
    throttle = LoginThrottle(3, now=lambda: now[0])
    for _ in range(3):
        throttle.check("10.0.0.1")
    with pytest.raises(RateLimitedError) as refused:
        throttle.check("10.0.0.1")
    assert 0 < refused.value.retry_after_s <= 60
    throttle.check("10.0.0.2")  # another address is not affected
    now[0] = 60.5
    throttle.check("10.0.0.1")
