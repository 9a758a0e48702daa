"""Opaque cursors for lists: the position after the last row of a page."""

from __future__ import annotations

import base64
from typing import Annotated

from fastapi import Query

from service.problems import Problem

MAX_PAGE = 200  # the largest page a list serves (`limit`)
DEFAULT_PAGE = 50

Limit = Annotated[int, Query(ge=1, le=MAX_PAGE, description=f"page size, 1 to {MAX_PAGE}")]
MAX_PK = 2**63 - 1  # the largest row id a database stores (SQLite, PostgreSQL bigint)
Cursor = Annotated[str | None, Query(max_length=64, description="next_cursor of the previous page")]


def encode(pk: int) -> str:
    return base64.urlsafe_b64encode(f"pk:{pk}".encode()).decode().rstrip("=")


def decode(cursor: str | None) -> int | None:
    """The row position in ``cursor``; 422 naming ``query.cursor`` when it is not one of ours."""
    if cursor is None:
        return None
    try:
        text = base64.urlsafe_b64decode(cursor + "=" * (-len(cursor) % 4)).decode()
        if text.startswith("pk:") and 0 <= (pk := int(text[3:])) <= MAX_PK:
            return pk
    except (ValueError, UnicodeDecodeError):
        pass
    raise Problem(
        422,
        "invalid-request",
        "Invalid request",
        "query.cursor: not a cursor of this list",
        field="query.cursor",
    )


__all__ = ["DEFAULT_PAGE", "Cursor", "Limit", "decode", "encode"]
