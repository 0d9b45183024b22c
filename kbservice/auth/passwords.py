"""Password hashing with argon2id (OWASP's parameters: 19 MiB, 2 passes, 1 lane: ~70 ms here)."""

from __future__ import annotations

import functools
import secrets

import argon2

_HASHER = argon2.PasswordHasher(time_cost=2, memory_cost=19 * 1024, parallelism=1)


@functools.cache
def _dummy_hash() -> str:
    # Verified against when the user does not exist, so a login takes as long either way.
    return _HASHER.hash(secrets.token_urlsafe(16))


MIN_PASSWORD_LENGTH = 10


def hash_password(password: str) -> str:
    """Return the argon2id hash (with salt and parameters) of `password`."""
    return _HASHER.hash(password)


def verify_password(password_hash: str | None, password: str) -> bool:
    """Return whether `password` matches `password_hash` (None: spend the same time, say no)."""
    try:
        matched = _HASHER.verify(password_hash or _dummy_hash(), password)
        return matched and password_hash is not None
    except (argon2.exceptions.VerificationError, argon2.exceptions.InvalidHashError):
        return False


def needs_rehash(password_hash: str) -> bool:
    """Return whether a stored hash uses older parameters than today's."""
    return _HASHER.check_needs_rehash(password_hash)


def generate_password() -> str:
    """Return a random one-time password (16 URL-safe characters, ~96 bits)."""
    return secrets.token_urlsafe(12)
