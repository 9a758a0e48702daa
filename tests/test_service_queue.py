"""The job table as a queue: atomic claims, claim tokens on results, recovery after a restart."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from sqlmodel import select

from service import migrations
from service.auth import ensure_team
from service.db import Database
from service.jobs import queue
from service.models import Job, JobResult, JobStatus
from service.problems import TYPE_PREFIX


@pytest.fixture
def db(tmp_path: Path) -> Database:
    database = Database(f"sqlite:///{tmp_path / 'auvsim.db'}")
    migrations.upgrade(database.engine)
    return database


def add_job(db: Database) -> str:
    team = ensure_team(db, "local")
    job = Job(team_pk=team.pk, scenario=json.dumps({"duration_s": 1.0}), request_hash="x" * 64)
    with db.write() as session:
        session.add(job)
    return job.id


def status(db: Database, job_id: str) -> Job:
    with db.read() as session:
        return session.exec(select(Job).where(Job.id == job_id)).one()


def succeeded() -> queue.Outcome:
    return queue.Outcome(JobStatus.succeeded, trajectory_head="{}", rows=3, metrics="{}", plot_data=b"x")


def test_a_job_is_claimed_once(db: Database) -> None:
    job_id = add_job(db)
    first = queue.claim_next(db)
    assert first is not None and first.id == job_id and first.attempt == 1
    assert first.scenario == {"duration_s": 1.0}
    assert queue.claim_next(db) is None
    assert status(db, job_id).status == "running"


def test_only_the_last_claim_stores_a_result(db: Database) -> None:
    job_id = add_job(db)
    old = queue.claim_next(db)
    assert old is not None
    assert queue.recover(db, max_attempts=3) == {"requeued": 1, "failed": 0, "cancelled": 0}  # a restart
    assert status(db, job_id).status == "queued"
    new = queue.claim_next(db)
    assert new is not None and new.attempt == 2
    assert queue.finish(db, old, succeeded()) is False  # the interrupted run is stale
    assert queue.finish(db, new, succeeded()) is True
    assert queue.finish(db, new, succeeded()) is False  # and only once
    with db.read() as session:
        assert len(session.exec(select(JobResult)).all()) == 1
    assert status(db, job_id).status == "succeeded"


def test_recovery_fails_a_job_after_max_attempts(db: Database) -> None:
    job_id = add_job(db)
    for _ in range(2):
        assert queue.claim_next(db) is not None
        queue.recover(db, max_attempts=2)
    job = status(db, job_id)
    assert job.status == "failed"
    assert job.error is not None
    error = json.loads(job.error)
    assert error["type"] == TYPE_PREFIX + "job-interrupted"
    assert "started 2 times" in error["detail"]


def test_cancel_only_acts_on_the_matching_state(db: Database) -> None:
    job_id = add_job(db)
    pk = status(db, job_id).pk
    assert pk is not None
    assert queue.flag_cancel_running(db, pk) is False
    assert queue.cancel_queued(db, pk) is True
    assert status(db, job_id).status == "cancelled"
    assert queue.claim_next(db) is None
    assert queue.cancel_queued(db, pk) is False


def test_an_interrupted_run_that_was_asked_to_cancel_is_not_run_again(db: Database) -> None:
    job_id = add_job(db)
    claim = queue.claim_next(db)
    assert claim is not None
    assert queue.flag_cancel_running(db, claim.pk) is True
    assert queue.recover(db, max_attempts=3) == {"requeued": 0, "failed": 0, "cancelled": 1}
    assert status(db, job_id).status == "cancelled"
    assert queue.claim_next(db) is None
