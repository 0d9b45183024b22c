"""Operative norms → relations: precedence direction, sequential and parallel alternatives,
dangling and contradictory norms."""

from __future__ import annotations

from dataclasses import replace

import pytest

import compiler
from tests.compiler.cells import CellBuilder, iri, station
from tests.compiler.rules_view import kinds, relations, rules_of


def four_steps() -> CellBuilder:
    """A conjunctive task `work` with four independent one-function steps a, b, c, d."""
    builder = CellBuilder().robot("r1").worker("w", None)
    for step in "abcd":
        builder.function(f"f_{step}", by=("w",), duration=10, uncertainty=1)
        builder.simple(step, f"f_{step}")
    return builder.conjunctive("work", "a", "b", "c", "d").goal("g", "work")


def test_precedence_direction_comes_from_first_and_second_roles_not_from_set_order() -> None:
    builder = four_steps()
    builder.precedence("n1", "work", "d", "a")  # d first, although a sorts first
    (rule,) = rules_of(compiler.compile(builder.build(), ["g"], "w").domain, "work")
    assert kinds(rule, "BEFORE") == {("d", "a")}
    assert kinds(rule, "CONTAINS") == {("work", s) for s in "abcd"}
    assert ("d", "BEFORE", "[0, +INF]", "a") in relations(rule)


def test_a_sequential_norm_opens_one_alternative_rule_per_order() -> None:
    builder = four_steps()
    builder.sequential("s1", "work", "b", "c")
    result = compiler.compile(builder.build(), ["g"], "w")
    rules = rules_of(result.domain, "work")
    assert sorted(tuple(sorted(kinds(r, "BEFORE"))) for r in rules) == [
        (("b", "c"),),
        (("c", "b"),),
    ]
    notes = [
        result.trace.entry(compiler.TraceKind.RULE, f"Production_g_L0.work#{k}").note
        for k in (0, 1)
    ]
    assert all("norm ordering" in n for n in notes)
    assert iri("s1") in result.trace.iris_of(compiler.TraceKind.RULE, "Production_g_L0.work#0")


def test_a_sequential_norm_ordered_by_precedences_adds_nothing() -> None:
    builder = four_steps()
    builder.precedence("p1", "work", "b", "a").precedence("p2", "work", "a", "c")
    builder.sequential("s1", "work", "b", "c")
    (rule,) = rules_of(compiler.compile(builder.build(), ["g"], "w").domain, "work")
    assert kinds(rule, "BEFORE") == {("b", "a"), ("a", "c")}


def test_a_three_task_sequential_norm_keeps_only_orders_the_precedences_allow() -> None:
    builder = four_steps()
    builder.precedence("p1", "work", "a", "b")
    builder.sequential("s1", "work", "a", "b", "c")
    rules = rules_of(compiler.compile(builder.build(), ["g"], "w").domain, "work")
    # orders of {a, b, c} with a before b: abc, acb, cab; chained BEFOREs not implied by p1
    assert sorted(tuple(sorted(kinds(r, "BEFORE"))) for r in rules) == sorted(
        [
            (("a", "b"), ("b", "c")),
            (("a", "b"), ("a", "c"), ("c", "b")),
            (("a", "b"), ("c", "a")),
        ]
    )


def test_a_parallel_norm_gives_one_alternative_per_task_that_starts_last() -> None:
    builder = four_steps()
    builder.parallel("par", "work", "a", "b", "c")
    rules = rules_of(compiler.compile(builder.build(), ["g"], "w").domain, "work")
    assert len(rules) == 3
    found = {frozenset(kinds(r, "STARTS-DURING")) for r in rules}
    assert found == {
        frozenset({("a", "b"), ("a", "c")}),
        frozenset({("b", "a"), ("b", "c")}),
        frozenset({("c", "a"), ("c", "b")}),
    }
    assert all(
        bounds == "[0, +INF] [1, +INF]"
        for r in rules
        for _, k, bounds, _ in relations(r)
        if k == "STARTS-DURING"
    )


def test_parallel_against_precedence_is_an_error_naming_both_norms() -> None:
    builder = four_steps()
    builder.precedence("p1", "work", "a", "b").precedence("p2", "work", "b", "c")
    builder.parallel("par", "work", "a", "c")
    with pytest.raises(compiler.NormError) as caught:
        compiler.compile(builder.build(), ["g"], "w")
    assert {iri("par"), iri("p1"), iri("p2")} <= set(caught.value.iris)
    assert "par makes a and c overlap" in str(caught.value)


def test_precedence_cycle_is_an_error_naming_the_norms_of_the_cycle() -> None:
    builder = four_steps()
    builder.precedence("p1", "work", "a", "b").precedence("p2", "work", "b", "a")
    with pytest.raises(compiler.CycleError, match="form a cycle: a → b → a") as caught:
        compiler.compile(builder.build(), ["g"], "w")
    assert set(caught.value.iris) == {iri("p1"), iri("p2")}


def test_sequential_norms_whose_every_order_closes_a_cycle_are_an_error() -> None:
    builder = four_steps()
    builder.precedence("p1", "work", "a", "b")
    builder.sequential("s1", "work", "b", "c").sequential("s2", "work", "c", "a")
    # every choice: b<c & c<a closes a<b<c<a; c<b & c<a is fine; so it stays satisfiable
    rules = rules_of(compiler.compile(builder.build(), ["g"], "w").domain, "work")
    assert all(
        ("b", "c") not in kinds(r, "BEFORE") or ("c", "a") not in kinds(r, "BEFORE") for r in rules
    )
    builder = four_steps()
    builder.precedence("p1", "work", "a", "b").precedence("p2", "work", "b", "c")
    builder.parallel("par1", "work", "a", "d").parallel("par2", "work", "d", "c")
    builder.sequential("s1", "work", "d", "b")
    # d overlaps a and c, a < b < c, and d must not overlap b: impossible
    with pytest.raises(compiler.NormError, match="contradict each other"):
        compiler.compile(builder.build(), ["g"], "w")


def test_a_dangling_precedence_is_an_error_naming_the_norm_and_the_stray_task() -> None:
    builder = station()
    builder.precedence("bad", "job_task", "place", "screw_robot")  # not a constituent
    with pytest.raises(compiler.NormError) as caught:
        compiler.compile(builder.build(), ["job"], "novice")
    assert caught.value.iris[:2] == (iri("bad"), iri("screw_robot"))
    assert "never" not in str(caught.value) and "null" not in str(caught.value)
    assert "not a constituent of job_task" in str(caught.value)


def test_a_precedence_without_its_second_task_is_dangling() -> None:
    builder = station()
    builder.norms[iri("n_place_screw")] = replace(
        builder.norms[iri("n_place_screw")], tasks=(iri("place"),)
    )
    with pytest.raises(compiler.NormError, match="needs both isFirstTask and isSecondTask"):
        compiler.compile(builder.build(), ["job"], "novice")


def test_too_many_alternatives_is_an_error_with_the_option_to_raise_the_limit() -> None:
    builder = four_steps()
    builder.sequential("s1", "work", "a", "b", "c", "d")  # 24 orders
    with pytest.raises(compiler.NormError, match="max_norm_alternatives"):
        compiler.compile(
            builder.build(), ["g"], "w", options=compiler.CompileOptions(max_norm_alternatives=8)
        )
    assert len(rules_of(compiler.compile(builder.build(), ["g"], "w").domain, "work")) == 24


def test_norms_on_a_disjunctive_task_are_ignored_with_a_warning() -> None:
    builder = station()
    builder.precedence("odd", "screw", "screw_worker", "screw_robot")
    result = compiler.compile(builder.build(), ["job"], "novice")
    (warning,) = [d for d in result.warnings() if d.code is compiler.DiagnosticCode.NORM_IGNORED]
    assert warning.iris == (iri("odd"), iri("screw"))
