"""The trace: every state variable, value, rule and problem token maps to ontology IRIs."""

from __future__ import annotations

import pytest

import compiler
from planner.domain import iter_values
from tests.compiler.cells import iri, station


def test_every_ir_element_is_traced_to_iris() -> None:
    result = compiler.compile(station().build(), ["J1", "J1"], "expert")
    trace = result.trace
    kinds = compiler.TraceKind
    assert set(trace.elements(kinds.STATE_VARIABLE)) == {
        sv.component for sv in result.domain.state_variables
    }
    assert set(trace.elements(kinds.VALUE)) == {
        f"{sv.component}.{v.name}" for sv, v in iter_values(result.domain)
    }
    assert set(trace.elements(kinds.RULE)) == {rid for rid, _ in result.domain.rule_ids()}
    assert set(trace.elements(kinds.PROBLEM_TOKEN)) == {t.id for t in result.problem.tokens}
    assert all(entry.iris for entry in trace.entries)
    assert trace.iris_of(kinds.VALUE, "Worker.f-screw-h") == (iri("f_screw_h"), iri("expert"))
    assert trace.iris_of(kinds.VALUE, "Production_job_L1.screw") == (iri("screw"), iri("job"))
    rule = trace.entry(kinds.RULE, "Production_job_L2.screw_robot#0")
    assert rule.iris == (iri("screw_robot"), iri("f_screw_r"), iri("r1"))
    assert rule.note == "r1 performs f_screw_r"
    owner = trace.iris_of(kinds.RULE, "Production_job_L0.job_task#0")
    assert {iri("n_place_screw"), iri("p0"), iri("p1"), iri("p2")} <= set(owner)
    assert {e.element for e in trace.elements_from(iri("f_place"))} >= {
        "Worker.f-place",
        "Production_job_L1.place#0",
    }


def test_trace_json_round_trips_and_rejects_garbage() -> None:
    trace = compiler.compile(station().build(), ["J1"], "novice").trace
    text = trace.to_json()
    assert compiler.Trace.from_json(text) == trace
    assert text.endswith("\n") and '"schema_version": "1.0"' in text
    with pytest.raises(compiler.TraceFormatError, match="schema_version"):
        compiler.Trace.from_json('{"entries": []}')
    with pytest.raises(compiler.TraceFormatError, match=r"entries\[0\].kind"):
        compiler.Trace.from_json('{"schema_version": "1.0", "entries": [{"kind": "x"}]}')
    with pytest.raises(KeyError, match="no rule 'nope'"):
        trace.entry(compiler.TraceKind.RULE, "nope")
