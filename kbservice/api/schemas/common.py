"""Models shared by every route: the error body and references to ontology entities."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


class Public(BaseModel):
    """Base of every response model: frozen, unknown fields forbidden."""

    model_config = ConfigDict(frozen=True, extra="forbid")


class Input(BaseModel):
    """Base of every request model: unknown fields are an error, not silently dropped."""

    model_config = ConfigDict(frozen=True, extra="forbid")


class ErrorBody(Public):
    """What every 4xx and 5xx answer carries."""

    model_config = ConfigDict(frozen=True, extra="allow")

    error: str = Field(description="stable error code, e.g. `forbidden`, `unknown-goal`")
    detail: str = Field(description="what went wrong, naming the IRI, field or file")
    hint: str = Field(description="what to do about it")


class Ref(Public):
    """A reference to an ontology entity: its id (local name), full IRI and readable name."""

    id: str = Field(description="the IRI's local name; usable in paths")
    iri: str
    name: str
