"""``/health`` (no key needed: for load balancers and container health checks) and ``/version``."""

from __future__ import annotations

import platform

import numpy
from fastapi import APIRouter
from sqlmodel import select

from auvsim_core import __version__
from service.auth import has_active_keys
from service.deps import ServicesDep, TeamDep
from service.schemas.health import Health, Version

router = APIRouter(tags=["service"])


@router.get("/health")
def get_health(services: ServicesDep) -> Health:
    """The service and its database answer; worker processes and how many run a job now."""
    with services.db.read() as session:
        session.exec(select(1)).one()
    return Health(
        status="ok",
        database=services.db.backend,
        workers=services.runner.workers,
        busy_workers=services.runner.busy,
    )


@router.get("/version")
def get_version(services: ServicesDep, team: TeamDep) -> Version:
    """Versions of the service, its runtime and its database schema."""
    with services.db.read() as session:
        keys = has_active_keys(session)
    return Version(
        name="auvsim",
        version=__version__,
        python=platform.python_version(),
        numpy=numpy.__version__,
        database=services.db.backend,
        schema_revision=services.schema_revision,
        auth="api-keys" if keys or not services.settings.is_loopback else "local",
    )
