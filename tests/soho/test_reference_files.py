"""The SHAREWORK files load offline; the pilot's numbers come out right; ABox-only is consistent."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import pytest
import rdflib

import soho
from soho.model import AgentKind
from tests.conftest import reference_file
from tests.support_cli import run_soho

pytestmark = [pytest.mark.needs_reference, pytest.mark.needs_java]


OWL_CLASS = rdflib.OWL.Class


@pytest.mark.parametrize(
    ("name", "syntax", "min_classes"),
    [
        ("soho_core_v1.0.owl", "RDF/XML", 190),
        ("soho_core_v1.1.owl", "OWL/XML", 210),
        ("soho_cembre_v0.4.owl", "RDF/XML", 150),
        ("soho_cembre_v0.6.owl", "RDF/XML", 150),
    ],
)
def test_every_reference_file_loads_offline(
    name: str, syntax: str, min_classes: int, cache_dir: Path
) -> None:
    kb = soho.load(reference_file(f"soho/{name}"), cache_dir=cache_dir)
    kb.reason()
    (source,) = kb.sources.sources
    assert source.format.value == syntax
    graph = kb.rdflib_graph(include_inferred=False)
    named = {c for c in graph.subjects(rdflib.RDF.type, OWL_CLASS) if isinstance(c, rdflib.URIRef)}
    assert len(named) >= min_classes
    warnings = [d for d in kb.knowledge().diagnostics if d.code == "import-unresolved"]
    assert warnings and "DUL.owl" in warnings[0].message  # a warning, never a network access


def test_cembre_inspect_reports_3_goals_and_61_functions(cache_dir: Path) -> None:
    result = run_soho(
        "inspect", "--json", reference_file("soho/soho_cembre_v0.6.owl"), cache_dir=cache_dir
    )
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert sorted(g["name"] for g in data["goals"]) == ["goal_a1610", "goal_a1652", "goal_a1653"]
    kinds = Counter(p["kind"] for f in data["functions"] for p in f["performers"])
    assert len(data["functions"]) == 61 and kinds == {"human": 39, "robot": 22}
    assert all(len(f["performers"]) == 1 for f in data["functions"])
    agents = {a["name"]: (a["kind"], len(a["functions"])) for a in data["agents"]}
    assert agents == {"worker": ("human", 39), "ur10": ("robot", 22)}
    # the pilot's TBox entails the robot is Human: reported, and the asserted type wins
    assert any(d["code"] == "agent-kind-conflict" for d in data["diagnostics"])


def test_cembre_abox_only_against_our_tbox_is_consistent(cache_dir: Path) -> None:
    kb = soho.load(reference_file("soho/soho_cembre_v0.6.owl"), abox_only=True, cache_dir=cache_dir)
    kb.reason()
    knowledge = kb.knowledge()
    assert not any(d.code == "agent-kind-conflict" for d in knowledge.diagnostics)
    kinds = Counter(p.kind for f in knowledge.functions.values() for p in f.performers)
    assert len(knowledge.functions) == 61
    assert kinds == {AgentKind.HUMAN: 39, AgentKind.ROBOT: 22}
    assert len(knowledge.goals) == 3 and len(knowledge.norms) == 48
