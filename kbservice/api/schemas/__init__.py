"""Pydantic models of the HTTP API (requests: `…Create`/`…Update`; responses: `…Public`)."""
