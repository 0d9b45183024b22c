"""Read the ontology files a knowledge base is built from, following imports offline.

Imports are resolved through Protégé catalogs and our bundled TBox only: an import that cannot be
found on disk becomes a warning that says how to map it, never a network access or a crash.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path
from typing import Any

from rdflib.namespace import OWL, RDF, RDFS

from soho.catalog import CATALOG_FILE_NAME, catalog_for
from soho.errors import InputError
from soho.formats import OntologyFormat, ParsedFile, load_into_world, read_ontology_file
from soho.model import Diagnostic, Severity
from soho.triples import graph_quads, write_triples

REPO_ONTOLOGIES = Path(__file__).resolve().parents[1] / "ontologies"
#: Our TBox: known without a catalog, so every file that imports it loads offline.
TBOX_IRI = "https://soho-cell.org/ontologies/soho"
TBOX_FILE = REPO_ONTOLOGIES / "soho.owl"

_SWRL = "http://www.w3.org/2003/11/swrl#"
_TBOX_TYPES = {
    OWL.Class,
    OWL.ObjectProperty,
    OWL.DatatypeProperty,
    OWL.AnnotationProperty,
    OWL.Ontology,
    OWL.Restriction,
    OWL.AllDisjointClasses,
    OWL.AllDifferent,
    OWL.AllDisjointProperties,
    OWL.TransitiveProperty,
    OWL.FunctionalProperty,
    OWL.InverseFunctionalProperty,
    OWL.SymmetricProperty,
    OWL.AsymmetricProperty,
    OWL.ReflexiveProperty,
    OWL.IrreflexiveProperty,
    RDFS.Datatype,
    RDFS.Class,
    RDF.Property,
    OWL.Axiom,
}


class SourceRole(StrEnum):
    """Why a file is part of the knowledge base."""

    GIVEN = "given"  # named by the user
    IMPORTED = "imported"  # reached through owl:imports
    TBOX = "tbox"  # our TBox, added for ABox-only loading
    ABOX_ONLY = "abox-only"  # a user file of which only the individuals were kept


@dataclass(frozen=True, slots=True)
class Source:
    """One file loaded into the knowledge base (its triples are the world graph `graph_iri`)."""

    path: Path
    format: OntologyFormat
    role: SourceRole
    ontology_iri: str | None
    imports: tuple[str, ...]
    sha256: str
    text: str

    @property
    def graph_iri(self) -> str:
        """Return the name of the graph that holds this file's triples in the world."""
        return self.path.resolve().as_uri()


@dataclass(frozen=True, slots=True)
class SourceSet:
    """The files of a knowledge base and what loading them revealed."""

    sources: tuple[Source, ...]
    diagnostics: tuple[Diagnostic, ...]
    abox_only: bool

    @property
    def content_key(self) -> str:
        """Return a hash of every loaded byte and of the loading mode (the reasoning cache key)."""
        digest = hashlib.sha256(b"abox-only" if self.abox_only else b"full")
        for source in sorted(self.sources, key=lambda s: s.sha256):
            digest.update(source.sha256.encode())
            digest.update(source.role.value.encode())
        return digest.hexdigest()

    @property
    def graph_iris(self) -> frozenset[str]:
        """Return the world graphs that hold the sources' triples."""
        return frozenset(s.graph_iri.rstrip("#/") for s in self.sources)


def _ontology_header(world: Any, graph_iri: str) -> tuple[str | None, tuple[str, ...]]:
    ontologies, imports = [], set()
    for s, p, o in graph_quads(world, graph_iri):
        if p == str(RDF.type) and o == str(OWL.Ontology) and not s.startswith("_:"):
            ontologies.append(s)
        elif p == str(OWL.imports) and isinstance(o, str):
            imports.add(o)
    return (sorted(ontologies)[0] if ontologies else None), tuple(sorted(imports))


def _normalise(iri: str) -> str:
    return iri.rstrip("#/")


def read_sources(
    paths: Sequence[Path], world: Any, *, catalog: Path | None = None, abox_only: bool = False
) -> SourceSet:
    """Load `paths` and what they import into `world`; `abox_only` keeps their individuals
    (read against our TBox, which is added)."""
    if not paths:
        raise InputError("no ontology file given", hint="name at least one .owl/.ttl file")
    diagnostics: list[Diagnostic] = []
    mapping: Mapping[str, Path] = catalog_for(paths, catalog)
    loaded: dict[Path, Source] = {}
    pending: list[tuple[Path, SourceRole]] = [(Path(p), SourceRole.GIVEN) for p in paths]
    if abox_only:
        pending.append((TBOX_FILE, SourceRole.TBOX))
    while pending:
        path, role = pending.pop(0)
        key = path.resolve()
        if key in loaded:
            continue
        parsed = read_ontology_file(path)
        graph_iri = key.as_uri()
        if abox_only and role is SourceRole.GIVEN:
            _load_abox_only(parsed, world, graph_iri, diagnostics)
            loaded[key] = Source(
                path, parsed.format, SourceRole.ABOX_ONLY, None, (), parsed.sha256, parsed.text
            )
            continue
        load_into_world(parsed, world, graph_iri)
        iri, imports = _ontology_header(world, graph_iri)
        loaded[key] = Source(path, parsed.format, role, iri, imports, parsed.sha256, parsed.text)
        for imported in imports:
            target = _resolve_import(imported, mapping)
            if target is not None:
                pending.append((target, SourceRole.IMPORTED))
    _report_unresolved_imports(tuple(loaded.values()), mapping, diagnostics)
    return SourceSet(tuple(loaded.values()), tuple(diagnostics), abox_only)


def _resolve_import(iri: str, mapping: Mapping[str, Path]) -> Path | None:
    target = mapping.get(_normalise(iri))
    if target is not None and target.is_file():
        return target
    if _normalise(iri) == TBOX_IRI and TBOX_FILE.is_file():
        return TBOX_FILE
    return None


def _report_unresolved_imports(
    sources: tuple[Source, ...], mapping: Mapping[str, Path], diagnostics: list[Diagnostic]
) -> None:
    declared = {_normalise(s.ontology_iri) for s in sources if s.ontology_iri}
    for source in sources:
        for imported in source.imports:
            if _normalise(imported) in declared:
                continue
            mapped = mapping.get(_normalise(imported))
            reason = (
                f"the catalog maps it to {mapped}, which does not exist"
                if mapped
                else "it is not in a catalog and cannot be fetched offline"
            )
            diagnostics.append(
                Diagnostic(
                    severity=Severity.WARNING,
                    code="import-unresolved",
                    message=f"owl:imports <{imported}> was skipped: {reason}",
                    hint=(
                        f"map it to a local copy in {CATALOG_FILE_NAME} beside the file "
                        f'(<uri name="{imported}" uri="local-copy.owl"/>) or pass --catalog; '
                        "terms the file uses from it stay undeclared"
                    ),
                    subject=imported,
                    file=str(source.path),
                    line=_line_of_import(source.text, imported),
                )
            )


def _line_of_import(text: str, iri: str) -> int | None:
    index = text.find(iri)
    return None if index < 0 else text.count("\n", 0, index) + 1


def _load_abox_only(
    parsed: ParsedFile, world: Any, graph_iri: str, diagnostics: list[Diagnostic]
) -> None:
    """Load only the file's individuals and their assertions (its TBox copy is replaced by ours)."""
    import owlready2

    scratch = owlready2.World()
    try:
        load_into_world(parsed, scratch, "urn:soho-cell:scratch")
        triples = list(graph_quads(scratch, "urn:soho-cell:scratch"))
    finally:
        scratch.close()
    rdf_type = str(RDF.type)
    schema_types = {str(t) for t in _TBOX_TYPES}
    typed = [(s, o) for s, p, o in triples if p == rdf_type and isinstance(o, str)]
    excluded = {s for s, o in typed if o in schema_types or o.startswith(_SWRL)}
    individuals = {s for s, _ in typed if not s.startswith("_:") and s not in excluded}
    kept = []
    dropped_blank = 0
    for s, p, o in triples:
        if s not in individuals:
            continue
        if isinstance(o, str) and o.startswith("_:"):
            dropped_blank += 1
            continue
        kept.append((s, p, o))
    write_triples(world, graph_iri, kept)
    if dropped_blank:
        diagnostics.append(
            Diagnostic(
                severity=Severity.WARNING,
                code="abox-anonymous-dropped",
                message=f"{dropped_blank} assertion(s) with anonymous class expressions were "
                "dropped in ABox-only mode",
                hint="assert named classes on individuals",
                file=str(parsed.path),
            )
        )
    diagnostics.append(
        Diagnostic(
            severity=Severity.INFO,
            code="abox-only",
            message=f"ABox-only: kept {len(individuals)} individuals and {len(kept)} assertions of "
            f"{parsed.path.name}; its own TBox was replaced by ours",
            file=str(parsed.path),
        )
    )
