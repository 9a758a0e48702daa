"""The simulation-job kind: one scenario run in a worker (:func:`service.jobs.worker.run_job`), its
result (the trajectory's head and blocks, metrics, plot data) stored with the final status in one
transaction under the claim (:mod:`service.jobs.machine.rows`). Progress is reported as it runs;
a cancel stops it between chunks of about 1 % of the run."""

from __future__ import annotations

import json
from typing import Any

from sqlalchemy import insert, update
from sqlmodel import Session

from service.db import Database
from service.jobs import worker
from service.jobs.machine import rows
from service.jobs.machine.kind import Claim, Kind
from service.jobs.outcomes import Outcome
from service.models import Job, JobResult, JobStatus, Study, TrajectoryBlock, Uncertainty, utcnow


def store(db: Database, claim: Claim, outcome: Outcome) -> bool:
    """Store ``outcome`` of the run ``claim``; False when that run no longer owns the job."""
    with db.write() as session:
        values: dict[str, Any] = {"status": outcome.kind.value, "finished_at": utcnow()}
        if outcome.kind is JobStatus.succeeded:
            values["progress"] = 1.0
        if outcome.error is not None:
            values["error"] = json.dumps(outcome.error)
        done = session.exec(update(Job).where(*rows.owned(Job, claim.pk, claim.attempt)).values(**values))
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


def cancel_queued(db: Database, pk: int) -> bool:
    """Cancel a job that has not started; False when it is no longer queued."""
    return rows.cancel_if_queued(db, Job, pk, cancel_requested=True)


def flag_cancel_running(db: Database, pk: int) -> bool:
    """Mark a running job for cancellation (the runner stops it); False when it is not running."""
    return rows.flag_cancel_if_running(db, Job, pk)


def active_count(session: Session, team_pk: int) -> int:
    """Queued and running jobs of a team (in the caller's transaction): simulation jobs, studies and
    uncertainty studies alike, a study counting as one job (the bound ``AUVSIM_MAX_JOBS_PER_TEAM``
    is on all)."""
    return rows.active_count(session, team_pk, Job, Study, Uncertainty)


KIND = Kind(
    name="job",
    table=Job,
    payload=Job.scenario,
    unit=worker.run_job,
    store=store,
    decode=json.loads,
    reset={"progress": 0.0},
)
