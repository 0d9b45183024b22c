"""Errors of the compiler: one root, one subclass per thing a user can get wrong.

Every message names the IRIs involved, the rule that was broken and what to change; `hint` holds
the fix separately so the CLI and the API can print it on its own line.
"""

from __future__ import annotations

from collections.abc import Sequence


def short(iri: str) -> str:
    """Return the local name of an IRI (after `#` or the last `/`)."""
    return iri.rsplit("#", 1)[-1].rsplit("/", 1)[-1]


class CompileError(Exception):
    """Knowledge that cannot be compiled into a planning domain; `iris` names what is wrong."""

    def __init__(self, message: str, *, hint: str = "", iris: Sequence[str] = ()) -> None:
        super().__init__(f"{message} (fix: {hint})" if hint else message)
        self.reason = message
        self.hint = hint
        self.iris = tuple(iris)


class UnknownGoalError(CompileError):
    """A requested goal that the knowledge base does not define."""


class UnknownWorkerError(CompileError):
    """A requested worker that the knowledge base does not define."""


class WorkerCannotWorkError(CompileError):
    """The worker can perform none of the functions the requested goals need."""


class InfeasibleTaskError(CompileError):
    """A task that no agent of the cell can do, on every way of achieving a requested goal."""


class CycleError(CompileError):
    """A cycle in the task tree (`dul:hasConstituent`) or in the precedence norms of a task."""


class NormError(CompileError):
    """A dangling norm (it names a task that is not a constituent of the task it describes) or
    two norms that contradict each other."""


class StructureError(CompileError):
    """A task tree the compiler cannot express: a missing node, a function directly under a
    complex task, an HRC task without the functions its modality needs."""


class DurationError(CompileError):
    """A function without a duration, or one that cannot fit in the given horizon."""


class RequestError(CompileError):
    """A malformed request: a pallet count below one, a pallet id twice, a window that is empty."""
