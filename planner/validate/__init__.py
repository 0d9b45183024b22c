"""The independent plan validator: checks a plan against its domain and problem from the IR."""

from planner.validate.report import ValidationReport, Violation, ViolationKind
from planner.validate.validator import validate_plan

__all__ = ["ValidationReport", "Violation", "ViolationKind", "validate_plan"]
