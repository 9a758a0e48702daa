"""Uncertainty studies: ``POST /uncertainties`` (202), read, list, cancel, follow (events).

A submission is parsed by the core (a 422 naming the field for a negative σ, a correlation matrix
that is not positive semi-definite, a derivative the design does not override), bounded (samples
over ``AUVSIM_UNCERTAINTY_MAX_SAMPLES``, steps per run over ``AUVSIM_MAX_STEPS_PER_JOB``: 422),
normalised (its designs and scenario inline) and queued once (``Idempotency-Key``) within the
team's bound; the machine runs it (:mod:`service.jobs.kinds.uncertainties`).
"""

from __future__ import annotations

import json
from collections.abc import AsyncIterator
from functools import partial
from typing import Annotated, get_args

from fastapi import APIRouter, Depends, Header, Response
from fastapi.sse import EventSourceResponse, ServerSentEvent
from sqlmodel import select

from auvsim_core import api
from service.deps import ServicesDep, TeamDep
from service.documents import check_document, check_size
from service.jobs.feed import Subscription
from service.jobs.kinds import uncertainties as queue
from service.limits import StrictJSONRoute
from service.models import JobStatus, Uncertainty, as_utc
from service.pagination import DEFAULT_PAGE, Cursor, Limit
from service.problems import ProblemDocument, design_problem, invalid_field, not_found, problem_responses
from service.routes.runs import cancel as cancel_run
from service.routes.runs import follow, newest_first, queue_once, subscribed
from service.schemas.jobs import JobStatusName
from service.schemas.uncertainties import (
    UncertaintyCreate,
    UncertaintyLimits,
    UncertaintyLinks,
    UncertaintyPage,
    UncertaintyPublic,
    UncertaintySummary,
)

PATH = "/uncertainties"
router = APIRouter(
    prefix=PATH,
    tags=["uncertainties"],
    route_class=StrictJSONRoute,
    responses=problem_responses(401, 404, 422, 507),
)
IdempotencyKey = Annotated[
    str | None,
    Header(max_length=200, description="same key and same body: the same study; same key, other body: 422"),
]


def _summary_fields(row: Uncertainty) -> dict[str, object]:
    created = as_utc(row.created_at)
    assert created is not None
    error = (
        ProblemDocument(**{"instance": f"{PATH}/{row.id}", **json.loads(row.error)}) if row.error else None
    )
    return {
        "id": row.id,
        "name": row.name,
        "status": row.status,
        "progress": row.progress,
        "n_samples": row.n_samples,
        "n_done": row.n_done,
        "n_failed": row.n_failed,
        "created_at": created,
        "started_at": as_utc(row.started_at),
        "finished_at": as_utc(row.finished_at),
        "attempts": row.attempts,
        "cancel_requested": row.cancel_requested,
        "error": error,
    }


def summary(row: Uncertainty) -> UncertaintySummary:
    """A row as it is listed."""
    return UncertaintySummary(**_summary_fields(row))  # type: ignore[arg-type]


def public(row: Uncertainty) -> UncertaintyPublic:
    """A row with its links and result."""
    base = f"{PATH}/{row.id}"
    return UncertaintyPublic(
        **_summary_fields(row),  # type: ignore[arg-type]
        links=UncertaintyLinks(self=base, cancel=f"{base}/cancel", events=f"{base}/events"),
        result=json.loads(row.result) if row.result else None,
    )


def load(services: ServicesDep, team: TeamDep, study_id: str) -> Uncertainty:
    """The team's uncertainty study ``study_id``; 404 for a missing one and another team's alike."""
    with services.db.read() as session:
        row = session.exec(
            select(Uncertainty).where(Uncertainty.id == study_id, Uncertainty.team_pk == team.pk)
        ).first()
    if row is None:
        raise not_found("uncertainty study", study_id)
    return row


@router.post("", status_code=202, response_model=UncertaintyPublic, responses=problem_responses(429))
def create_uncertainty(
    body: UncertaintyCreate,
    services: ServicesDep,
    team: TeamDep,
    response: Response,
    idempotency_key: IdempotencyKey = None,
) -> UncertaintyPublic:
    """Queue an uncertainty study; 202 with its Location. Poll it or follow its events; once it has
    ended its ``result`` holds every metric's interval, the share stable, the indices and the model."""

    def build(request_hash: str) -> Uncertainty:
        doc = body.model_dump(exclude_unset=True, exclude_none=True)
        try:
            study = api.parse_uncertainty_study(doc)
        except api.DesignError as exc:
            raise design_problem(exc) from exc
        settings = services.settings
        n_samples = len(study.all_samples())
        if n_samples > settings.uncertainty_max_samples:
            raise invalid_field(
                "samples",
                f"{n_samples} samples (the Sobol design's included) are more than the limit of "
                f"{settings.uncertainty_max_samples} (AUVSIM_UNCERTAINTY_MAX_SAMPLES)",
                "too-many-samples",
                "Too many samples",
                limit=settings.uncertainty_max_samples,
            )
        if study.n_steps > settings.max_steps_per_job:
            raise invalid_field(
                "scenario",
                f"{study.n_steps} integration steps per run (duration / dt), more than the limit of "
                f"{settings.max_steps_per_job} steps per job (AUVSIM_MAX_STEPS_PER_JOB)",
                "too-many-steps",
                "Too many steps",
                limit=settings.max_steps_per_job,
            )
        document = study.normalised()
        check_document(document)
        text = json.dumps(document, allow_nan=False, separators=(",", ":"))
        check_size(text, "body", settings.max_body_bytes)
        return Uncertainty(
            team_pk=team.pk,
            name=study.name[:200],
            document=text,
            n_samples=n_samples,
            idempotency_key=idempotency_key,
            request_hash=request_hash,
        )

    request = {"kind": "uncertainty", **body.model_dump()}
    row = queue_once(
        services, team, response, idempotency_key, request, Uncertainty, build, services.runner.wake, PATH
    )
    return public(row)


@router.get("", response_model=UncertaintyPage)
def list_uncertainties(
    services: ServicesDep,
    team: TeamDep,
    status: JobStatusName | None = None,
    limit: Limit = DEFAULT_PAGE,
    cursor: Cursor = None,
) -> UncertaintyPage:
    """The team's uncertainty studies, newest first, optionally of one status."""
    page, next_cursor = newest_first(
        services, Uncertainty, [Uncertainty.team_pk == team.pk], status, limit, cursor
    )
    return UncertaintyPage(items=[summary(r) for r in page], next_cursor=next_cursor)


@router.get("/limits", response_model=UncertaintyLimits)
def uncertainty_limits(services: ServicesDep, team: TeamDep) -> UncertaintyLimits:
    """What one study may ask for here: its most samples (the GUI bounds its input by it), the
    samples of a request that gives none, and the estimators of the indices (the default first)."""
    fields = UncertaintyCreate.model_fields
    return UncertaintyLimits(
        max_samples=services.settings.uncertainty_max_samples,
        default_samples=fields["samples"].default,
        indices_methods=[fields["indices"].default]
        + [m for m in get_args(fields["indices"].annotation) if m != fields["indices"].default],
    )


@router.get("/{study_id}", response_model=UncertaintyPublic)
def get_uncertainty(study_id: str, services: ServicesDep, team: TeamDep) -> UncertaintyPublic:
    """Status, progress (stored samples / n_samples), counts, timings, the error, and the result once
    it has ended."""
    return public(load(services, team, study_id))


@router.post(
    "/{study_id}/cancel", status_code=202, response_model=UncertaintyPublic, responses=problem_responses(409)
)
def cancel_uncertainty(study_id: str, services: ServicesDep, team: TeamDep) -> UncertaintyPublic:
    """Cancel an uncertainty study: a queued one at once, a running one within about a second (its
    result is then that of the samples done)."""
    reread = partial(load, services, team, study_id)
    return public(cancel_run(services, reread, "uncertainty study", queue, services.runner.cancel))


def _event(row: Uncertainty, retry_ms: int | None = None) -> ServerSentEvent:
    kind = "end" if JobStatus(row.status).is_final else "progress"
    ident = f"{row.status}-{row.progress:.4f}-{row.n_done}"
    return ServerSentEvent(raw_data=summary(row).model_dump_json(), event=kind, id=ident, retry=retry_ms)


async def _slot(
    study_id: str, services: ServicesDep, team: TeamDep
) -> AsyncIterator[tuple[Uncertainty, Subscription]]:
    async with subscribed(services, partial(load, services, team, study_id)) as slot:
        yield slot


@router.get(
    "/{study_id}/events",
    response_class=EventSourceResponse,
    responses={
        200: {"description": "progress events (status, progress, counts), then an end event"},
        **problem_responses(429, 503),
    },
)
async def stream_uncertainty_events(
    slot: Annotated[tuple[Uncertainty, Subscription], Depends(_slot)],
) -> AsyncIterator[ServerSentEvent]:
    """Server-sent events: `progress` at each change of status, progress or stored samples, then one `end`."""
    async for event in follow(*slot, _event):
        yield event
