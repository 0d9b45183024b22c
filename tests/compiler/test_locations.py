"""Positions: unary Free/Busy timelines, each pallet's own `<!>` occupancy, exclusivity, risk."""

from __future__ import annotations

from dataclasses import replace

import pytest

import compiler
from compiler.locations import function_locations
from planner.domain import Domain, TimelineRole, TokenMarker
from tests.compiler.cells import iri, station
from tests.compiler.exclusivity import violations
from tests.compiler.rules_view import kinds, rules_of


def _station_result(*goals: str) -> tuple[compiler.CompilationResult, dict[str, tuple[str, ...]]]:
    knowledge = station().build()
    result = compiler.compile(knowledge, list(goals) or ["job", "job"], "novice")
    return result, {f: function_locations(info) for f, info in knowledge.functions.items()}


def test_binary_locations_are_unary_free_busy_timelines_and_the_box_is_not() -> None:
    result, _ = _station_result()
    components = {sv.component: sv for sv in result.domain.state_variables}
    assert {"p0", "p1", "p2"} <= set(components) and "box" not in components
    p1 = components["p1"]
    assert p1.role is TimelineRole.PRIMITIVE
    assert [(v.name, v.successor_names) for v in p1.values] == [
        ("Free", ("Busy",)),
        ("Busy", ("Free",)),
    ]


def test_the_outermost_task_using_a_position_owns_one_forced_busy_token_its_children_lie_in() -> (
    None
):
    result, _ = _station_result()
    (rule,) = rules_of(result.domain, "job_task")
    busy = {t.component: t for t in rule.tokens if t.value == "Busy"}
    assert set(busy) == {"p0", "p1", "p2"}
    assert all(t.markers == (TokenMarker.FORCE_EXPANSION,) for t in busy.values())
    # pick-and-place: place (p0→p1) lies in the occupancies of both its start and end position
    assert kinds(rule, "DURING") == {
        ("place", "Busy"),
        ("screw", "Busy"),
        ("finish", "Busy"),
    }
    by_target = {}
    names = {t.id: t.value for t in rule.tokens}
    for r in rule.relations:
        if r.kind.value == "DURING":
            by_target.setdefault(rule.token(r.target).component, set()).add(names[r.source])
    assert by_target == {"p0": {"place"}, "p1": {"place", "screw", "finish"}, "p2": {"finish"}}
    # below the owner nobody creates another occupancy of the same position
    for value in ("place", "screw", "screw_worker", "screw_robot", "finish"):
        for inner in rules_of(result.domain, value):
            assert not [t for t in inner.tokens if t.value == "Busy"], value


@pytest.mark.parametrize("location", ["p0", "p1", "p2"])
def test_two_pallets_can_never_occupy_one_position_at_once(location: str) -> None:
    result, places = _station_result("job", "job")
    assert len(result.problem.goals) == 2

    def requires(component: str, value: str) -> bool:
        function = result.trace.iris_of(compiler.TraceKind.VALUE, f"{component}.{value}")[0]
        return iri(location) in places[function]

    assert violations(result.domain, location, requires) == []


def test_the_checker_finds_a_shared_occupancy_when_the_forced_expansion_is_missing() -> None:
    result, places = _station_result("job", "job")
    broken_rules = []
    for rule in result.domain.rules:
        if rule.value != "job_task":
            broken_rules.append(rule)
            continue
        # drop the forced expansion of the occupancies and the screw's DURING its own p1
        tokens = tuple(replace(t, markers=()) if t.value == "Busy" else t for t in rule.tokens)
        kept = tuple(
            r
            for r in rule.relations
            if not (r.kind.value == "DURING" and r.target == "b_p1" and r.source == "t2")
        )
        assert rule.token("t2").value == "screw"
        broken_rules.append(replace(rule, tokens=tokens, relations=kept))
    broken = Domain(
        name=result.domain.name,
        horizon=result.domain.horizon,
        state_variables=result.domain.state_variables,
        rules=tuple(broken_rules),
        annotations=result.domain.annotations,
    )

    def requires(component: str, value: str) -> bool:
        function = result.trace.iris_of(compiler.TraceKind.VALUE, f"{component}.{value}")[0]
        return iri("p1") in places[function]

    found = violations(broken, "p1", requires)
    assert any("may unify" in v for v in found)
    assert any("f-screw-h needs p1" in v for v in found) and any(
        "f-screw-r needs p1" in v for v in found
    )


def test_occupied_positions_start_busy_the_others_free() -> None:
    knowledge = station().build()
    state = compiler.CellState(occupied=(compiler.Occupancy("p2", until=30.0),))
    result = compiler.compile(
        knowledge, ["job"], "novice", options=compiler.CompileOptions(state=state)
    )
    facts = {t.component: t for t in result.problem.facts}
    assert facts["p0"].value == facts["p1"].value == "Free"
    assert facts["p2"].value == "Busy" and (facts["p2"].end.lower, facts["p2"].end.upper) == (
        30,
        30,
    )
    assert (facts["Worker"].value, facts["Cobot"].value) == ("Idle", "Idle")
    whole = compiler.compile(
        knowledge,
        ["job"],
        "novice",
        options=compiler.CompileOptions(state=compiler.CellState((compiler.Occupancy("p2"),))),
    )
    p2 = next(t for t in whole.problem.facts if t.component == "p2")
    assert p2.end.lower == p2.end.upper == whole.domain.horizon
    with pytest.raises(compiler.RequestError, match="box is not a binary location"):
        compiler.compile(
            knowledge,
            ["job"],
            "novice",
            options=compiler.CompileOptions(state=compiler.CellState((compiler.Occupancy("box"),))),
        )


def test_risk_is_highest_on_a_shared_position_lower_for_neighbours_none_far_away() -> None:
    # screw by the worker (p1) vs by the robot (p1): shared → 1.0; place (p0, p1) vs the robot's
    # screw (p1): shared; finish (p1, p2) likewise. Move the robot's screw to p2 and the place
    # (p0, p1) becomes a neighbour at 0.8 m: 0.5 · (1 − 0.8 / 1.0) = 0.1.
    builder = station()
    builder.function("f_screw_r", by=("r1",), duration=25, uncertainty=2, at="p2")
    result = compiler.compile(builder.build(), ["job"], "novice")
    risks = {(r.human.value, r.robot.value): r.risk for r in result.domain.annotations.risks}
    assert risks == {
        ("f-finish", "f-screw-r"): 1.0,
        ("f-place", "f-screw-r"): pytest.approx(0.1),
        ("f-screw-h", "f-screw-r"): pytest.approx(0.1),
    }
    far = compiler.compile(
        builder.build(),
        ["job"],
        "novice",
        options=compiler.CompileOptions(risk=compiler.RiskModel(radius_m=0.5)),
    )
    assert {(r.human.value, r.robot.value) for r in far.domain.annotations.risks} == {
        ("f-finish", "f-screw-r")
    }
