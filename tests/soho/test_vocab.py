"""The generated vocabulary module matches our TBox, and it is closed."""

from __future__ import annotations

import pytest

from soho import vocabulary_gen
from soho.vocab import DUL, SOHO


def test_committed_vocabulary_matches_the_tbox(tmp_path: object) -> None:
    assert vocabulary_gen.main(["--check"]) == 0, "run: python -m soho.vocabulary_gen"


def test_a_mistyped_term_is_an_error() -> None:
    assert SOHO.ProductionGoal.endswith("#ProductionGoal")
    assert DUL.hasConstituent == "http://www.loa-cnr.it/ontologies/DUL.owl#hasConstituent"
    with pytest.raises(AttributeError):
        _ = SOHO.ProductionGoall  # type: ignore[attr-defined]
