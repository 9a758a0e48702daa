"""What the routes of a simulation job (:mod:`jobs`) and of a study (:mod:`studies`) share: their
run fields, the stored design a submission names, idempotent queueing within the team's bound, the
cancel, and the server-sent events that follow a run."""

from __future__ import annotations

import hashlib
import json
from collections.abc import AsyncIterator, Callable, Sequence
from contextlib import asynccontextmanager
from datetime import datetime
from typing import Any, Protocol, TypeVar

from fastapi import Response
from fastapi.sse import ServerSentEvent
from pydantic import BaseModel
from sqlmodel import col, select
from starlette.concurrency import run_in_threadpool

from service.auth import TeamRef
from service.db import Database
from service.deps import Services
from service.jobs.feed import Subscription
from service.limits import add_within_team_bound
from service.models import Design, Job, JobStatus, Study, Uncertainty, as_utc, utcnow
from service.pagination import decode, encode
from service.problems import Problem, ProblemDocument, invalid_field

Run = TypeVar("Run", Job, Study, Uncertainty)
Summary = TypeVar("Summary", bound=BaseModel)
RETRY_MS = 2000  # the client's reconnection delay after a dropped stream


def _seconds(start: datetime | None, end: datetime | None) -> float | None:
    if start is None or end is None:
        return None
    return round((end - start).total_seconds(), 3)


def summary_of(model: type[Summary], row: Job | Study, instance: str) -> Summary:
    """``model`` (a job's or a study's summary) of ``row``: the run fields (:func:`_run_fields`), and
    the row's columns of the same names for the others."""
    run = _run_fields(row, instance)
    own = {name: getattr(row, name) for name in model.model_fields if name not in run}
    return model(**own, **run)


def _run_fields(row: Job | Study, instance: str) -> dict[str, Any]:
    """The members a job's and a study's summary share that are not a column as it is: its times
    (UTC), how long it queued and ran (so far, while running), its attempts and cancel flag, and its
    stored problem (``instance``: its URL)."""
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


def newest_first(
    services: Services,
    table: type[Run],
    where: Sequence[Any],
    status: str | None,
    limit: int,
    cursor: str | None,
) -> tuple[Sequence[Run], str | None]:
    """A page of the rows of ``table`` (a job or a study table) that match ``where`` (and ``status``
    if given), newest first from ``cursor`` on, and the next page's cursor (None on the last)."""
    query = select(table).where(*where)
    before = decode(cursor)
    if status is not None:
        query = query.where(table.status == status)
    if before is not None:
        query = query.where(col(table.pk) < before)
    with services.db.read() as session:
        rows = session.exec(query.order_by(col(table.pk).desc()).limit(limit + 1)).all()
    page = rows[:limit]
    return page, encode(page[-1].pk or 0) if len(rows) > limit else None


# -- submitting -------------------------------------------------------------------------------------


def stored_design(services: Services, team: TeamRef, design_id: str, field: str) -> Design:
    """The team's design ``design_id`` that a body names in ``field``; 422 naming it when there is none."""
    with services.db.read() as session:
        design = session.exec(select(Design).where(Design.id == design_id, Design.team_pk == team.pk)).first()
    if design is None:
        raise invalid_field(field, f"no design with id {design_id!r}")
    return design


def design_given_twice() -> Problem:
    """422: a scenario with a design inline and a ``design_id`` too."""
    return invalid_field("scenario.design", "give the design inline or by design_id, not both")


def _replay(services: Services, team: TeamRef, table: type[Run], key: str, request_hash: str) -> Run | None:
    """The team's row submitted with Idempotency-Key ``key``; 422 when its body was another."""
    with services.db.read() as session:
        row = session.exec(
            select(table).where(table.team_pk == team.pk, table.idempotency_key == key)
        ).first()
    if row is not None and row.request_hash != request_hash:
        noun = (
            row.kind
            if isinstance(row, Study)
            else "uncertainty study"
            if isinstance(row, Uncertainty)
            else "job"
        )
        raise Problem(
            422,
            "idempotency-key-reused",
            "Idempotency-Key reused",
            f"Idempotency-Key {key!r} was used for {noun} {row.id} with a different body",
            field="header.idempotency-key",
        )
    return row


def same_numbers(value: Any) -> Any:
    """``value`` with every integral float an int (``5.0`` → ``5``): equal numbers hash alike, so a
    retried body that writes ``5`` for ``5.0`` is the same request. A float equals an int only when
    it is integral, so no two different numbers are made one."""
    if isinstance(value, float) and value.is_integer():
        return int(value)
    if isinstance(value, dict):
        return {key: same_numbers(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [same_numbers(item) for item in value]
    return value


def queue_once(
    services: Services,
    team: TeamRef,
    response: Response,
    idempotency_key: str | None,
    request: dict[str, Any],
    table: type[Run],
    build: Callable[[str], Run],
    wake: Callable[[], None],
    path: str,
) -> Run:
    """The row of a submission: the one stored with the same ``idempotency_key`` and ``request``
    (the body as dumped; ``Idempotent-Replayed``), else ``build(request_hash)`` (which validates)
    added within the team's bound of queued and running work, then ``wake()`` its runner. The
    response's Location is ``path``/id."""
    request_hash = hashlib.sha256(json.dumps(same_numbers(request), sort_keys=True).encode()).hexdigest()
    row = _replay(services, team, table, idempotency_key, request_hash) if idempotency_key else None
    if row is not None:
        response.headers["Idempotent-Replayed"] = "true"
    else:
        row = build(request_hash)
        assert team.pk is not None
        replayed = add_within_team_bound(
            services.db,
            services.settings.max_jobs_per_team,
            team.pk,
            row,
            lambda: _replay(services, team, table, idempotency_key or "", request_hash),
        )
        if replayed is not None:
            row = replayed
        else:
            wake()
    response.headers["Location"] = f"{path}/{row.id}"
    return row


# -- cancelling and following -----------------------------------------------------------------------


class Cancels(Protocol):
    """A queue module's cancels (:mod:`service.jobs.kinds.simulations`, :mod:`service.jobs.study_queue`)."""

    def cancel_queued(self, db: Database, pk: int) -> bool: ...

    def flag_cancel_running(self, db: Database, pk: int) -> bool: ...


def cancel(
    services: Services, load: Callable[[], Run], noun: str, queue: Cancels, stop: Callable[[str], None]
) -> Run:
    """Cancel the row ``load()`` reads: a queued one at once, a running one flagged in ``queue`` and
    ``stop``-ped by id (its runner); 409 when it has ended. Returns the row as it is then."""
    for _ in range(3):  # the row may change state between the read and the write
        row = load()
        if JobStatus(row.status).is_final:
            raise Problem(
                409,
                "job-finished",
                "Conflict",
                f"{noun} {row.id} has already ended ({row.status})",
                status_now=row.status,
            )
        assert row.pk is not None
        if queue.cancel_queued(services.db, row.pk) or queue.flag_cancel_running(services.db, row.pk):
            stop(row.id)
            break
    return load()


@asynccontextmanager
async def subscribed(services: Services, load: Callable[[], Run]) -> AsyncIterator[tuple[Run, Subscription]]:
    """The row as it is now (``load()``: 404) and a place in the change feed (429 / 503), held
    until the stream ends."""
    first = await run_in_threadpool(load)
    subscription = services.feed.subscribe(first)
    try:
        yield first, subscription
    finally:
        services.feed.unsubscribe(subscription)


async def follow(
    row: Run, subscription: Subscription, event: Callable[[Run, int | None], ServerSentEvent]
) -> AsyncIterator[ServerSentEvent]:
    """The events of a run: its state now (with the client's retry delay), one at each change the
    feed hands over, until it has ended or the service stops."""
    yield event(row, RETRY_MS)
    while not JobStatus(row.status).is_final:
        update = await subscription.updates.get()
        if update is None:  # the service is stopping
            return
        row = update
        yield event(row, None)
