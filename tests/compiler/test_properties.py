"""Properties over random task trees: compiling either fails with a CompileError or gives a
domain that is deterministic, lossless in JSON and DDL, fully traced, expands every token by
force, emits each rule once, and keeps positions exclusive."""

from __future__ import annotations

import itertools

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import compiler
import soho
from compiler.locations import function_locations
from planner.domain import (
    TokenMarker,
    domain_from_json,
    domain_to_json,
    iter_values,
    read_ddl,
    write_ddl,
)
from tests.compiler.cells import CellBuilder, iri
from tests.compiler.exclusivity import violations

PERFORMERS = [("w",), ("r1",), ("w", "r1"), ("w", "r1"), ()]
PLACES = [None, "p0", "p1", "p2"]


@st.composite
def cells(draw: st.DrawFn) -> soho.CellKnowledge:
    """A random goal: simple, conjunctive and disjunctive tasks up to depth 3, shared subtrees,
    precedence and sequential norms, functions at random positions and performers."""
    expertise = draw(st.sampled_from([None, *soho.Expertise]))
    builder = (
        CellBuilder()
        .location("p0", at=(0.0, 0.0, 0.0))
        .location("p1", at=(0.8, 0.0, 0.0))
        .location("p2", at=(1.6, 0.0, 0.0))
        .robot("r1")
        .worker("w", expertise)
    )
    names = itertools.count()
    done: list[str] = []

    def task(depth: int) -> str:
        if done and draw(st.integers(0, 5)) == 0:
            return draw(st.sampled_from(done))  # share a finished subtree: never an ancestor
        kind = "simple" if depth == 0 else draw(st.sampled_from(["simple", "conj", "disj"]))
        name = f"t{next(names)}"
        if kind == "simple":
            function = f"f{next(names)}"
            start = draw(st.sampled_from(PLACES))
            end = draw(st.sampled_from(PLACES)) if start else None
            builder.function(
                function,
                by=draw(st.sampled_from(PERFORMERS)),
                duration=draw(st.floats(1.0, 100.0)),
                uncertainty=draw(st.sampled_from([None, 0.0, 3.0])),
                at=None if end else start,
                start=start if end else None,
                end=end,
            )
            builder.simple(name, function)
        else:
            children = list(dict.fromkeys(task(depth - 1) for _ in range(draw(st.integers(1, 3)))))
            if kind == "disj":
                builder.disjunctive(name, *children)
            else:
                builder.conjunctive(name, *children)
                for k, (a, b) in enumerate(itertools.combinations(children, 2)):
                    if draw(st.booleans()):
                        builder.precedence(f"{name}_p{k}", name, a, b)
                if len(children) >= 2 and draw(st.booleans()):
                    builder.sequential(f"{name}_s", name, *children[:2])
        done.append(name)
        return name

    builder.goal("g", task(draw(st.integers(0, 3))))
    return builder.build()


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(knowledge=cells(), pallets=st.integers(1, 3))
def test_random_cells_compile_to_sound_domains_or_fail_clearly(
    knowledge: soho.CellKnowledge, pallets: int
) -> None:
    try:
        result = compiler.compile(knowledge, ["g"] * pallets, "w")
    except compiler.CompileError as error:
        assert error.reason and error.hint
        return
    domain = result.domain
    again = compiler.compile(knowledge, ["g"] * pallets, "w")
    assert domain_to_json(again.domain) == domain_to_json(domain)
    assert domain_from_json(domain_to_json(domain)) == domain
    assert read_ddl(write_ddl(domain)) == domain
    assert len(set(domain.rules)) == len(domain.rules)
    assert all(TokenMarker.FORCE_EXPANSION in t.markers for r in domain.rules for t in r.tokens)
    values = {f"{sv.component}.{v.name}" for sv, v in iter_values(domain)}
    assert set(result.trace.elements(compiler.TraceKind.VALUE)) == values
    worker = domain.state_variable("Worker")
    for value in worker.values:
        if value.name != "Idle":
            function = result.trace.iris_of(compiler.TraceKind.VALUE, f"Worker.{value.name}")[0]
            assert iri("w") in {p.agent for p in knowledge.functions[function].performers}
            assert value.duration.upper is not None and value.duration.upper <= domain.horizon
    result.problem.check_against(domain)
    mixed = any(d.code is compiler.DiagnosticCode.OCCUPANCY_UNCOVERED for d in result.diagnostics)
    for label in ("p0", "p1", "p2"):

        def requires(component: str, value: str, label: str = label) -> bool:
            function = result.trace.iris_of(compiler.TraceKind.VALUE, f"{component}.{value}")[0]
            return iri(label) in function_locations(knowledge.functions[function])

        found = violations(domain, label, requires)
        assert not found or mixed, found
