"""Durable operational records in SQLite: users, tokens, audit, plans, sessions, events."""

from kbservice.store.database import Database

__all__ = ["Database"]
