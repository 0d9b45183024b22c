"""`load()`: the entry point that turns ontology files into a KnowledgeBase."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from soho.knowledge_base import KnowledgeBase
from soho.reasoning.cache import ReasoningCache


def load(
    paths: Sequence[Path | str] | Path | str,
    *,
    catalog: Path | str | None = None,
    store: Path | str | None = None,
    abox_only: bool = False,
    cache_dir: Path | str | None = None,
) -> KnowledgeBase:
    """Load ontology files (any supported syntax, imports resolved offline) into a KnowledgeBase.

    `store` keeps the world in an SQLite file (the cell service's durable knowledge base);
    `abox_only` keeps only the individuals of the given files and reads them against our TBox,
    for pilot files whose embedded TBox copies contradict each other; `cache_dir` is where DL
    reasoning results are cached by content hash (default: ~/.cache/soho-cell).
    """
    if isinstance(paths, (str, Path)):
        paths = [paths]
    return KnowledgeBase.create(
        [Path(p) for p in paths],
        catalog=None if catalog is None else Path(catalog),
        abox_only=abox_only,
        store=None if store is None else Path(store),
        cache=ReasoningCache(None if cache_dir is None else Path(cache_dir)),
    )
