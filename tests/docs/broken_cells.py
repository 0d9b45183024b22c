"""The broken copies of the case study that the integrator guide's §5 shows, built the same way.

Each is `ontologies/lus_cell.owl` with one defect, made by one textual edit (what a hand edit in
an editor or a slip in Protégé produces).
"""

from __future__ import annotations

from pathlib import Path

from tests.conftest import ONTOLOGIES

L = "https://soho-cell.org/ontologies/lus_cell#"
S = "http://pst.istc.cnr.it/ontologies/2019/01/soho#"


def _replace_once(text: str, old: str, new: str) -> str:
    assert old in text, f"the case study changed: {old[:80]!r} not found"
    return text.replace(old, new, 1)


def malformed(source: str) -> str:
    """A closing tag mistyped by hand."""
    return _replace_once(
        source,
        "<soho:hasProcedureName>unscrew-p1-0218-human</soho:hasProcedureName>",
        "<soho:hasProcedureName>unscrew-p1-0218-human</soho:hasProcedureNam>",
    )


def typo_term(source: str) -> str:
    """`DisjunctiveComplextask` for `DisjunctiveComplexTask` on unscrew_0218_p1."""
    return _replace_once(
        source,
        f'<rdf:type rdf:resource="{S}DisjunctiveComplexTask"/>\n'
        f'        <DUL:hasConstituent rdf:resource="{L}unscrew_0218_p1_worker"/>',
        f'<rdf:type rdf:resource="{S}DisjunctiveComplextask"/>\n'
        f'        <DUL:hasConstituent rdf:resource="{L}unscrew_0218_p1_worker"/>',
    )


def missing_capability(source: str) -> str:
    """f_unscrew_0218_p1_human requires a capability no agent has."""
    tail = (
        f'\n        <soho:requiresLocation rdf:resource="{L}position_p1"/>\n'
        '        <soho:hasDuration rdf:datatype="http://www.w3.org/2001/XMLSchema#decimal">'
        "20.0</soho:hasDuration>"
    )
    return _replace_once(
        source,
        f'<soho:requiresCapability rdf:resource="{L}cap_screwdriving"/>{tail}',
        f'<soho:requiresCapability rdf:resource="{L}cap_torque_wrench"/>{tail}',
    )


def precedence_cycle(source: str) -> str:
    """A second norm, unscrew before place, on process_0218_p1 (which has place before unscrew)."""
    attach = f'<DUL:isDescribedBy rdf:resource="{L}prec_0218_p1_place_unscrew"/>'
    text = _replace_once(
        source,
        attach,
        f'{attach}\n        <DUL:isDescribedBy rdf:resource="{L}prec_0218_p1_unscrew_place"/>',
    )
    norm = (
        f'    <owl:NamedIndividual rdf:about="{L}prec_0218_p1_unscrew_place">\n'
        f'        <rdf:type rdf:resource="{S}PrecedenceConstraint"/>\n'
        f'        <soho:isFirstTask rdf:resource="{L}unscrew_0218_p1"/>\n'
        f'        <soho:isSecondTask rdf:resource="{L}place_0218_p1"/>\n'
        "    </owl:NamedIndividual>\n\n"
    )
    return _replace_once(text, "</rdf:RDF>", norm + "</rdf:RDF>")


def two_levels(source: str) -> str:
    """Anna given a second expertise level."""
    start = source.index(f'<owl:NamedIndividual rdf:about="{L}worker_anna">')
    end = source.index("</owl:NamedIndividual>", start)
    extra = f'    <soho:hasExpertiseLevel rdf:resource="{S}expert"/>\n    '
    return source[:end] + extra + source[end:]


def missing_import(source: str) -> str:
    """An import of a plant ontology that no catalog maps."""
    tbox = '<owl:imports rdf:resource="https://soho-cell.org/ontologies/soho"/>'
    return _replace_once(
        source,
        tbox,
        f'{tbox}\n        <owl:imports rdf:resource="https://plant.example.com/ontologies/tools"/>',
    )


BROKEN = {
    "malformed.owl": malformed,
    "typo_term.owl": typo_term,
    "missing_capability.owl": missing_capability,
    "precedence_cycle.owl": precedence_cycle,
    "two_levels.owl": two_levels,
    "missing_import.owl": missing_import,
}


def write_broken_cells(folder: Path) -> None:
    """Write every broken copy of the case study into `folder`."""
    source = (ONTOLOGIES / "lus_cell.owl").read_text(encoding="utf-8")
    for name, make in BROKEN.items():
        (folder / name).write_text(make(source), encoding="utf-8")
