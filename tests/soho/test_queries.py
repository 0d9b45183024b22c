"""Typed queries over the tiny cell: the task tree, workers, statistics, locations."""

from __future__ import annotations

import pytest

import soho
from soho.model import Expertise, Handedness, NormKind, TaskKind
from tests.soho.conftest import MINI

pytestmark = pytest.mark.needs_java


def test_goal_method_and_task_tree(mini_kb: soho.KnowledgeBase) -> None:
    knowledge = mini_kb.knowledge()
    (goal,) = knowledge.goals
    assert goal.iri == MINI + "goal" and goal.methods == (MINI + "method",)
    assert knowledge.methods[MINI + "method"].tasks == (MINI + "process",)
    tasks = knowledge.tasks
    assert tasks[MINI + "process"].kind is TaskKind.CONJUNCTIVE
    assert tasks[MINI + "mount"].kind is TaskKind.DISJUNCTIVE
    assert tasks[MINI + "mount"].constituents == (MINI + "mount_h", MINI + "mount_r")
    assert tasks[MINI + "mount_h"].kind is TaskKind.SIMPLE
    assert tasks[MINI + "f_mount_h"].kind is TaskKind.FUNCTION


def test_precedence_norm_keeps_its_direction(mini_kb: soho.KnowledgeBase) -> None:
    norm = mini_kb.knowledge().norms[MINI + "norm1"]
    assert norm.kind is NormKind.PRECEDENCE
    assert norm.parent == MINI + "process"
    assert norm.tasks == (MINI + "mount", MINI + "check")


def test_worker_profile_and_statistics(mini_kb: soho.KnowledgeBase) -> None:
    ann = mini_kb.knowledge().worker(MINI + "ann")
    assert ann.expertise is Expertise.NOVICE
    assert ann.expertise.uncertainty_index == 0.8
    assert ann.preferences.handedness is Handedness.LEFT
    stats = ann.statistics_for(MINI + "f_mount_h")
    assert stats is not None
    # the failure (90 s) does not count towards the mean duration, but towards the success rate
    assert (stats.count, stats.mean) == (2, 45.0)
    assert stats.std == pytest.approx(7.0710678, rel=1e-6)
    assert stats.success_rate == pytest.approx(2 / 3)


def test_locations_and_functions(mini_kb: soho.KnowledgeBase) -> None:
    knowledge = mini_kb.knowledge()
    location = knowledge.location("p1")
    assert location.binary and location.capacity == 1
    assert location.pose is not None and location.pose.position.x == pytest.approx(1.1)
    mount = knowledge.functions[MINI + "f_mount_r"]
    assert (mount.procedure_name, mount.duration, mount.location) == ("mount-r", 40.0, MINI + "p1")


def test_unknown_names_raise_with_the_known_ones(mini_kb: soho.KnowledgeBase) -> None:
    with pytest.raises(KeyError, match="known: ann, bob"):
        mini_kb.knowledge().worker("carl")


def test_records_and_preferences_are_written_and_read_back(
    cache_dir: object,
) -> None:
    from tests.soho.conftest import DATA

    kb = soho.load(DATA / "mini_cell.ttl", cache_dir=cache_dir)  # type: ignore[arg-type]
    kb.reason()
    kb.add_performance_record(worker=MINI + "bob", function=MINI + "f_check", duration_s=10.0)
    kb.add_performance_record(worker=MINI + "bob", function=MINI + "f_check", duration_s=14.0)
    stats = kb.knowledge().worker(MINI + "bob").statistics_for(MINI + "f_check")
    assert stats is not None and (stats.count, stats.mean) == (2, 12.0)
    kb.set_preferences(MINI + "ann", soho.Preferences(handedness=Handedness.RIGHT, language="it"))
    ann = kb.knowledge().worker(MINI + "ann")
    assert (ann.preferences.handedness, ann.preferences.language) == (Handedness.RIGHT, "it")
    kb.set_expertise(MINI + "ann", Expertise.EXPERT)
    check = kb.knowledge().functions[MINI + "f_check"]
    assert {p.agent for p in check.performers} == {MINI + "ann", MINI + "bob"}
    with pytest.raises(soho.QueryError, match="no worker"):
        kb.add_performance_record(worker=MINI + "robot", function=MINI + "f_check", duration_s=1)
    with pytest.raises(soho.QueryError, match="finite"):
        kb.add_performance_record(
            worker=MINI + "bob", function=MINI + "f_check", duration_s=float("nan")
        )
