"""The IR checks added with the file formats: values every format must be able to hold."""

from __future__ import annotations

import math

import pytest

from planner.domain import (
    Bounds,
    Domain,
    DomainError,
    Problem,
    RiskEntry,
    StateVariable,
    TimelineRole,
    Value,
    ValueRef,
    WorkerAnnotation,
)

SV = StateVariable("C", "tl", TimelineRole.PRIMITIVE, (Value("Idle", Bounds(1, None)),), "T")


@pytest.mark.parametrize("seconds", [0.0, -1.0, math.inf, math.nan])
def test_time_unit_must_be_a_positive_finite_number(seconds: float) -> None:
    with pytest.raises(DomainError, match="time_unit_seconds"):
        Domain("D", 10, (SV,), time_unit_seconds=seconds)


def test_origin_must_not_be_negative() -> None:
    with pytest.raises(DomainError, match="origin -1 must be ≥ 0"):
        Domain("D", 10, (SV,), origin=-1)


@pytest.mark.parametrize("risk", [math.inf, math.nan, -0.5])
def test_risk_must_be_finite_and_non_negative(risk: float) -> None:
    with pytest.raises(DomainError, match="finite and ≥ 0"):
        RiskEntry(ValueRef("W", "a"), ValueRef("R", "b"), risk)


@pytest.mark.parametrize("omega", [math.inf, math.nan, -0.1])
def test_uncertainty_index_must_be_finite_and_non_negative(omega: float) -> None:
    with pytest.raises(DomainError, match="uncertainty index"):
        WorkerAnnotation("iri", "Anna", "novice", omega)


def test_problem_horizon_must_be_positive() -> None:
    with pytest.raises(DomainError, match="horizon 0 must be ≥ 1"):
        Problem("P", "D", (), horizon=0)
    assert Problem("P", "D", (), horizon=1).horizon == 1
