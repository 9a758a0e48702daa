"""The derivative-job queue is the ``derivative_job`` table: every change of state is one
conditional UPDATE, as in :mod:`service.jobs.queue` for simulation jobs.

A job moves queued → running → succeeded | failed, or queued → cancelled (a running BEM solve
takes seconds and is not interrupted), or running → queued when the service stops or dies
during its run. Claiming bumps ``attempts``; a finishing run writes its status and table only
``WHERE status = 'running' AND attempts = <its claim>``, in one transaction with the design
version's :class:`DesignDerivatives`, so a job's table is stored once, by its last claim.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

from sqlalchemy import update
from sqlalchemy.exc import IntegrityError
from sqlmodel import Session, col, func, select

from service.db import Database
from service.jobs.outcomes import TableOutcome
from service.jobs.queue import cancel_if_queued, claim_oldest, interrupted_problem, owned
from service.models import DerivativeJob, Design, DesignDerivatives, JobStatus, utcnow
from service.problem_documents import problem_document

ACTIVE = (JobStatus.queued.value, JobStatus.running.value)


@dataclass(frozen=True)
class Claim:
    """A derivative job taken by the runner: its row, design document and claim token."""

    pk: int
    id: str
    document: str
    attempt: int


def claim_next(db: Database) -> Claim | None:
    """Take the oldest queued job (running, attempt + 1), or None when there is none."""
    taken = claim_oldest(db, DerivativeJob, DerivativeJob.document)
    return None if taken is None else Claim(*taken)


def _owned(claim: Claim) -> tuple[Any, ...]:
    return owned(DerivativeJob, claim.pk, claim.attempt)


def finish(db: Database, claim: Claim, outcome: TableOutcome) -> bool:
    """Store ``outcome`` of the run ``claim`` (and, on success, the design version's table, unless
    it is stored already or the design was deleted); False when that run no longer owns the job."""
    values: dict[str, Any] = {"status": outcome.kind.value, "finished_at": utcnow()}
    if outcome.error is not None:
        values["error"] = json.dumps(outcome.error)
    tables = outcome.tables or {}
    if outcome.kind is JobStatus.succeeded:
        values |= {f"{fmt}_text": tables[fmt] for fmt in ("json", "txt", "csv")}
    with db.write() as session:
        done = session.exec(update(DerivativeJob).where(*_owned(claim)).values(**values))
        if done.rowcount != 1:
            return False
        if outcome.kind is JobStatus.succeeded:
            _store_table(session, claim.pk, tables)
        return True


def _store_table(session: Session, job_pk: int, tables: dict[str, str]) -> None:
    job = session.get(DerivativeJob, job_pk)
    assert job is not None
    design_pk = session.exec(
        select(Design.pk).where(Design.id == job.design_id, Design.team_pk == job.team_pk)
    ).first()
    if design_pk is None or session.get(DesignDerivatives, (design_pk, job.design_version)) is not None:
        return
    try:
        with session.begin_nested():  # a request storing the same table at the same moment wins alike
            session.add(
                DesignDerivatives(
                    design_pk=design_pk,
                    version=job.design_version,
                    json_text=tables["json"],
                    txt_text=tables["txt"],
                    csv_text=tables["csv"],
                )
            )
    except IntegrityError:
        pass


def requeue(db: Database, claim: Claim, reason: str, max_attempts: int) -> JobStatus | None:
    """Put an interrupted run back in the queue; fail it after ``max_attempts`` runs. Returns the
    new status (None: the run no longer owned the job)."""
    if claim.attempt >= max_attempts:
        failed = TableOutcome(JobStatus.failed, interrupted_problem(reason, claim.attempt))
        return JobStatus.failed if finish(db, claim, failed) else None
    with db.write() as session:
        done = session.exec(
            update(DerivativeJob).where(*_owned(claim)).values(status=JobStatus.queued.value, started_at=None)
        )
        return JobStatus.queued if done.rowcount == 1 else None


def recover(db: Database, max_attempts: int) -> dict[str, int]:
    """When a replica takes the dispatcher lease (at start, for a lone service): jobs left running
    by the previous dispatcher, stopped or killed, are queued again (failed past ``max_attempts``);
    queued jobs whose design was deleted fail, naming it."""
    with db.read() as session:
        stale = session.exec(
            select(DerivativeJob.pk, DerivativeJob.id, DerivativeJob.attempts).where(
                DerivativeJob.status == JobStatus.running.value
            )
        ).all()
    counts = {"requeued": 0, "failed": 0}
    for pk, ident, attempts in stale:
        assert pk is not None
        claim = Claim(pk, ident, "", attempts)
        status = requeue(db, claim, "the service stopped during the run", max_attempts)
        if status is not None:
            counts["requeued" if status is JobStatus.queued else "failed"] += 1
    counts["failed"] += fail_orphans(db)
    return counts


def fail_orphans(db: Database) -> int:
    """Fail the queued jobs whose design no longer exists; returns how many."""
    with db.write() as session:
        rows = session.exec(
            select(DerivativeJob.pk, DerivativeJob.design_id, DerivativeJob.design_version)
            .outerjoin(
                Design,
                (col(Design.id) == col(DerivativeJob.design_id))
                & (col(Design.team_pk) == col(DerivativeJob.team_pk)),
            )
            .where(DerivativeJob.status == JobStatus.queued.value, col(Design.pk).is_(None))
        ).all()
        for pk, design_id, version in rows:
            session.exec(
                update(DerivativeJob)
                .where(col(DerivativeJob.pk) == pk, col(DerivativeJob.status) == JobStatus.queued.value)
                .values(
                    status=JobStatus.failed.value,
                    finished_at=utcnow(),
                    error=json.dumps(design_deleted_problem(design_id, version)),
                )
            )
        return len(rows)


def design_deleted_problem(design_id: str, version: int) -> dict[str, Any]:
    detail = f"design {design_id} (version {version}) was deleted before its derivatives were estimated"
    return problem_document(410, "design-deleted", "Design deleted", detail)


def cancel_queued(db: Database, pk: int) -> bool:
    """Cancel a job that has not started; False when it is no longer queued."""
    return cancel_if_queued(db, DerivativeJob, pk)


def active_count(session: Session, team_pk: int) -> int:
    """Queued and running derivative jobs of a team (in the caller's transaction)."""
    return int(
        session.exec(
            select(func.count())
            .select_from(DerivativeJob)
            .where(DerivativeJob.team_pk == team_pk, col(DerivativeJob.status).in_(ACTIVE))
        ).one()
    )
