"""`soho plan` and `soho plan check`: the planner's own command, registered on the `soho` CLI."""

from __future__ import annotations

import argparse


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add `soho plan` (the planner defines its arguments; this is only the wiring)."""
    from planner.cli import add_plan_commands

    add_plan_commands(subparsers)
