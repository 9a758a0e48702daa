"""A design's bodies: the document a client sends (validated by the core, only outlined here)
and the stored design it gets back."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from auvsim_core import api
from auvsim_core.api import library

DESIGN_EXAMPLE: dict[str, Any] = library.load("designs", "fig5-myring")

NAME_PATTERN = "^[^\\u0000-\\u001f\\u007f-\\u009f\\u2028\\u2029]+$"  # no control characters


DESIGN_SCHEMA: dict[str, Any] = {
    "type": "object",
    "required": ["hull"],
    "properties": {
        "name": {
            "type": "string",
            "minLength": 1,
            "maxLength": 200,
            "pattern": NAME_PATTERN,
            "description": "one line of printable text, not blank (default 'unnamed')",
        },
        "hull": api.hull_schema(),
        **api.design_schemas(),
    },
    "additionalProperties": False,
    "examples": [DESIGN_EXAMPLE],
}
"""The design document's schema, from the core's registries and declarations: the hull families,
the sections' fields (``api.design_schemas``) and the ``hydro`` switches; closed where the core
refuses an unknown key."""


class DesignCreate(BaseModel):
    """The design document (docs/architecture.md), validated by the core: its schema is the core's
    (``DESIGN_SCHEMA``); a bad field is a 422 naming it."""

    model_config = ConfigDict(extra="allow", json_schema_extra=DESIGN_SCHEMA)


class DesignSummary(BaseModel):
    """A design in a list."""

    id: str
    name: str
    version: int = Field(description="grows by one at every change; the ETag is its quoted form")
    etag: str
    hull_family: str
    created_at: datetime
    updated_at: datetime


class DesignPublic(DesignSummary):
    """A stored design with its document."""

    document: dict[str, Any]


class DesignPage(BaseModel):
    items: list[DesignSummary]
    next_cursor: str | None = Field(description="pass as ?cursor= for the next page; null on the last")
