"""What both builders share: locating offsets, collecting warnings, mapping small pieces."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from planner.domain.ddl.diagnostics import FormatWarning, FormatWarningKind
from planner.domain.ddl.lexer import Tokens
from planner.domain.ddl.syntax import Constraint, Decision, Range
from planner.domain.errors import DomainError, DomainFormatError
from planner.domain.model import Bounds, ParameterConstraint, ParameterOperator, TokenMarker

T = TypeVar("T")

_MARKERS = {marker.value: marker for marker in TokenMarker}


class BuildContext:
    """Positions, errors and warnings of one file being mapped to the IR."""

    def __init__(self, tokens: Tokens) -> None:
        self.tokens = tokens
        self.source: Path | None = None if tokens.source is None else Path(tokens.source)
        self.warnings: list[FormatWarning] = []

    def error(self, offset: int, message: str) -> DomainFormatError:
        """Return a DomainFormatError at `offset`."""
        return self.tokens.error(offset, message)

    def warn(self, kind: FormatWarningKind, subject: str, message: str, offset: int) -> None:
        """Record a warning at `offset`."""
        line, column = self.tokens.position(offset)
        self.warnings.append(FormatWarning(kind, subject, message, self.source, line, column))

    def build(self, offset: int, factory: Callable[[], T]) -> T:
        """Return `factory()`, turning an IR validation failure into an error at `offset`."""
        try:
            return factory()
        except DomainFormatError:
            raise
        except DomainError as error:
            raise self.error(offset, str(error)) from None

    def bounds(self, interval: Range, what: str) -> Bounds:
        """Return a range as Bounds: the lower bound finite, `+INF` above as `None`."""
        if math.isinf(interval.lower):
            raise self.error(interval.offset, f"the lower bound of {what} must be a number")
        upper = None if math.isinf(interval.upper) else int(interval.upper)
        return self.build(interval.offset, lambda: Bounds(int(interval.lower), upper))

    def markers(self, decision_markers: tuple[str, ...], offset: int) -> tuple[TokenMarker, ...]:
        """Return token markers; raise on markers DDL does not define."""
        markers = []
        for text in decision_markers:
            marker = _MARKERS.get(text)
            if marker is None:
                raise self.error(
                    offset, f"unknown token marker <{text}>; use <!>, <?>, <fact> or <goal>"
                )
            markers.append(marker)
        return tuple(markers)

    def arguments(self, decision: Decision, bindings: list[ParameterConstraint]) -> tuple[str, ...]:
        """Return a decision's variables; inline `?x = v` bindings go to `bindings`."""
        for argument in decision.arguments:
            if argument.binding is not None:
                bindings.append(
                    ParameterConstraint(argument.variable, ParameterOperator.EQ, argument.binding)
                )
        return tuple(argument.variable for argument in decision.arguments)

    def reject_resource(self, decision: Decision) -> None:
        """Raise the 'resources are not supported yet' error for resource decisions."""
        if decision.resource:
            raise self.error(
                decision.offset,
                f"resources are not supported yet: {decision.name}(…) uses a resource, which "
                "the planning IR does not model; model the resource as a state variable",
            )


def constraints(nodes: tuple[Constraint, ...]) -> tuple[ParameterConstraint, ...]:
    """Return parsed parameter constraints as IR constraints."""
    return tuple(
        ParameterConstraint(node.left, ParameterOperator(node.operator), node.right)
        for node in nodes
    )
