"""What the planner optimizes: cycle time, robust cycle time, collision risk, idle balance."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from planner.errors import PlannerError


class ObjectiveKind(StrEnum):
    """A measure of a plan the solver can minimize."""

    MAKESPAN = "makespan"  # end of the last token − origin
    RISK = "risk"  # Σ over overlapping human/robot token pairs of their risk weight
    IDLE_BALANCE = "idle_balance"  # largest − smallest busy time over agent timelines


class DurationMode(StrEnum):
    """Which duration of a contingent token the solver schedules with."""

    NOMINAL = "nominal"  # Value.expected_duration: the expected cycle time
    WORST_CASE = "worst_case"  # the upper bound: the cycle time whatever nature does


@dataclass(frozen=True, slots=True)
class Objective:
    """A weighted sum of measures, scheduled with nominal or worst-case contingent durations."""

    terms: tuple[tuple[ObjectiveKind, float], ...] = ((ObjectiveKind.MAKESPAN, 1.0),)
    durations: DurationMode = DurationMode.NOMINAL

    def __post_init__(self) -> None:
        if not self.terms:
            raise PlannerError("an objective needs at least one term")
        for kind, weight in self.terms:
            if not weight > 0:
                raise PlannerError(f"objective term {kind.value}: the weight must be > 0")

    @classmethod
    def makespan(cls) -> Objective:
        """Return: minimize the nominal cycle time."""
        return cls()

    @classmethod
    def robust(cls) -> Objective:
        """Return: minimize the cycle time with every contingent duration at its upper bound."""
        return cls(durations=DurationMode.WORST_CASE)

    @classmethod
    def risk(cls, *, durations: DurationMode = DurationMode.NOMINAL) -> Objective:
        """Return: minimize the collision risk."""
        return cls(terms=((ObjectiveKind.RISK, 1.0),), durations=durations)

    @classmethod
    def idle_balance(cls, *, durations: DurationMode = DurationMode.NOMINAL) -> Objective:
        """Return: minimize the spread of busy time between agents."""
        return cls(terms=((ObjectiveKind.IDLE_BALANCE, 1.0),), durations=durations)

    @classmethod
    def weighted(
        cls,
        *,
        makespan: float = 0.0,
        risk: float = 0.0,
        idle_balance: float = 0.0,
        durations: DurationMode = DurationMode.NOMINAL,
    ) -> Objective:
        """Return: minimize `makespan·M + risk·R + idle_balance·B` (zero weights are dropped)."""
        terms = tuple(
            (kind, weight)
            for kind, weight in (
                (ObjectiveKind.MAKESPAN, makespan),
                (ObjectiveKind.RISK, risk),
                (ObjectiveKind.IDLE_BALANCE, idle_balance),
            )
            if weight
        )
        return cls(terms=terms, durations=durations)

    def uses(self, kind: ObjectiveKind) -> bool:
        """Return whether the objective has a term of `kind`."""
        return any(k is kind for k, _ in self.terms)

    def describe(self) -> str:
        """Return a short text such as `makespan` or `2*makespan + risk (worst_case)`."""
        parts = [k.value if w == 1 else f"{w:g}*{k.value}" for k, w in self.terms]
        text = " + ".join(parts)
        if self.durations is DurationMode.WORST_CASE:
            text = "robust " + text if text == "makespan" else f"{text} (worst_case)"
        return text


@dataclass(frozen=True, slots=True)
class Lexicographic:
    """Optimize `stages[0]`, then `stages[1]` without worsening the first, and so on."""

    stages: tuple[Objective, ...]

    def __post_init__(self) -> None:
        if not self.stages:
            raise PlannerError("a lexicographic objective needs at least one stage")
        modes = {stage.durations for stage in self.stages}
        if len(modes) > 1:
            raise PlannerError(
                "the stages of a lexicographic objective must use one duration mode; "
                "use either nominal or worst-case durations for all of them"
            )

    @property
    def durations(self) -> DurationMode:
        """Return the duration mode shared by the stages."""
        return self.stages[0].durations

    def uses(self, kind: ObjectiveKind) -> bool:
        """Return whether any stage has a term of `kind`."""
        return any(stage.uses(kind) for stage in self.stages)

    def describe(self) -> str:
        """Return e.g. `lexicographic(risk, makespan)`."""
        return "lexicographic(" + ", ".join(s.describe() for s in self.stages) + ")"


ObjectiveSpec = Objective | Lexicographic
