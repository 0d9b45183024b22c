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

import rdflib
from rdflib.namespace import OWL, RDF, RDFS

from soho.catalog import CATALOG_FILE_NAME, catalog_for
from soho.errors import InputError
from soho.formats import OntologyFormat, ParsedFile, read_ontology_file
from soho.model import Diagnostic, Severity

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
    """One file loaded into the knowledge base."""

    path: Path
    format: OntologyFormat
    role: SourceRole
    ontology_iri: str | None
    imports: tuple[str, ...]
    sha256: str
    graph: rdflib.Graph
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


def _ontology_header(graph: rdflib.Graph) -> tuple[str | None, tuple[str, ...]]:
    ontologies = [s for s in graph.subjects(RDF.type, OWL.Ontology) if isinstance(s, rdflib.URIRef)]
    iri = str(ontologies[0]) if ontologies else None
    imports = tuple(sorted({str(o) for s in ontologies for o in graph.objects(s, OWL.imports)}))
    return iri, imports


def _normalise(iri: str) -> str:
    return iri.rstrip("#/")


def read_sources(
    paths: Sequence[Path], *, catalog: Path | None = None, abox_only: bool = False
) -> SourceSet:
    """Read `paths` and what they import; `abox_only` keeps their individuals, plus our TBox."""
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
        if abox_only and role is SourceRole.GIVEN:
            source = _abox_only_source(parsed, diagnostics)
        else:
            iri, imports = _ontology_header(parsed.graph)
            source = _source(parsed, role, iri, imports)
        loaded[key] = source
        if source.role is SourceRole.ABOX_ONLY:
            continue
        for imported in source.imports:
            target = _resolve_import(imported, mapping)
            if target is not None:
                pending.append((target, SourceRole.IMPORTED))
    _report_unresolved_imports(tuple(loaded.values()), mapping, diagnostics)
    return SourceSet(tuple(loaded.values()), tuple(diagnostics), abox_only)


def _source(
    parsed: ParsedFile, role: SourceRole, iri: str | None, imports: tuple[str, ...]
) -> Source:
    digest = hashlib.sha256(parsed.text.encode("utf-8")).hexdigest()
    return Source(parsed.path, parsed.format, role, iri, imports, digest, parsed.graph, parsed.text)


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


def _abox_only_source(parsed: ParsedFile, diagnostics: list[Diagnostic]) -> Source:
    """Keep only the file's individuals and their assertions (its TBox copy is replaced by ours)."""
    graph = parsed.graph
    schema_subjects = {s for t in _TBOX_TYPES for s in graph.subjects(RDF.type, t)}
    swrl = {s for s, _, o in graph.triples((None, RDF.type, None)) if str(o).startswith(_SWRL)}
    individuals = {
        s
        for s, _, o in graph.triples((None, RDF.type, None))
        if isinstance(s, rdflib.URIRef)
        and s not in schema_subjects
        and s not in swrl
        and not str(o).startswith(_SWRL)
    }
    kept = rdflib.Graph()
    dropped_blank = 0
    for s, p, o in graph:
        if s not in individuals:
            continue
        if isinstance(o, rdflib.BNode):
            dropped_blank += 1
            continue
        kept.add((s, p, o))
    if dropped_blank:
        diagnostics.append(
            Diagnostic(
                severity=Severity.WARNING,
                code="abox-anonymous-dropped",
                message=f"{dropped_blank} assertion(s) with anonymous class expressions were "
                "dropped "
                "in ABox-only mode",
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
    digest = hashlib.sha256(parsed.text.encode("utf-8")).hexdigest()
    return Source(
        parsed.path, parsed.format, SourceRole.ABOX_ONLY, None, (), digest, kept, parsed.text
    )
