"""HermiT plus SOHO's capability rules on a tiny cell, with provenance and caching."""

from __future__ import annotations

from pathlib import Path

import pytest

import soho
from soho.model import AgentKind, Provenance
from soho.reasoning import dl
from tests.soho.conftest import DATA, MINI

pytestmark = pytest.mark.needs_java


def test_robot_functions_are_inferred_from_capabilities(mini_kb: soho.KnowledgeBase) -> None:
    knowledge = mini_kb.knowledge()
    robot = knowledge.agent(MINI + "robot")
    assert robot.kind is AgentKind.ROBOT
    assert robot.functions == ((MINI + "f_mount_r", Provenance.INFERRED),)


def test_typed_functions_go_only_to_the_right_kind_of_agent(mini_kb: soho.KnowledgeBase) -> None:
    mount_h = mini_kb.knowledge().functions[MINI + "f_mount_h"]
    assert {p.agent for p in mount_h.performers} == {MINI + "ann", MINI + "bob"}
    assert all(p.kind is AgentKind.HUMAN for p in mount_h.performers)


def test_minimum_expertise_keeps_the_novice_off_the_check(mini_kb: soho.KnowledgeBase) -> None:
    check = mini_kb.knowledge().functions[MINI + "f_check"]
    assert [p.agent for p in check.performers] == [MINI + "bob"]


def test_simple_tasks_are_assignable_and_functions_get_targets(mini_kb: soho.KnowledgeBase) -> None:
    knowledge = mini_kb.knowledge()
    assert set(knowledge.tasks[MINI + "mount_r"].assignable_to) == {MINI + "robot"}
    function = knowledge.functions[MINI + "f_mount_h"]
    assert function.target == MINI + "piece"
    assert function.target_provenance is Provenance.INFERRED


def test_inferred_facts_are_in_their_own_graph(mini_kb: soho.KnowledgeBase) -> None:
    view = mini_kb.view()
    assert (
        view.provenance(MINI + "f_mount_r", soho.vocab.SOHO.canBePerformedBy, MINI + "robot")
        is Provenance.INFERRED
    )
    assert (
        view.provenance(
            MINI + "ann", soho.vocab.SOHO.hasExpertiseLevel, soho.vocab.SOHO.NS + "novice"
        )
        is Provenance.ASSERTED
    )


def test_unchanged_ontology_does_not_start_java_again(
    cache_dir: Path, monkeypatch: pytest.MonkeyPatch, mini_kb: soho.KnowledgeBase
) -> None:
    def no_java(preference: str = "hermit") -> None:
        raise AssertionError("the reasoner was started although the result is cached")

    monkeypatch.setattr(dl, "choose_reasoner", no_java)
    kb = soho.load(DATA / "mini_cell.ttl", cache_dir=cache_dir)
    outcome = kb.reason()
    assert outcome.info.cached
    assert (
        kb.knowledge().agent(MINI + "robot").functions
        == mini_kb.knowledge().agent(MINI + "robot").functions
    )


def test_inconsistency_names_the_clashing_individual(tmp_path: Path, cache_dir: Path) -> None:
    text = (DATA / "mini_cell.ttl").read_text(encoding="utf-8")
    broken = tmp_path / "clash.ttl"
    broken.write_text(text + "\n:robot a soho:WorkOperator .\n", encoding="utf-8")
    kb = soho.load(broken, cache_dir=cache_dir)
    with pytest.raises(soho.InconsistentOntologyError) as caught:
        kb.reason()
    message = str(caught.value)
    assert "robot is a Cobot and a Human (as a WorkOperator)" in message
    assert "Cobot and Human are disjoint" in message


def test_inconsistency_is_cached_too(
    tmp_path: Path, cache_dir: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    text = (DATA / "mini_cell.ttl").read_text(encoding="utf-8")
    broken = tmp_path / "clash2.ttl"
    broken.write_text(text + "\n:ann a soho:Cobot .\n", encoding="utf-8")
    with pytest.raises(soho.InconsistentOntologyError):
        soho.load(broken, cache_dir=cache_dir).reason()
    monkeypatch.setattr(dl, "choose_reasoner", lambda preference="hermit": 1 / 0)
    with pytest.raises(soho.InconsistentOntologyError, match="ann is a"):
        soho.load(broken, cache_dir=cache_dir).reason()


def test_an_inconsistency_our_checks_cannot_see_is_explained_by_pellet(
    tmp_path: Path, cache_dir: Path
) -> None:
    if dl.pick_java(dl.PELLET_MINIMUM_JAVA) is None:
        pytest.skip("Pellet's explanation needs Java 25 or newer")
    # A cardinality restriction: no two asserted facts contradict each other directly.
    text = (
        (DATA / "mini_cell.ttl").read_text(encoding="utf-8")
        + """
soho:holds a owl:ObjectProperty .
:Holder a owl:Class ; rdfs:subClassOf [ a owl:Restriction ; owl:onProperty soho:holds ;
    owl:maxCardinality "1"^^xsd:nonNegativeInteger ] .
:ann a :Holder ; soho:holds :bob , :robot .
"""
    )
    broken = tmp_path / "hidden.ttl"
    broken.write_text(text, encoding="utf-8")
    with pytest.raises(soho.InconsistentOntologyError) as caught:
        soho.load(broken, cache_dir=cache_dir).reason()
    message = str(caught.value)
    assert "Pellet's justification" in message and "holds max 1" in message
