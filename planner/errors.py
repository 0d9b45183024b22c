"""The root exception of the planner (synthesis, validation, Gantt, CLI)."""

from __future__ import annotations


class PlannerError(Exception):
    """A planning request that cannot be carried out; the message says what to change."""
