"""Property tests of the HTTP API against its own OpenAPI document (schemathesis).

For each operation a bounded number of generated requests (valid and invalid ones), as a
supervisor and without a token: no answer is a 5xx, every 4xx carries the error body, and every
answer matches the documented status codes, content types and response schemas.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import schemathesis
from hypothesis import HealthCheck, given, settings
from hypothesis.errors import Unsatisfiable
from schemathesis import GenerationMode
from schemathesis import checks as st_checks

from tests.kbservice.api.test_openapi import STABLE_OPERATION_IDS
from tests.kbservice.conftest import cell_settings
from tests.kbservice.support import Cell, start_cell

pytestmark = pytest.mark.slow

# Uploads have their own tests: a generated body could be a real ontology and start the
# reasoner for each example.
OPERATIONS = sorted(STABLE_OPERATION_IDS - {"upload_ontology"})
EXAMPLES = {GenerationMode.POSITIVE: 12, GenerationMode.NEGATIVE: 8}


@pytest.fixture(scope="module")
def fuzzed_cell(tmp_path_factory: pytest.TempPathFactory, service_cache: Path) -> Iterator[Cell]:
    """A cell of its own: generated requests lock accounts and change preferences."""
    settings = cell_settings(
        tmp_path_factory.mktemp("fuzzed-cell"),
        service_cache,
        login_attempts_per_minute=10_000,
        login_max_failures=10_000,
        planner_time_limit_s=2,
    )
    with start_cell(settings) as cell:
        yield cell


@pytest.fixture(scope="module")
def api_schema(fuzzed_cell: Cell) -> Any:
    return schemathesis.openapi.from_url(f"{fuzzed_cell.url}/api/openapi.json")


@pytest.fixture
def supervisor(fuzzed_cell: Cell) -> dict[str, str]:
    # A fresh token per operation: a generated logout revokes the one it was sent with.
    return fuzzed_cell.login("supervisor")


def error_body(ctx: Any, response: Any, case: Any) -> bool | None:
    """Every 4xx answer is `{"error", "detail", "hint"}` (plus optional fields)."""
    if 400 <= response.status_code < 500:
        body = response.json()
        missing = {"error", "detail", "hint"} - set(body)
        assert not missing, f"{response.status_code} without {sorted(missing)}: {body}"
        assert isinstance(body["error"], str) and body["error"]
    return None


CHECKS = [
    st_checks.not_a_server_error,
    st_checks.status_code_conformance,
    st_checks.content_type_conformance,
    st_checks.response_schema_conformance,
    error_body,
]


def _run(operation: Any, mode: GenerationMode, headers: dict[str, str] | None) -> None:
    @settings(
        max_examples=EXAMPLES[mode],
        deadline=None,
        suppress_health_check=list(HealthCheck),
        database=None,
        derandomize=True,
    )
    @given(case=operation.as_strategy(generation_mode=mode))
    def exercise(case: Any) -> None:
        case.call_and_validate(headers=headers, checks=CHECKS)

    try:
        exercise()
    except Unsatisfiable:
        # An operation without parameters or body has no invalid request to generate.
        assert mode is GenerationMode.NEGATIVE
        pytest.skip(f"{operation.label} takes no input that could be invalid")


@pytest.mark.parametrize("mode", list(EXAMPLES), ids=lambda m: m.value)
@pytest.mark.parametrize("operation_id", OPERATIONS)
def test_operation_as_a_supervisor(
    operation_id: str, mode: GenerationMode, api_schema: Any, supervisor: dict[str, str]
) -> None:
    _run(api_schema.find_operation_by_id(operation_id), mode, supervisor)


@pytest.mark.parametrize("operation_id", OPERATIONS)
def test_operation_without_a_token(operation_id: str, api_schema: Any) -> None:
    _run(api_schema.find_operation_by_id(operation_id), GenerationMode.POSITIVE, None)
