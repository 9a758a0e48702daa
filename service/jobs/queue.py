"""The job queue is the ``job`` table: every change of a job's state is one conditional UPDATE.

A job moves queued → running → succeeded | failed | cancelled (or running → queued when its run is
interrupted). Claiming is ``UPDATE … WHERE status = 'queued'`` and bumps ``attempts``; a finishing
run writes its state and result only ``WHERE status = 'running' AND attempts = <its claim>``, in one
transaction. So a job is never run by two claimers at once, and a stale run (interrupted, then
claimed again) can never store a second result.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from sqlalchemy import insert, update
from sqlmodel import Session, col, func, select

from service.db import Database
from service.jobs.outcomes import Outcome
from service.models import Job, JobResult, JobStatus, Study, TrajectoryBlock, utcnow
from service.problem_documents import problem_document


@dataclass(frozen=True)
class Claim:
    """A job taken by a runner: its row, scenario document and claim token."""

    pk: int
    id: str
    scenario: dict[str, Any]
    attempt: int


def claim_oldest(db: Database, table: Any, payload: Any, **values: Any) -> tuple[int, str, Any, int] | None:
    """Take the oldest queued row of ``table`` (a job table with pk, id, status, attempts).

    The claim is a conditional update (queued → running, attempts + 1, started now, and ``values``)
    in one immediate transaction, so two dispatchers never take the same row; returns (pk, id, the
    ``payload`` column's value, the claim token) or None when nothing is queued.
    """
    with db.write() as session:
        while True:
            row = session.exec(
                select(table.pk, table.id, payload, table.attempts)
                .where(table.status == JobStatus.queued.value)
                .order_by(col(table.pk))
                .limit(1)
            ).first()
            if row is None:
                return None
            pk, ident, content, attempts = row
            assert pk is not None
            taken = session.exec(
                update(table)
                .where(col(table.pk) == pk, col(table.status) == JobStatus.queued.value)
                .values(status=JobStatus.running.value, attempts=attempts + 1, started_at=utcnow(), **values)
            )
            if taken.rowcount == 1:
                return pk, ident, content, attempts + 1


def owned(table: Any, pk: int, attempt: int) -> tuple[Any, ...]:
    """The conditions of row ``pk`` of a job table (``job``, ``derivative_job``, ``study``) that the
    run which claimed it as ``attempt`` still owns: running, its attempts not bumped since."""
    return (
        col(table.pk) == pk,
        col(table.status) == JobStatus.running.value,
        col(table.attempts) == attempt,
    )


def clipped(fraction: float) -> float:
    """A progress ``fraction`` within 0–1."""
    return min(max(float(fraction), 0.0), 1.0)


def write_progress(db: Database, table: Any, key: Any, progress: Mapping[Any, Any]) -> None:
    """Set the progress of the running rows of ``table`` (``job``, ``study``) whose column ``key``
    (``Job.id``, ``Study.pk``) holds one of ``progress``'s keys, to its value."""
    with db.write() as session:
        for ident, value in progress.items():
            session.exec(
                update(table)
                .where(col(key) == ident, col(table.status) == JobStatus.running.value)
                .values(progress=value)
            )


def claim_next(db: Database) -> Claim | None:
    """Take the oldest queued job (running, attempt + 1), or None when there is none."""
    taken = claim_oldest(db, Job, Job.scenario, progress=0.0)
    if taken is None:
        return None
    pk, ident, scenario, attempt = taken
    return Claim(pk, ident, json.loads(scenario), attempt)


def record_progress(db: Database, progress: Mapping[str, float]) -> None:
    """Store the latest progress (0–1) of running jobs, by job id."""
    write_progress(db, Job, Job.id, {ident: clipped(fraction) for ident, fraction in progress.items()})


def finish(db: Database, claim: Claim, outcome: Outcome) -> bool:
    """Store ``outcome`` of the run ``claim``; False when that run no longer owns the job."""
    with db.write() as session:
        values: dict[str, Any] = {"status": outcome.kind.value, "finished_at": utcnow()}
        if outcome.kind is JobStatus.succeeded:
            values["progress"] = 1.0
        if outcome.error is not None:
            values["error"] = json.dumps(outcome.error)
        done = session.exec(update(Job).where(*owned(Job, claim.pk, claim.attempt)).values(**values))
        if done.rowcount != 1:
            return False
        if outcome.kind is JobStatus.succeeded:
            session.add(
                JobResult(
                    job_pk=claim.pk,
                    rows=outcome.rows,
                    trajectory_head=outcome.trajectory_head,
                    metrics=outcome.metrics,
                    plot_data=outcome.plot_data,
                )
            )
            if outcome.blocks:
                session.execute(
                    insert(TrajectoryBlock),
                    [{"job_pk": claim.pk, "column": c, "block": b, "data": d} for c, b, d in outcome.blocks],
                )
        return True


def requeue(db: Database, claim: Claim, reason: str, max_attempts: int) -> JobStatus | None:
    """Put an interrupted run back in the queue; cancel it if a cancel was asked meanwhile, fail it
    after ``max_attempts`` runs. Returns the new status (None: the run no longer owned the job)."""
    return requeue_row(db, Job, claim.pk, claim.attempt, reason, max_attempts, progress=0.0)


def requeue_row(
    db: Database, table: Any, pk: int, attempt: int, reason: str, max_attempts: int, **reset: Any
) -> JobStatus | None:
    """:func:`requeue` for a row of a job table with ``cancel_requested`` (``job``, ``study``):
    ``reset`` holds the columns a queued row starts again with."""
    condition = owned(table, pk, attempt)
    with db.write() as session:
        cancelled = session.exec(
            update(table)
            .where(*condition, col(table.cancel_requested).is_(True))
            .values(status=JobStatus.cancelled.value, finished_at=utcnow())
        )
        if cancelled.rowcount == 1:
            return JobStatus.cancelled
        if attempt >= max_attempts:
            error = json.dumps(interrupted_problem(reason, attempt))
            failed = session.exec(
                update(table)
                .where(*condition)
                .values(status=JobStatus.failed.value, finished_at=utcnow(), error=error)
            )
            return JobStatus.failed if failed.rowcount == 1 else None
        done = session.exec(
            update(table).where(*condition).values(status=JobStatus.queued.value, started_at=None, **reset)
        )
        return JobStatus.queued if done.rowcount == 1 else None


def recover(db: Database, max_attempts: int) -> dict[str, int]:
    """When a replica takes the dispatcher lease (at start, for a lone service): the jobs left
    running by the previous dispatcher, stopped or dead, are queued again (failed past the limit,
    cancelled when a cancel was asked)."""
    return recover_rows(db, Job, max_attempts, progress=0.0)


def recover_rows(db: Database, table: Any, max_attempts: int, **reset: Any) -> dict[str, int]:
    """:func:`recover` for a job table with ``cancel_requested`` (:func:`requeue_row`'s ``reset``)."""
    with db.write() as session:
        stale = session.exec(
            select(table.pk, table.attempts).where(table.status == JobStatus.running.value)
        ).all()
    counts = {"requeued": 0, "failed": 0, "cancelled": 0}
    for pk, attempts in stale:
        status = requeue_row(
            db, table, pk, attempts, "the service stopped during the run", max_attempts, **reset
        )
        if status is JobStatus.queued:
            counts["requeued"] += 1
        elif status is not None:
            counts[status.value] += 1
    return counts


def interrupted_problem(reason: str, attempts: int) -> dict[str, Any]:
    detail = f"{reason}; the job was started {attempts} times and is not retried again"
    return problem_document(500, "job-interrupted", "Job interrupted", detail)


def cancel_requested(db: Database, job_ids: list[str]) -> list[str]:
    """Those of ``job_ids`` whose cancel was asked (at any replica)."""
    with db.read() as session:
        return list(
            session.exec(
                select(Job.id).where(col(Job.id).in_(job_ids), col(Job.cancel_requested).is_(True))
            ).all()
        )


def cancel_if_queued(db: Database, table: Any, pk: int, **values: Any) -> bool:
    """Cancel row ``pk`` of a job table if it has not started (and set ``values``); False if it has."""
    with db.write() as session:
        done = session.exec(
            update(table)
            .where(col(table.pk) == pk, col(table.status) == JobStatus.queued.value)
            .values(status=JobStatus.cancelled.value, finished_at=utcnow(), **values)
        )
        return bool(done.rowcount == 1)


def cancel_queued(db: Database, pk: int) -> bool:
    """Cancel a job that has not started; False when it is no longer queued."""
    return cancel_if_queued(db, Job, pk, cancel_requested=True)


def flag_cancel_running(db: Database, pk: int) -> bool:
    """Mark a running job for cancellation (the runner stops it); False when it is not running."""
    return flag_cancel_if_running(db, Job, pk)


def flag_cancel_if_running(db: Database, table: Any, pk: int) -> bool:
    """Mark row ``pk`` of a job table with ``cancel_requested`` for cancellation if it is running."""
    with db.write() as session:
        done = session.exec(
            update(table)
            .where(col(table.pk) == pk, col(table.status) == JobStatus.running.value)
            .values(cancel_requested=True)
        )
        return bool(done.rowcount == 1)


def active_count(session: Session, team_pk: int) -> int:
    """Queued and running jobs of a team (in the caller's transaction): simulation jobs and
    studies alike, a study counting as one job (the bound ``AUVSIM_MAX_JOBS_PER_TEAM`` is on both)."""
    active = [JobStatus.queued.value, JobStatus.running.value]
    return sum(
        int(
            session.exec(
                select(func.count())
                .select_from(table)
                .where(table.team_pk == team_pk, col(table.status).in_(active))
            ).one()
        )
        for table in (Job, Study)
    )
