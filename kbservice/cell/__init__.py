"""The running cell: its knowledge base, its production sessions and their wiring."""

from kbservice.cell.knowledge import CellKnowledgeBase, LoadState, ServedOntology, UploadOutcome

__all__ = ["CellKnowledgeBase", "LoadState", "ServedOntology", "UploadOutcome"]
