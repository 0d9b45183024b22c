"""Session tokens: random, stored only as their SHA-256, expiring, revocable."""

from __future__ import annotations

import hashlib
import secrets
import time
from collections.abc import Callable
from dataclasses import dataclass

from kbservice.auth.users import User, UserStore
from kbservice.errors import UnauthorizedError
from kbservice.store.database import Database


@dataclass(frozen=True, slots=True)
class IssuedToken:
    """A token as handed to the client once (the service keeps only its hash)."""

    token: str
    expires_at: float  # seconds since the epoch


def _digest(token: str) -> str:
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


class TokenStore:
    """Issue, check and revoke bearer tokens."""

    def __init__(
        self,
        database: Database,
        users: UserStore,
        *,
        ttl_s: float,
        now: Callable[[], float] = time.time,
    ) -> None:
        self._db = database
        self._users = users
        self._ttl_s = ttl_s
        self._now = now

    def issue(self, user: User) -> IssuedToken:
        """Return a new token for `user`, valid for the configured lifetime."""
        token = secrets.token_urlsafe(32)
        now = self._now()
        with self._db.transaction() as connection:
            connection.execute(
                "INSERT INTO tokens (token_hash, user_id, created_at, expires_at) "
                "VALUES (?, ?, ?, ?)",
                (_digest(token), user.id, now, now + self._ttl_s),
            )
            # Expired tokens are useless; drop them while we are writing anyway.
            connection.execute("DELETE FROM tokens WHERE expires_at < ?", (now - 86400,))
        return IssuedToken(token, now + self._ttl_s)

    def authenticate(self, token: str) -> User:
        """Return the token's user; UnauthorizedError if it is unknown, expired or revoked."""
        row = self._db.fetch_one(
            "SELECT user_id, expires_at, revoked_at FROM tokens WHERE token_hash = ?",
            (_digest(token),),
        )
        if row is None:
            raise UnauthorizedError(
                "the session token is not valid",
                code="invalid-token",
                hint="log in again (POST /api/auth/login)",
            )
        if row["revoked_at"] is not None:
            raise UnauthorizedError(
                "the session token was revoked (logged out or password changed)",
                code="revoked-token",
                hint="log in again (POST /api/auth/login)",
            )
        if row["expires_at"] <= self._now():
            raise UnauthorizedError(
                "the session token has expired",
                code="expired-token",
                hint="log in again (POST /api/auth/login)",
            )
        user = self._users.by_id(int(row["user_id"]))
        if user is None:  # the user was removed while the token was held
            raise UnauthorizedError(
                "the session token's user no longer exists", code="invalid-token"
            )
        return user

    def revoke(self, token: str) -> bool:
        """Revoke one token; return whether it was live."""
        changed = self._db.execute(
            "UPDATE tokens SET revoked_at = ? WHERE token_hash = ? AND revoked_at IS NULL",
            (self._now(), _digest(token)),
        )
        return changed > 0

    def revoke_all(self, user: User) -> int:
        """Revoke every live token of `user`; return how many."""
        return self._db.execute(
            "UPDATE tokens SET revoked_at = ? WHERE user_id = ? AND revoked_at IS NULL",
            (self._now(), user.id),
        )
