"""Imports are resolved offline through catalogs; what cannot be resolved is a warning."""

from __future__ import annotations

from pathlib import Path

import owlready2

from soho.sources import SourceRole, SourceSet
from soho.sources import read_sources as _read_sources


def read_sources(paths: list[Path]) -> SourceSet:
    world = owlready2.World()
    try:
        return _read_sources(paths, world)
    finally:
        world.close()


BASE = """@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix ex: <http://example.org/> .
<http://example.org/{name}> a owl:Ontology {imports} .
ex:{name}_thing a owl:Class .
"""


def _write(folder: Path, name: str, imports: str = "") -> Path:
    path = folder / f"{name}.ttl"
    path.write_text(BASE.format(name=name, imports=imports), encoding="utf-8")
    return path


def test_catalog_resolves_imports(tmp_path: Path) -> None:
    _write(tmp_path, "base")
    top = _write(tmp_path, "top", "; owl:imports <http://example.org/base>")
    (tmp_path / "catalog-v001.xml").write_text(
        '<?xml version="1.0"?><catalog prefer="public" '
        'xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">'
        '<uri name="http://example.org/base" uri="base.ttl"/></catalog>',
        encoding="utf-8",
    )
    sources = read_sources([top])
    assert [s.role for s in sources.sources] == [SourceRole.GIVEN, SourceRole.IMPORTED]
    assert not [d for d in sources.diagnostics if d.code == "import-unresolved"]


def test_unresolvable_import_is_a_warning_with_the_fix(tmp_path: Path) -> None:
    top = _write(tmp_path, "top", "; owl:imports <http://www.loa.istc.cnr.it/ontologies/DUL.owl>")
    sources = read_sources([top])
    (warning,) = [d for d in sources.diagnostics if d.code == "import-unresolved"]
    assert "DUL.owl" in warning.message
    assert "catalog-v001.xml" in warning.hint
    assert warning.line == 3


def test_content_key_changes_with_content_and_mode(tmp_path: Path) -> None:
    path = _write(tmp_path, "one")
    first = read_sources([path]).content_key
    assert read_sources([path]).content_key == first
    path.write_text(path.read_text() + "ex:more a owl:Class .\n", encoding="utf-8")
    assert read_sources([path]).content_key != first
