"""What the validator reports: violations, each naming the token, rule, relation and numbers."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum


class ViolationKind(StrEnum):
    """The rule of the timeline semantics a plan breaks."""

    NO_PLAN = "no_plan"  # the plan's status carries no tokens
    UNKNOWN_ELEMENT = "unknown_element"  # a token names what the domain does not declare
    DUPLICATE_TOKEN = "duplicate_token"
    MISSING_GOAL = "missing_goal"
    MISSING_FACT = "missing_fact"
    WINDOW = "window"  # a goal or fact outside its time window
    HORIZON = "horizon"  # a token before the origin or after the horizon
    DURATION = "duration"  # a duration outside its value's bounds
    CONTINGENT = "contingent"  # a contingent duration missing from, or squeezed by, the network
    MISSING_RULE = "missing_rule"  # a token of a value with rules names no valid alternative
    MISSING_TOKEN = "missing_token"  # a rule's token variable is not in the plan (decomposition)
    WRONG_TOKEN = "wrong_token"  # a requirement satisfied by a token of another value
    MARKER = "marker"  # <!> unified or <?> not unified
    RELATION = "relation"  # a rule or problem relation that does not hold
    BAD_REQUIREMENT = "bad_requirement"  # a token claims to satisfy a requirement that is not one
    ORPHAN = "orphan"  # a required token no chosen rule asks for
    OVERLAP = "overlap"  # two tokens of a unary timeline overlap
    TRANSITION = "transition"  # consecutive tokens not joined by legal transitions
    NOT_ENFORCED = "not_enforced"  # the network does not guarantee a constraint the plan needs
    INCONSISTENT = "inconsistent"  # the network has no solution
    SCHEDULE = "schedule"  # the plan's schedule is not a solution of its own network


@dataclass(frozen=True, slots=True)
class Violation:
    """One broken rule: what, where, and the numbers."""

    kind: ViolationKind
    message: str
    token: str | None = None
    rule: str | None = None
    relation: str | None = None

    def __str__(self) -> str:
        return f"[{self.kind.value}] {self.message}"


@dataclass(frozen=True, slots=True)
class ValidationReport:
    """Every violation found; a plan is valid when there is none."""

    violations: tuple[Violation, ...]
    checked_tokens: int = 0
    checked_relations: int = 0

    @property
    def valid(self) -> bool:
        """Return whether the plan breaks no rule."""
        return not self.violations

    def of_kind(self, kind: ViolationKind) -> tuple[Violation, ...]:
        """Return the violations of one kind."""
        return tuple(v for v in self.violations if v.kind is kind)

    def summary(self) -> str:
        """Return a short text: 'valid (…)' or the count per kind."""
        if self.valid:
            return (
                f"valid ({self.checked_tokens} tokens, {self.checked_relations} relations checked)"
            )
        counts: dict[str, int] = {}
        for v in self.violations:
            counts[v.kind.value] = counts.get(v.kind.value, 0) + 1
        parts = ", ".join(f"{n} {k}" for k, n in sorted(counts.items()))
        return f"{len(self.violations)} violations ({parts})"
