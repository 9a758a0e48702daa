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


def _parameter(p: dict[str, Any]) -> dict[str, Any]:
    """A hull family's parameter (GET /catalog/hull-families) as a JSON Schema."""
    bound = "exclusiveMinimum" if p["exclusive_minimum"] else "minimum"
    unit = {"x-unit": p["unit"]} if p["unit"] != "-" else {}
    return {"type": "number", bound: p["minimum"], "maximum": p["maximum"], "default": p["default"],
            "description": f"{p['description']} [{p['unit']}]", **unit}  # fmt: skip


def _length(description: str) -> dict[str, Any]:
    return {"type": "number", "exclusiveMinimum": 0.0, "x-unit": "m", "description": description}


def _hull() -> dict[str, Any]:
    """``hull``: its family and each family's own parameters, from the core's family registry."""
    families: list[dict[str, Any]] = api.hull_families()
    own = {
        f["name"]: {
            "type": "object",
            "properties": {p["name"]: _parameter(p) for p in f["parameters"]},
            "additionalProperties": False,
            "description": f"{f['title']}; {'; '.join(f['constraints'])}",
        }
        for f in families
        if f["parameters"]
    }
    fewest = max(f["table_min_points"] for f in families if f["table_min_points"] is not None)  # the reader's
    offsets = {"type": "array", "items": {"type": "number"}, "minItems": fewest}
    return {
        "type": "object",
        "required": ["family"],
        "properties": {
            "family": {"type": "string", "enum": [f["name"] for f in families]},
            "length_m": _length("hull length L [m]"),
            "diameter_m": _length("diameter D [m]"),
            **own,
            "offsets": {"type": "object", "properties": {"x_m": offsets, "r_m": offsets},
                        "additionalProperties": False,
                        "description": "the user's table: x [m] increasing, r [m] >= 0"},
        },
        "additionalProperties": False,
        "description": "the hull family and its parameters (GET /catalog/hull-families)",
    }  # fmt: skip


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
        "hull": _hull(),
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
