"""Protégé import catalogs (`catalog-v001.xml`): map ontology IRIs to local files."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from xml.etree import ElementTree

from soho.errors import InputError

CATALOG_FILE_NAME = "catalog-v001.xml"
_OASIS = "{urn:oasis:names:tc:entity:xmlns:xml:catalog}"


def read_catalog(path: Path) -> dict[str, Path]:
    """Return the IRI → file mapping of a catalog; relative `uri`s resolve against its folder."""
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as error:
        line, column = error.position
        raise InputError(
            f"the import catalog is not well-formed XML ({error})",
            path=path,
            line=line,
            column=column + 1,
            hint="fix the XML, or delete the catalog and let Protégé recreate it",
        ) from error
    except OSError as error:
        raise InputError(f"cannot read the import catalog: {error.strerror}", path=path) from error
    mapping: dict[str, Path] = {}
    for element in root.iter():
        if element.tag in (f"{_OASIS}uri", "uri"):
            name, uri = element.get("name"), element.get("uri")
            if name and uri:
                target = Path(uri.removeprefix("file://"))
                mapping[name.rstrip("#/")] = (
                    target if target.is_absolute() else (path.parent / target).resolve()
                )
    return mapping


def catalog_for(files: Iterable[Path], explicit: Path | None) -> Mapping[str, Path]:
    """Return the merged catalog: the explicit one first, then each file's folder catalog."""
    merged: dict[str, Path] = {}
    folders = []
    for file in files:
        folder = file.resolve().parent
        if folder not in folders:
            folders.append(folder)
    candidates = ([explicit] if explicit else []) + [f / CATALOG_FILE_NAME for f in folders]
    for candidate in candidates:
        if candidate.is_file():
            for iri, target in read_catalog(candidate).items():
                merged.setdefault(iri, target)
    return merged
