"""What the IR can hold but DDL cannot spell: checked before writing, so output always parses.

PLATINUm's lexer reserves its keywords, variables must look like `?x`, and parameter
constraints are written in the normal form the reader produces (so that IR → DDL → IR is
exact); anything else is refused with the element named and the fix.
"""

from __future__ import annotations

from planner.domain.ddl.names import DDL_KEYWORDS, ddl_value_name
from planner.domain.ddl.parser import parse_expression
from planner.domain.errors import DomainError, DomainFormatError
from planner.domain.model import (
    IDENTIFIER,
    VARIABLE,
    Domain,
    EnumerationParameterType,
    ParameterConstraint,
    Problem,
)


def _fail(what: str, message: str) -> DomainFormatError:
    return DomainFormatError(f"cannot write {what} as DDL: {message}")


def check_name(what: str, name: str, kind: str) -> None:
    """Raise unless `name` is a DDL identifier that PLATINUm's lexer reads as a name."""
    if not IDENTIFIER.match(name):
        raise _fail(what, f"{kind} {name!r} is not a DDL identifier")
    if name in DDL_KEYWORDS:
        raise _fail(what, f"{kind} {name!r} is a DDL keyword; rename it")


def check_variables(what: str, variables: tuple[str, ...], where: str) -> None:
    """Raise unless every argument is a parameter variable (`?x`)."""
    for variable in variables:
        if not VARIABLE.match(variable):
            raise _fail(
                what,
                f"argument {variable!r} of {where} is not a variable; DDL arguments are "
                "variables (?x), bound by a constraint such as ?x = value",
            )


def check_constraints(what: str, constraints: tuple[ParameterConstraint, ...], where: str) -> None:
    """Raise unless each constraint side parses and is in the reader's normal form."""
    for constraint in constraints:
        for side, text in ((True, constraint.left), (False, constraint.right)):
            try:
                normal = parse_expression(text, left=side)
            except DomainFormatError as error:
                raise _fail(
                    what, f"constraint {text!r} in {where} is not a DDL expression ({error.reason})"
                ) from None
            if normal != text:
                raise _fail(what, f"write constraint side {text!r} in {where} as {normal!r}")


def check_domain(domain: Domain) -> None:
    """Raise DomainFormatError if `domain` cannot be written as DDL exactly."""
    what = f"domain {domain.name}"
    check_name(what, domain.name, "domain name")
    declared: set[str] = set()
    for parameter_type in domain.parameter_types:
        check_name(what, parameter_type.name, "parameter type")
        if parameter_type.name in declared:
            raise _fail(what, f"parameter type {parameter_type.name} is declared twice")
        declared.add(parameter_type.name)
        if isinstance(parameter_type, EnumerationParameterType):
            if not parameter_type.values:
                raise _fail(what, f"enumeration {parameter_type.name} has no values")
            for symbol in parameter_type.values:
                check_name(what, symbol, f"enumeration value of {parameter_type.name}")
    for sv in domain.state_variables:
        for kind, name in (
            ("component", sv.component),
            ("timeline", sv.timeline),
            ("component type", sv.type_name),
        ):
            check_name(what, name, kind)
        for value in sv.values:
            where = f"{sv.component}.{value.name}"
            check_name(what, ddl_value_name(value), "value")
            for type_name in value.parameter_types:
                if type_name not in declared:
                    raise _fail(
                        what, f"{where} has parameter type {type_name}, which is not declared"
                    )
            check_variables(what, value.parameter_variables, where)
            for k, successor in enumerate(value.successors):
                if successor in value.successors[:k]:
                    raise _fail(
                        what,
                        f"successor {successor.value} of {where} is listed twice; DDL reads "
                        "MEETS { } as a set, so remove the duplicate",
                    )
                check_variables(
                    what, successor.arguments, f"successor {successor.value} of {where}"
                )
            check_constraints(what, value.transition_constraints, where)
    for rule_id, rule in domain.rule_ids():
        check_variables(what, rule.trigger_arguments, f"the trigger of rule {rule_id}")
        check_constraints(what, rule.parameter_constraints, f"rule {rule_id}")
        for token in rule.tokens:
            check_name(what, token.id, f"token id in rule {rule_id}")
            check_variables(what, token.arguments, f"token {token.id} of rule {rule_id}")


def check_problem(problem: Problem, domain: Domain) -> None:
    """Raise DomainFormatError if `problem` cannot be written as PDL for `domain` exactly."""
    what = f"problem {problem.name}"
    check_name(what, problem.name, "problem name")
    check_name(what, problem.domain, "domain name")
    try:
        problem.check_against(domain)
    except DomainError as error:
        raise _fail(what, str(error)) from None
    for token in problem.tokens:
        check_name(what, token.id, "token id")
        check_variables(what, token.arguments, f"token {token.id}")
    check_constraints(what, problem.parameter_constraints, "the problem")
