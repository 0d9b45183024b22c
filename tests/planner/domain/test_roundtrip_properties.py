"""Round trips through every format are lossless, for any valid, DDL-writable domain."""

from __future__ import annotations

import json

from hypothesis import HealthCheck, given, settings
from jsonschema import Draft202012Validator

from planner.domain import (
    Domain,
    Problem,
    SchemaName,
    domain_from_json,
    domain_to_json,
    problem_from_json,
    problem_to_json,
    read_ddl,
    read_ddl_with_warnings,
    read_pdl,
    schema_text,
    write_ddl,
    write_pdl,
)
from tests.planner.domain.strategies import domains, domains_and_problems

ROUND_TRIPS = settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow])
DOMAIN_SCHEMA = Draft202012Validator(json.loads(schema_text(SchemaName.DOMAIN)))
PROBLEM_SCHEMA = Draft202012Validator(json.loads(schema_text(SchemaName.PROBLEM)))


@ROUND_TRIPS
@given(domains())
def test_domain_json_round_trip_is_identity(domain: Domain) -> None:
    assert domain_from_json(domain_to_json(domain)) == domain


@ROUND_TRIPS
@given(domains())
def test_domain_ddl_round_trip_is_identity_without_warnings(domain: Domain) -> None:
    reading = read_ddl_with_warnings(write_ddl(domain))
    assert reading.domain == domain
    assert reading.warnings == ()


@ROUND_TRIPS
@given(domains())
def test_json_to_ddl_to_json_is_byte_identical(domain: Domain) -> None:
    text = domain_to_json(domain)
    assert domain_to_json(read_ddl(write_ddl(domain_from_json(text)))) == text


@ROUND_TRIPS
@given(domains())
def test_domain_json_validates_against_committed_schema(domain: Domain) -> None:
    errors = list(DOMAIN_SCHEMA.iter_errors(json.loads(domain_to_json(domain))))
    assert errors == []


@ROUND_TRIPS
@given(domains_and_problems())
def test_problem_round_trips(pair: tuple[Domain, Problem]) -> None:
    domain, problem = pair
    assert read_pdl(write_pdl(problem, domain), domain) == problem
    text = problem_to_json(problem)
    assert problem_from_json(text) == problem
    assert list(PROBLEM_SCHEMA.iter_errors(json.loads(text))) == []
    assert problem_to_json(read_pdl(write_pdl(problem_from_json(text), domain), domain)) == text


@ROUND_TRIPS
@given(domains())
def test_writing_is_deterministic(domain: Domain) -> None:
    assert write_ddl(domain) == write_ddl(read_ddl(write_ddl(domain)))
    assert domain_to_json(domain) == domain_to_json(domain_from_json(domain_to_json(domain)))
