"""``create_app(settings)``: the FastAPI app. Its lifespan opens the database, applies the
migrations, loads the demo designs if asked, starts the machine's runner (simulation jobs,
derivative jobs and studies, :mod:`service.jobs.machine`; the studies on slots of their own), and
asks for the dispatcher lease (taking it recovers the jobs and studies of the previous dispatcher;
on SQLite it is this service's from the start); at exit it stops the runner (running jobs and
studies go back to the queue, a graceful stop), releases the lease and closes the engine."""

from __future__ import annotations

import functools
import logging
import threading
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

from fastapi import FastAPI
from fastapi.routing import APIRoute
from starlette.concurrency import run_in_threadpool

from auvsim_core import __version__, api
from service import migrations
from service.auth import Authenticator
from service.db import Database
from service.demo import load_demo_designs
from service.deps import Services
from service.documents import MAX_DEPTH, audit_stored, audit_unknown
from service.jobs import lease as leases
from service.jobs.cluster import Cluster
from service.jobs.feed import ChangeFeed
from service.jobs.kinds import derivatives, simulations
from service.jobs.kinds import studies as study_kind
from service.jobs.kinds import uncertainties as uncertainty_kind
from service.jobs.lease import Lease
from service.jobs.machine.kind import Pool
from service.jobs.machine.runner import Runner
from service.limits import BodyLimitMiddleware, NulPathMiddleware
from service.problems import install, problem_responses
from service.routes import (
    catalog,
    derivative_jobs,
    designs,
    gui,
    health,
    jobs,
    results,
    stateless,
    studies,
    uncertainties,
)
from service.settings import Settings

log = logging.getLogger("auvsim.service")
AUDIT_JOIN_S = 2.0  # a stop never waits longer for the audit (a deploy's grace period is short)

DESCRIPTION = """AUV hull design → hydrodynamic derivatives → 6-DOF maneuvering, over HTTP.

Errors are `application/problem+json` (RFC 9457). With API keys configured every route but
`/health` and this description (`/openapi.json`, `/docs`, `/redoc`: they hold no team's data)
needs `Authorization: Bearer <key>`; a team sees only its own designs and jobs."""


def operation_id(route: APIRoute) -> str:
    return route.name


def create_app(settings: Settings | None = None) -> FastAPI:
    """The app for ``settings`` (default: from the environment)."""
    settings = settings or Settings.from_env()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        services, lease = await run_in_threadpool(start, settings)
        app.state.services = services
        services.feed.start(getattr(app.state, "exiting", lambda: False))  # set by ``auvsim serve``
        try:
            yield
        finally:
            await services.feed.stop()
            await run_in_threadpool(services.runner.stop)  # first: running jobs queued again
            if services.audit is not None:  # its log lines on a quick stop, if it is nearly done
                await run_in_threadpool(services.audit.join, AUDIT_JOIN_S)
            await run_in_threadpool(lease.stop)
            if services.dask is not None:
                await run_in_threadpool(services.dask.close)
            services.db.dispose()

    app = FastAPI(
        title="AUVSIM",
        version=__version__,
        description=DESCRIPTION,
        lifespan=lifespan,
        generate_unique_id_function=operation_id,
    )
    app.add_middleware(BodyLimitMiddleware, limit=settings.max_body_bytes)
    app.add_middleware(NulPathMiddleware)
    install(app)  # last: its middleware is the outermost, around the body limit too
    for module in (health, catalog, designs, jobs, results, derivative_jobs, stateless, uncertainties):
        app.include_router(module.router)
    for router in studies.routers():
        app.include_router(router)
    gui.install(app)
    app.openapi = functools.partial(contract, app)  # type: ignore[method-assign]
    return app


def contract(app: FastAPI) -> dict[str, Any]:
    """FastAPI's OpenAPI document, with what the signatures cannot say: the scenario document's
    schemas and those the design's refers to (the core's, ``api.scenario_schemas`` and
    ``api.design_shared_schemas``), ``If-Match`` is required
    (the routes read it as optional so that their 428 can name the current ETag), and every
    operation may be answered 414 or 431 by the server's bounded request head
    (:mod:`service.http_limits`), before any route reads it."""
    if app.openapi_schema is None:
        doc = FastAPI.openapi(app)
        # the scenario document and its maneuvers, from the core's registries (JobCreate.scenario)
        doc["components"]["schemas"].update(api.scenario_schemas("#/components/schemas/DesignCreate"))
        doc["components"]["schemas"].update(api.design_shared_schemas())  # DesignCreate's sections
        for operation in (op for path in doc["paths"].values() for op in path.values()):
            for parameter in operation.get("parameters", []):
                if parameter["in"] == "header" and parameter["name"] == "if-match":
                    parameter["required"] = True
            for code, answer in problem_responses(414, 431).items():
                operation["responses"].setdefault(str(code), answer)
    return app.openapi_schema or {}


def start(settings: Settings) -> tuple[Services, Lease]:
    """Open and migrate the database, load demo designs, start the runner and the lease."""
    db = Database(settings.database_url, settings.busy_timeout_ms)
    revision = migrations.upgrade(db.engine)
    lease = leases.for_service(db, settings.lease_s, dispatches=settings.workers > 0)
    dask = Cluster(settings.dask_scheduler) if settings.dask_scheduler else None
    if dask is not None:
        log.info("simulations, studies and derivative jobs run on the dask cluster %s", dask.address)
    pools = (  # studies have slots of their own: a long sweep never keeps a simulation job waiting
        Pool("jobs", settings.workers),
        Pool("studies", settings.study_worker_count, rerun=True),
    )
    kinds = (simulations.KIND, derivatives.KIND, study_kind.KIND, uncertainty_kind.KIND)
    runner = Runner(db, pools, settings.max_attempts, lease, kinds, dask)
    if settings.load_demo:
        added = load_demo_designs(db)
        if added:
            log.info("loaded %d demo designs", added)
    audit = threading.Thread(target=audit_documents, args=(db, settings), name="auvsim-audit", daemon=True)
    audit.start()  # beside the service: it reads every stored design once (about 2 ms each)
    runner.start()
    lease.start()
    auth = Authenticator(db, open_local=settings.is_loopback)
    feed = ChangeFeed(db, settings.max_streams, settings.max_streams_per_team)
    services = Services(
        settings=settings,
        db=db,
        runner=runner,
        auth=auth,
        feed=feed,
        schema_revision=revision,
        dask=dask,
        audit=audit,
    )
    return services, lease


def audit_documents(db: Database, settings: Settings) -> None:
    """Log the stored designs and jobs that break today's document bounds, or hold keys the core
    does not read (stored before either was refused): they stay readable, read as before."""
    try:
        _audit_documents(db, settings)
    except Exception:  # a report only: the service runs on without it
        log.exception("the audit of the stored documents failed")


def _audit_documents(db: Database, settings: Settings) -> None:
    for kind, ids in audit_stored(db, settings.max_body_bytes).items():
        if ids:
            log.warning(
                "%d stored %s break the document bounds (%d levels, %d bytes) and stay readable: %s",
                len(ids),
                kind,
                MAX_DEPTH,
                settings.max_body_bytes,
                ", ".join(ids),
            )
    for kind, found in audit_unknown(db).items():
        if found:
            log.warning(
                "%d stored %s hold keys the core does not read (stored before they were refused) and read "
                "as before, those keys ignored: %s",
                len(found),
                kind,
                "; ".join(found),
            )
