"""The bundled case study (ontologies/lus_cell.owl) through the knowledge base."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
import rdflib

import soho
from soho.model import AgentKind, Expertise, Handedness, InstructionDetail, Provenance
from soho.vocab import SOHO
from tests.conftest import ONTOLOGIES

pytestmark = pytest.mark.needs_java
LUS = "https://soho-cell.org/ontologies/lus_cell#"


@pytest.fixture(scope="module")
def lus(tmp_path_factory: pytest.TempPathFactory) -> Iterator[soho.KnowledgeBase]:
    kb = soho.load(ONTOLOGIES / "lus_cell.owl", cache_dir=tmp_path_factory.mktemp("lus-cache"))
    kb.reason()
    yield kb
    kb.close()


def test_both_ontologies_parse_with_rdflib_too() -> None:
    for name in ("soho.owl", "lus_cell.owl"):
        graph = rdflib.Graph().parse(ONTOLOGIES / name, format="xml")
        assert len(graph) > 500


def test_the_case_study_validates(lus: soho.KnowledgeBase) -> None:
    report = lus.validate()
    assert report.conforms, [v.as_diagnostic().message for v in report.errors]
    assert not report.warnings


def test_robot_functions_come_only_from_its_capabilities(lus: soho.KnowledgeBase) -> None:
    source = rdflib.Graph().parse(ONTOLOGIES / "lus_cell.owl", format="xml")
    robot = rdflib.URIRef(LUS + "ur10e")
    asserted = set(source.subjects(rdflib.URIRef(SOHO.canBePerformedBy), robot)) | set(
        source.objects(robot, rdflib.URIRef(SOHO.canPerform))
    )
    assert not asserted, "the case study must not assert the robot's functions"
    agent = lus.knowledge().agent(LUS + "ur10e")
    assert agent.kind is AgentKind.ROBOT
    assert len(agent.functions) >= 10
    assert {p for _, p in agent.functions} == {Provenance.INFERRED}


def test_three_workers_with_distinct_profiles(lus: soho.KnowledgeBase) -> None:
    workers = {w.expertise: w for w in lus.knowledge().workers}
    assert set(workers) == {Expertise.NOVICE, Expertise.INTERMEDIATE, Expertise.EXPERT}
    expert, novice = workers[Expertise.EXPERT], workers[Expertise.NOVICE]
    assert expert.preferences.handedness is Handedness.LEFT
    assert novice.preferences.instruction_detail is InstructionDetail.EXTENDED


def test_the_novice_can_do_fewer_functions_and_is_slower(lus: soho.KnowledgeBase) -> None:
    knowledge = lus.knowledge()
    by_level = {w.expertise: w for w in knowledge.workers}
    functions = {
        level: {f for f, _ in knowledge.agent(w.iri).functions} for level, w in by_level.items()
    }
    assert functions[Expertise.NOVICE] < functions[Expertise.EXPERT]
    novice, expert = by_level[Expertise.NOVICE], by_level[Expertise.EXPERT]
    shared = {s.function for s in novice.statistics} & {s.function for s in expert.statistics}
    assert shared
    for function in shared:
        n, e = novice.statistics_for(function), expert.statistics_for(function)
        assert n is not None and e is not None and n.mean > e.mean


def test_every_human_function_has_instructions_and_locations_have_poses(
    lus: soho.KnowledgeBase,
) -> None:
    knowledge = lus.knowledge()
    human = [
        f
        for f in knowledge.functions.values()
        if any(p.kind is AgentKind.HUMAN for p in f.performers)
    ]
    for function in human:
        instruction = knowledge.instructions_for(function.iri)
        assert instruction is not None and instruction.plain and instruction.extended
    assert all(loc.pose is not None for loc in knowledge.locations)
    pick_places = [f for f in knowledge.functions.values() if "PickPlace" in f.classes]
    assert pick_places and all(f.is_pick_place and f.location is None for f in pick_places)


def test_store_keeps_records_across_reloads(tmp_path: Path) -> None:
    store = tmp_path / "kb.sqlite3"
    kb = soho.load(ONTOLOGIES / "lus_cell.owl", store=store, cache_dir=tmp_path / "cache")
    kb.reason()
    worker = kb.knowledge().workers[0]
    function = worker.statistics[0].function
    before = worker.statistics_for(function)
    assert before is not None
    kb.add_performance_record(worker=worker.iri, function=function, duration_s=1.0)
    kb.close()
    again = soho.load(ONTOLOGIES / "lus_cell.owl", store=store, cache_dir=tmp_path / "cache")
    again.reason()
    after = again.knowledge().worker(worker.iri).statistics_for(function)
    assert after is not None and after.count == before.count + 1
    again.close()


def test_a_store_reloaded_with_another_ontology_forgets_the_old_one(tmp_path: Path) -> None:
    store = tmp_path / "kb.sqlite3"
    mini = Path(__file__).resolve().parents[1] / "data" / "soho" / "mini_cell.ttl"
    first = soho.load(mini, store=store, cache_dir=tmp_path / "cache")
    first.reason()
    assert [g.name for g in first.knowledge().goals] == ["goal"]
    first.close()
    for _ in range(2):  # twice: a restart must not add a second copy of the files either
        again = soho.load(ONTOLOGIES / "lus_cell.owl", store=store, cache_dir=tmp_path / "cache")
        again.reason()
        goals = again.knowledge().goals
        assert len(goals) == 3 and "goal" not in {g.name for g in goals}
        again.close()
