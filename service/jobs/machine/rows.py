"""The queue and the claim, written once for every kind: a kind's table is its queue.

A job table (``job``, ``derivative_job``, ``study``) has ``pk``, ``id``, ``team_pk``, ``status``,
``attempts`` (the claim token), ``stops`` (runs ended by a graceful stop), ``error`` and the three
times; ``cancel_requested`` and ``progress`` where the kind has them. Every change of state is one
conditional UPDATE:

- **claim**: ``queued → running``, ``attempts + 1``, of the queued row whose team runs the fewest
  rows of the table now, the oldest among those (work is shared between teams: a team with nothing
  running goes first, whatever another team queued before). On PostgreSQL the row is read
  ``FOR UPDATE SKIP LOCKED``; the update is conditional on ``status = 'queued'`` on both backends,
  so two dispatchers never take the same row.
- **owned**: a run writes only ``WHERE status = 'running' AND attempts = <its claim>``, so a stale
  run (interrupted, then claimed again) never stores anything.
- **requeue**: ``running → queued`` (``cancelled`` when a cancel was asked meanwhile). A *crash*
  (the worker process died, the service was killed) counts against ``max_attempts``: the row fails
  once ``attempts - stops`` reaches it. A *graceful* stop (SIGTERM at a deploy, the dispatcher lease
  lost, the disk full) bumps ``stops`` and never fails the row.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from sqlalchemy import case, func, update
from sqlalchemy import select as sa_select
from sqlalchemy.orm import aliased
from sqlmodel import Session, col, select

from service.db import Database
from service.models import JobStatus, utcnow
from service.problem_documents import problem_document

ACTIVE = (JobStatus.queued.value, JobStatus.running.value)
STOPPED = "the service stopped during the run"


@dataclass(frozen=True)
class Taken:
    """A claimed row: its pk, public id, team, the payload column's value and the claim token."""

    pk: int
    id: str
    team_pk: int
    payload: Any
    attempt: int


def running_load(table: Any) -> Any:
    """The number of running rows of ``table`` of the team of the row being read (a correlated
    scalar subquery)."""
    busy = aliased(table)
    return (
        sa_select(func.count())
        .select_from(busy)
        .where(busy.team_pk == table.team_pk, busy.status == JobStatus.running.value)
        .correlate(table)
        .scalar_subquery()
    )


def any_queued(db: Database, table: Any) -> bool:
    """Whether ``table`` has a queued row: a plain read, outside the writers' queue, so that an idle
    dispatcher's pass (one a second per kind) neither takes the write lock nor a write transaction."""
    with db.read() as session:
        return (
            session.exec(select(table.pk).where(table.status == JobStatus.queued.value).limit(1)).first()
            is not None
        )


def claim(db: Database, table: Any, payload: Any, *, idle_teams: bool = False, **values: Any) -> Taken | None:
    """Take a queued row of ``table``: of the team with the fewest running rows, the oldest
    (``idle_teams``: only of a team with none running). The row becomes running, attempts + 1,
    started now, with ``values``; None when nothing (fit) is queued. ``payload``: a column, whose
    value the claim carries, or a tuple of columns, whose values it carries as a tuple."""
    load = running_load(table)
    columns = payload if isinstance(payload, tuple) else (payload,)
    query = sa_select(table.pk, table.id, table.team_pk, table.attempts, *columns).where(
        table.status == JobStatus.queued.value
    )
    if idle_teams:
        query = query.where(load == 0)
    query = query.order_by(load, col(table.pk)).limit(1).with_for_update(skip_locked=True, of=table)
    with db.write() as session:
        while True:
            row = session.execute(query).first()
            if row is None:
                return None
            pk, ident, team_pk, attempts, *values_read = row
            content = tuple(values_read) if isinstance(payload, tuple) else values_read[0]
            taken = session.exec(
                update(table)
                .where(col(table.pk) == pk, col(table.status) == JobStatus.queued.value)
                .values(status=JobStatus.running.value, attempts=attempts + 1, started_at=utcnow(), **values)
            )
            if taken.rowcount == 1:
                return Taken(pk, ident, team_pk, content, attempts + 1)


def owned(table: Any, pk: int, attempt: int) -> tuple[Any, ...]:
    """The conditions of row ``pk`` that the run which claimed it as ``attempt`` still owns."""
    return (
        col(table.pk) == pk,
        col(table.status) == JobStatus.running.value,
        col(table.attempts) == attempt,
    )


def clipped(fraction: float) -> float:
    """A progress ``fraction`` within 0–1."""
    return min(max(float(fraction), 0.0), 1.0)


def at_least(table: Any, fraction: float) -> Any:
    """The progress column of ``table`` set to ``fraction`` (clipped to 0–1) unless it is higher
    already: a run's progress never goes back (a queued row starts again from its ``reset``)."""
    value = clipped(fraction)
    return case((col(table.progress) > value, col(table.progress)), else_=value)


def write_progress(db: Database, table: Any, key: Any, progress: Mapping[Any, float]) -> None:
    """Raise the progress of the running rows of ``table`` whose column ``key`` holds one of
    ``progress``'s keys to its value (never lower, :func:`at_least`)."""
    with db.write() as session:
        for ident, value in progress.items():
            session.exec(
                update(table)
                .where(col(key) == ident, col(table.status) == JobStatus.running.value)
                .values(progress=at_least(table, value))
            )


def requeue(
    db: Database,
    table: Any,
    pk: int,
    attempt: int,
    reason: str,
    max_attempts: int,
    *,
    graceful: bool,
    **reset: Any,
) -> JobStatus | None:
    """Put the interrupted run ``attempt`` of row ``pk`` back in the queue (``reset``: the columns a
    queued row starts again with); cancelled if a cancel was asked meanwhile; a crash
    (``graceful`` False) fails it once ``max_attempts`` runs crashed. The new status, or None when
    the run no longer owned the row."""
    condition = owned(table, pk, attempt)
    with db.write() as session:
        if hasattr(table, "cancel_requested"):
            cancelled = session.exec(
                update(table)
                .where(*condition, col(table.cancel_requested).is_(True))
                .values(status=JobStatus.cancelled.value, finished_at=utcnow())
            )
            if cancelled.rowcount == 1:
                return JobStatus.cancelled
        if not graceful:
            crashes = attempt - session.exec(select(table.stops).where(col(table.pk) == pk)).one()
            if crashes >= max_attempts:
                error = json.dumps(interrupted_problem(reason, crashes))
                failed = session.exec(
                    update(table)
                    .where(*condition)
                    .values(status=JobStatus.failed.value, finished_at=utcnow(), error=error)
                )
                return JobStatus.failed if failed.rowcount == 1 else None
        stops = col(table.stops) + (1 if graceful else 0)
        done = session.exec(
            update(table)
            .where(*condition)
            .values(status=JobStatus.queued.value, started_at=None, stops=stops, **reset)
        )
        return JobStatus.queued if done.rowcount == 1 else None


def recover(db: Database, table: Any, max_attempts: int, **reset: Any) -> dict[str, int]:
    """When a replica takes the dispatcher lease (at start, for a lone service): the rows left
    running by the previous dispatcher were cut off by a crash (a graceful stop queues its rows
    again itself), so they are queued again, counted as crashed (:func:`requeue`)."""
    with db.write() as session:
        stale = session.exec(
            select(table.pk, table.attempts).where(table.status == JobStatus.running.value)
        ).all()
    counts = {"requeued": 0, "failed": 0, "cancelled": 0}
    for pk, attempts in stale:
        status = requeue(db, table, pk, attempts, STOPPED, max_attempts, graceful=False, **reset)
        if status is JobStatus.queued:
            counts["requeued"] += 1
        elif status is not None:
            counts[status.value] += 1
    return counts


def interrupted_problem(reason: str, crashes: int) -> dict[str, Any]:
    detail = f"{reason}; the run was cut off {crashes} times and is not retried again"
    return problem_document(500, "job-interrupted", "Job interrupted", detail)


def cancel_if_queued(db: Database, table: Any, pk: int, **values: Any) -> bool:
    """Cancel row ``pk`` if it has not started (and set ``values``); False if it has."""
    with db.write() as session:
        done = session.exec(
            update(table)
            .where(col(table.pk) == pk, col(table.status) == JobStatus.queued.value)
            .values(status=JobStatus.cancelled.value, finished_at=utcnow(), **values)
        )
        return bool(done.rowcount == 1)


def flag_cancel_if_running(db: Database, table: Any, pk: int) -> bool:
    """Mark running row ``pk`` (of a table with ``cancel_requested``) for its runner to stop."""
    with db.write() as session:
        done = session.exec(
            update(table)
            .where(col(table.pk) == pk, col(table.status) == JobStatus.running.value)
            .values(cancel_requested=True)
        )
        return bool(done.rowcount == 1)


def cancels_asked(db: Database, table: Any, key: Any, keys: list[Any]) -> list[Any]:
    """Those of ``keys`` (values of column ``key``) whose cancel was asked (at any replica)."""
    if not keys:
        return []
    with db.read() as session:
        return list(
            session.exec(select(key).where(col(key).in_(keys), col(table.cancel_requested).is_(True))).all()
        )


def active_count(session: Session, team_pk: int, *tables: Any) -> int:
    """Queued and running rows of a team in ``tables`` (in the caller's transaction)."""
    return sum(
        int(
            session.exec(
                select(func.count())
                .select_from(table)
                .where(table.team_pk == team_pk, col(table.status).in_(ACTIVE))
            ).one()
        )
        for table in tables
    )
