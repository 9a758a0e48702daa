"""``/jobs``: simulation jobs — submit (idempotent), list, read, cancel, follow (server-sent events)."""

from __future__ import annotations

import hashlib
import json
from collections.abc import AsyncIterator
from datetime import datetime
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Header, Response
from fastapi.sse import EventSourceResponse, ServerSentEvent
from sqlmodel import Session, col, select
from starlette.concurrency import run_in_threadpool

from auvsim_core import api
from auvsim_core.api import DesignError
from service.auth import TeamRef
from service.deps import Services, ServicesDep, TeamDep
from service.documents import check_document, check_name, check_size
from service.jobs import queue
from service.jobs.feed import Subscription
from service.limits import StrictJSONRoute, add_within_team_bound
from service.models import Design, Job, JobStatus, Study, as_utc, utcnow
from service.pagination import DEFAULT_PAGE, Cursor, Limit, decode, encode
from service.problems import Problem, design_problem, links, not_found, problem_responses
from service.schemas import (
    JobCreate,
    JobLinks,
    JobPage,
    JobPublic,
    JobStatusName,
    JobSummary,
    ProblemDocument,
)

router = APIRouter(
    prefix="/jobs",
    tags=["jobs"],
    route_class=StrictJSONRoute,
    responses=problem_responses(401, 404, 422, 507),
)
IdempotencyKey = Annotated[
    str | None,
    Header(max_length=200, description="same key and same body: the same job; same key, other body: 422"),
]
RETRY_MS = 2000  # the client's reconnection delay after a dropped stream


def find_job(session: Session, team: TeamRef, job_id: str) -> Job:
    """The team's job ``job_id``; 404 for a missing one and for another team's alike."""
    row = session.exec(select(Job).where(Job.id == job_id, Job.team_pk == team.pk)).first()
    if row is None:
        raise not_found("job", job_id)
    return row


def _seconds(start: datetime | None, end: datetime | None) -> float | None:
    if start is None or end is None:
        return None
    return round((end - start).total_seconds(), 3)


def run_fields(row: Job | Study, instance: str) -> dict[str, Any]:
    """The members a job's and a study's summary share: its times (UTC), how long it queued and ran
    (so far, while running), its attempts and cancel flag, and its stored problem (``instance``: its URL)."""
    created, started, finished = as_utc(row.created_at), as_utc(row.started_at), as_utc(row.finished_at)
    assert created is not None
    running_until = finished or (utcnow() if row.status == JobStatus.running.value else None)
    error = ProblemDocument(**{"instance": instance, **json.loads(row.error)}) if row.error else None
    return {
        "created_at": created,
        "started_at": started,
        "finished_at": finished,
        "queued_s": _seconds(created, started),
        "run_s": _seconds(started, running_until),
        "attempts": row.attempts,
        "cancel_requested": row.cancel_requested,
        "error": error,
    }


def summary(row: Job) -> JobSummary:
    return JobSummary(
        id=row.id,
        status=row.status,  # type: ignore[arg-type]
        progress=row.progress,
        maneuver=row.maneuver,
        n_steps=row.n_steps,
        design_id=row.design_id,
        design_version=row.design_version,
        **run_fields(row, f"/jobs/{row.id}"),
    )


def public(row: Job) -> JobPublic:
    base = f"/jobs/{row.id}"
    done = row.status == JobStatus.succeeded.value
    links = JobLinks(
        self=base,
        scenario=f"{base}/scenario",
        events=f"{base}/events",
        trajectory=f"{base}/trajectory?format=txt" if done else None,
        metrics=f"{base}/metrics" if done else None,
        plot_data=f"{base}/plot-data" if done else None,
    )
    return JobPublic(**summary(row).model_dump(exclude_unset=True), links=links)


def resolve(services: Services, team: TeamRef, body: JobCreate) -> tuple[dict[str, Any], Design | None, int]:
    """The scenario to run (design inline), the stored design it uses, and its number of steps."""
    doc = dict(body.scenario)
    design: Design | None = None
    if body.design_id is not None:
        if "design" in doc:
            raise Problem(
                422,
                "invalid-field",
                "Invalid field",
                "scenario.design: give the design inline or by design_id, not both",
                field="scenario.design",
            )
        with services.db.read() as session:
            design = session.exec(
                select(Design).where(Design.id == body.design_id, Design.team_pk == team.pk)
            ).first()
        if design is None:
            raise Problem(
                422,
                "invalid-field",
                "Invalid field",
                f"design_id: no design with id {body.design_id!r}",
                field="design_id",
            )
        doc["design"] = json.loads(design.document)
    try:
        scenario = api.parse_scenario(doc)
    except DesignError as exc:
        raise design_problem(exc, "scenario.") from exc
    check_name(scenario.design.name, "scenario.design.name")
    doc["design"] = scenario.design.document  # a shipped design's name becomes its document,
    doc.pop("design_patch", None)  # with its design_patch applied
    check_document(doc, ("scenario",))  # as composed, with the design inline
    limit = services.settings.max_steps_per_job
    if scenario.n_steps > limit:
        raise Problem(
            422,
            "too-many-steps",
            "Too many steps",
            f"scenario: {scenario.n_steps} integration steps (duration / dt) exceed the limit of "
            f"{limit} steps per job (AUVSIM_MAX_STEPS_PER_JOB)",
            field="scenario",
            limit=limit,
        )
    return doc, design, scenario.n_steps


def _replay(services: Services, team: TeamRef, key: str, request_hash: str) -> Job | None:
    with services.db.read() as session:
        row = session.exec(select(Job).where(Job.team_pk == team.pk, Job.idempotency_key == key)).first()
    if row is not None and row.request_hash != request_hash:
        raise Problem(
            422,
            "idempotency-key-reused",
            "Idempotency-Key reused",
            f"Idempotency-Key {key!r} was used for job {row.id} with a different body",
            field="header.idempotency-key",
        )
    return row


@router.post(
    "",
    status_code=202,
    response_model=JobPublic,
    response_model_exclude_unset=True,
    responses={
        **problem_responses(400, 413, 429),
        **links(
            202,
            "job_id",
            "get_job",
            "get_job_scenario",
            "cancel_job",
            "stream_job_events",
            "get_job_trajectory",
            "get_job_metrics",
            "get_job_plot_data",
        ),
    },
)
def create_job(
    body: JobCreate,
    services: ServicesDep,
    team: TeamDep,
    response: Response,
    idempotency_key: IdempotencyKey = None,
) -> JobPublic:
    """Queue a simulation; 202 with its Location. Poll it, or follow ``/jobs/{id}/events``."""
    request_hash = hashlib.sha256(json.dumps(body.model_dump(), sort_keys=True).encode()).hexdigest()
    row = _replay(services, team, idempotency_key, request_hash) if idempotency_key else None
    if row is None:
        doc, design, n_steps = resolve(services, team, body)
        scenario = json.dumps(doc, allow_nan=False, separators=(",", ":"))
        check_size(scenario, "scenario", services.settings.max_body_bytes)
        row = Job(
            team_pk=team.pk,
            maneuver=str(doc["maneuver"].get("type", "")),
            n_steps=n_steps,
            scenario=scenario,
            design_id=design.id if design else None,
            design_version=design.version if design else None,
            idempotency_key=idempotency_key,
            request_hash=request_hash,
        )
        assert team.pk is not None
        replayed = add_within_team_bound(
            services.db,
            services.settings.max_jobs_per_team,
            team.pk,
            row,
            lambda: _replay(services, team, idempotency_key or "", request_hash),
        )
        if replayed is not None:
            row = replayed
        else:
            services.runner.wake()
    else:
        response.headers["Idempotent-Replayed"] = "true"
    response.headers["Location"] = f"/jobs/{row.id}"
    return public(row)


@router.get("", response_model=JobPage, response_model_exclude_unset=True)
def list_jobs(
    services: ServicesDep,
    team: TeamDep,
    status: JobStatusName | None = None,
    limit: Limit = DEFAULT_PAGE,
    cursor: Cursor = None,
) -> JobPage:
    """The team's jobs, newest first, optionally of one status."""
    before = decode(cursor)
    query = select(Job).where(Job.team_pk == team.pk)
    if status is not None:
        query = query.where(Job.status == status)
    if before is not None:
        query = query.where(col(Job.pk) < before)
    with services.db.read() as session:
        rows = session.exec(query.order_by(col(Job.pk).desc()).limit(limit + 1)).all()
    page = rows[:limit]
    more = len(rows) > limit
    return JobPage(items=[summary(r) for r in page], next_cursor=encode(page[-1].pk or 0) if more else None)


@router.get("/{job_id}", response_model=JobPublic, response_model_exclude_unset=True)
def get_job(job_id: str, services: ServicesDep, team: TeamDep) -> JobPublic:
    """Status, progress (0–1), timings, the error of a failed job, links to the results."""
    with services.db.read() as session:
        return public(find_job(session, team, job_id))


@router.get("/{job_id}/scenario", response_model=dict[str, Any])
def get_job_scenario(job_id: str, services: ServicesDep, team: TeamDep) -> Response:
    """The scenario document as it is run, its design inline (a stored design at its version then)."""
    with services.db.read() as session:
        return Response(find_job(session, team, job_id).scenario, media_type="application/json")


@router.post(
    "/{job_id}/cancel",
    status_code=202,
    response_model=JobPublic,
    response_model_exclude_unset=True,
    responses=problem_responses(409),
)
def cancel_job(job_id: str, services: ServicesDep, team: TeamDep) -> JobPublic:
    """Cancel: a queued job at once, a running one within a moment (follow its status)."""
    for _ in range(3):  # the job may change state between the read and the write
        with services.db.read() as session:
            row = find_job(session, team, job_id)
        if JobStatus(row.status).is_final:
            raise Problem(
                409,
                "job-finished",
                "Conflict",
                f"job {job_id} has already ended ({row.status})",
                status_now=row.status,
            )
        assert row.pk is not None
        if queue.cancel_queued(services.db, row.pk) or queue.flag_cancel_running(services.db, row.pk):
            services.runner.cancel(row.id)
            break
    with services.db.read() as session:
        return public(find_job(session, team, job_id))


def _event(row: Job, retry_ms: int | None = None) -> ServerSentEvent:
    kind = "end" if JobStatus(row.status).is_final else "progress"
    data = summary(row).model_dump_json(exclude_unset=True)
    return ServerSentEvent(raw_data=data, event=kind, id=f"{row.status}-{row.progress:.4f}", retry=retry_ms)


async def event_slot(
    job_id: str, services: ServicesDep, team: TeamDep
) -> AsyncIterator[tuple[Job, Subscription]]:
    """The job as it is now (404) and a place in the change feed (429 / 503), held until the
    stream ends."""

    def load() -> Job:
        with services.db.read() as session:
            return find_job(session, team, job_id)

    first = await run_in_threadpool(load)
    subscription = services.feed.subscribe(first)
    try:
        yield first, subscription
    finally:
        services.feed.unsubscribe(subscription)


@router.get(
    "/{job_id}/events",
    response_class=EventSourceResponse,
    responses={
        200: {"description": "progress events, then an end event"},
        **problem_responses(429, 503),
    },
)
async def stream_job_events(
    slot: Annotated[tuple[Job, Subscription], Depends(event_slot)],
) -> AsyncIterator[ServerSentEvent]:
    """Server-sent events: ``progress`` at each change of status or progress, then one ``end``."""
    row, subscription = slot
    yield _event(row, retry_ms=RETRY_MS)
    while not JobStatus(row.status).is_final:
        update = await subscription.updates.get()
        if update is None:  # the service is stopping
            return
        row = update
        yield _event(row)
