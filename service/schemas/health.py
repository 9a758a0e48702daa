"""The service's own state: ``/health`` and ``/version``."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel


class Health(BaseModel):
    status: Literal["ok"]
    database: str
    workers: int
    busy_workers: int


class Version(BaseModel):
    name: str
    version: str
    python: str
    numpy: str
    database: str
    schema_revision: str
    auth: Literal["local", "api-keys"]
