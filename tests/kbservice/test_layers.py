"""Nothing below the HTTP layer imports FastAPI or Starlette (the template's rule)."""

from __future__ import annotations

import sys
from pathlib import Path

import grimp

REPO = Path(__file__).resolve().parents[2]
BELOW_HTTP = ("kbservice.auth", "kbservice.store", "kbservice.cell", "kbservice.service")


def test_only_kbservice_api_imports_the_web_framework() -> None:
    sys.path.insert(0, str(REPO))
    try:
        graph = grimp.build_graph("kbservice", include_external_packages=True, cache_dir=None)
    finally:
        sys.path.remove(str(REPO))
    offending = []
    for package in BELOW_HTTP:
        modules = (
            graph.find_descendants(package) | {package}
            if graph.find_children(package)
            else {package}
        )
        for module in modules:
            for imported in graph.find_modules_directly_imported_by(module):
                if imported.split(".")[0] in {"fastapi", "starlette", "uvicorn"}:
                    offending.append((module, imported))
    assert offending == []
