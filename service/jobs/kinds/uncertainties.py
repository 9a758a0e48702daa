"""The uncertainty kind (``POST /uncertainties``): a kind of many units on the one job machine.

Its driver (in a thread per claimed study) draws the study's samples from its seed (the same on
every run), skips those stored by an earlier run, cuts the rest in chunks that shrink as they go
(:func:`study_chunks.chunks`), hands them to the machine as units
(:func:`service.jobs.uncertainty_worker.evaluate_chunk`, in the ``studies`` pool) and stores each
chunk's samples as it returns, under the claim: a sample is stored once (the primary key
``(uncertainty_pk, idx)``, an index stored before is ignored), and a kill -9 loses at most the
chunks in flight. When every sample is in, it ends the study with the core's summary
(``api.summarize``). A failed run is a sample like any other (counted per metric, never dropped); a
chunk whose worker died is evaluated again one sample per chunk, and a sample whose worker dies
again is stored as failed, saying so. The claim, the slots, cancel, progress, graceful stops and a
failing database are the machine's.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Sequence
from concurrent.futures import FIRST_COMPLETED, Future, wait
from typing import Any

from sqlalchemy import insert, update
from sqlalchemy.dialects import postgresql, sqlite
from sqlmodel import Session, col, select

from auvsim_core import api
from service.db import Database
from service.jobs import uncertainty_worker
from service.jobs.machine import rows
from service.jobs.machine.errors import describe, is_storage_error
from service.jobs.machine.kind import Kind
from service.jobs.machine.runner import USER, Run, Withdrawn, WorkerDied
from service.jobs.study_chunks import chunks
from service.jobs.worker import failure
from service.models import JobStatus, Uncertainty, UncertaintySample, utcnow

log = logging.getLogger("auvsim.uncertainties")

PAGE = 500
"""Samples per read when the whole study is read (its summary)."""
WORKER_DIED = "the worker process died evaluating this sample (killed, or out of memory)"


def _owned(pk: int, attempt: int) -> tuple[Any, ...]:
    return rows.owned(Uncertainty, pk, attempt)


def _insert_ignoring_duplicates(session: Session, values: list[dict[str, Any]]) -> None:
    dialect = session.get_bind().dialect.name
    if dialect == "sqlite":
        session.execute(sqlite.insert(UncertaintySample).on_conflict_do_nothing(), values)
    elif dialect == "postgresql":
        session.execute(postgresql.insert(UncertaintySample).on_conflict_do_nothing(), values)
    else:
        session.execute(insert(UncertaintySample), values)


def store_samples(
    db: Database, pk: int, attempt: int, results: Sequence[api.SampleResult], total: int
) -> int | None:
    """Store ``results`` of the run ``attempt`` (an index stored before is ignored), count them and
    raise the progress to stored / ``total``; the number stored, or None (nothing stored) when that
    run no longer owns the study.

    Parameters
    ----------
    db : Database
        The database.
    pk, attempt : int
        The study's row and the run's claim token.
    results : Sequence[api.SampleResult]
        A chunk's samples.
    total : int
        The study's samples.

    Returns
    -------
    int or None
        Samples stored so far.
    """
    with db.write() as session:
        held = session.exec(update(Uncertainty).where(*_owned(pk, attempt)).values(attempts=attempt))
        if held.rowcount != 1:
            return None
        indices = [r.index for r in results]
        stored = set(
            session.exec(
                select(UncertaintySample.idx).where(
                    UncertaintySample.uncertainty_pk == pk, col(UncertaintySample.idx).in_(indices)
                )
            ).all()
        )
        fresh = list({r.index: r for r in results if r.index not in stored}.values())
        failed = [not all(o.ok for o in r.outcomes) for r in fresh]
        if fresh:
            _insert_ignoring_duplicates(
                session,
                [
                    {
                        "uncertainty_pk": pk,
                        "idx": r.index,
                        "attempt": attempt,
                        "failed": bad,
                        "outcome": json.dumps(r.to_dict(), allow_nan=False, separators=(",", ":")),
                    }
                    for r, bad in zip(fresh, failed, strict=True)
                ],
            )
        before = session.exec(select(Uncertainty.n_done).where(Uncertainty.pk == pk)).one()
        done = before + len(fresh)
        session.exec(
            update(Uncertainty)
            .where(col(Uncertainty.pk) == pk)
            .values(
                n_done=done,
                n_failed=col(Uncertainty.n_failed) + sum(failed),
                progress=rows.at_least(Uncertainty, done / max(1, total)),
            )
        )
        return int(done)


def stored_indices(db: Database, pk: int) -> set[int]:
    """The indices of the samples stored so far."""
    with db.read() as session:
        return set(
            session.exec(select(UncertaintySample.idx).where(UncertaintySample.uncertainty_pk == pk)).all()
        )


def stored_samples(db: Database, pk: int) -> list[api.SampleResult]:
    """Every stored sample, in index order, read :data:`PAGE` at a time."""
    out: list[api.SampleResult] = []
    after = -1
    while True:
        with db.read() as session:
            page = session.exec(
                select(UncertaintySample.idx, UncertaintySample.outcome)
                .where(UncertaintySample.uncertainty_pk == pk, col(UncertaintySample.idx) > after)
                .order_by(col(UncertaintySample.idx))
                .limit(PAGE)
            ).all()
        if not page:
            return out
        out += [api.SampleResult.from_dict(json.loads(text)) for _, text in page]
        after = page[-1][0]


def finish(
    db: Database,
    pk: int,
    attempt: int,
    status: JobStatus,
    *,
    error: dict[str, Any] | None = None,
    result: dict[str, Any] | None = None,
) -> bool:
    """End the run with ``status`` (and its problem or summary); False when it no longer owns the row."""
    values: dict[str, Any] = {"status": status.value, "finished_at": utcnow()}
    if status is JobStatus.succeeded:
        values["progress"] = 1.0
    if error is not None:
        values["error"] = json.dumps(error, allow_nan=False)
    if result is not None:
        values["result"] = json.dumps(result, allow_nan=False, separators=(",", ":"))
    with db.write() as session:
        return bool(
            session.exec(update(Uncertainty).where(*_owned(pk, attempt)).values(**values)).rowcount == 1
        )


def cancel_queued(db: Database, pk: int) -> bool:
    """Cancel a study that has not started; False when it is no longer queued."""
    return rows.cancel_if_queued(db, Uncertainty, pk, cancel_requested=True)


def flag_cancel_running(db: Database, pk: int) -> bool:
    """Mark a running study for cancellation (its runner stops it); False when it is not running."""
    return rows.flag_cancel_if_running(db, Uncertainty, pk)


class Driver:
    """The driver of one claimed uncertainty study (see the module's docstring)."""

    def __init__(self, run: Run) -> None:
        self.run = run
        self.db = run.db
        self.pk, self.id, self.attempt = run.claim.pk, run.claim.id, run.claim.attempt
        self.document, n_samples = run.claim.payload
        run.total = max(1, n_samples)

    def main(self) -> None:
        try:
            study = api.parse_uncertainty_study(json.loads(self.document))
            stored = stored_indices(self.db, self.pk)
            self.run.stored = len(stored)
            if stored:
                log.warning(
                    "uncertainty %s: run %d resumes it with %d samples stored",
                    self.id,
                    self.attempt,
                    len(stored),
                )
            self.evaluate([s for s in study.all_samples() if s.index not in stored])
            self._end(study)
        except api.DesignError as exc:
            self._fail(failure("invalid-field", "Invalid uncertainty study", str(exc), 422))
        except Exception as exc:
            if is_storage_error(exc):
                raise  # the machine queues the study again once the database takes the write
            log.exception("uncertainty %s: run %d failed", self.id, self.attempt)
            self._fail(failure("internal-error", "Uncertainty study error", describe(exc), 500))

    def evaluate(self, samples: list[api.Sample]) -> None:
        """Evaluate ``samples`` in chunks on the slots, storing each chunk as it returns."""
        if not samples or self.run.interrupted:
            return
        pending = {self._submit(chunk): chunk for chunk in chunks(samples, self.run.slots)}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                chunk = pending.pop(future)
                try:
                    results = future.result()
                except Withdrawn:
                    continue
                except WorkerDied:
                    if self.run.interrupted:
                        continue
                    if len(chunk) > 1:  # again, one sample per chunk: only the culprit is lost
                        pending |= {self._submit([s]): [s] for s in chunk}
                        continue
                    results = [self._died(chunk[0])]
                self._store(results)

    def _died(self, sample: api.Sample) -> api.SampleResult:
        study = uncertainty_worker.study(self.id, self.document)
        outcome = api.SampleOutcome(False, {}, {"horizontal": None, "vertical": None}, WORKER_DIED)
        return api.SampleResult(sample.index, sample.block, sample.z, tuple(outcome for _ in study.designs))

    def _submit(self, samples: list[api.Sample]) -> Future[list[api.SampleResult]]:
        return self.run.submit(uncertainty_worker.evaluate_chunk, self.id, self.document, samples)

    def _store(self, results: list[api.SampleResult]) -> None:
        if not results or self.run.lost:
            return
        counted = store_samples(self.db, self.pk, self.attempt, results, int(self.run.total))
        if counted is None:
            self.run.lose()
            return
        self.run.stored = counted

    def _end(self, study: api.UncertaintyStudy) -> None:
        run = self.run
        if run.lost or run.stop_reason not in (None, USER):
            return  # a graceful stop: the machine queues the study again
        status = JobStatus.cancelled if run.stop_reason == USER else JobStatus.succeeded
        result = api.summarize(study, stored_samples(self.db, self.pk))
        if not finish(self.db, self.pk, self.attempt, status, result=result):
            log.warning(
                "uncertainty %s: run %d no longer owns the study; outcome dropped", self.id, self.attempt
            )

    def _fail(self, problem: dict[str, Any]) -> None:
        self.run.runner.withdraw(self.run)
        if not self.run.lost and not finish(self.db, self.pk, self.attempt, JobStatus.failed, error=problem):
            log.warning("uncertainty %s: run %d no longer owns the study", self.id, self.attempt)


def drive(run: Run) -> None:
    """The uncertainty kind's driver."""
    Driver(run).main()


KIND = Kind(
    name="uncertainty",
    table=Uncertainty,
    payload=(Uncertainty.document, Uncertainty.n_samples),
    driver=drive,
    pool="studies",
    runs_per_slot=4,
)
"""Uncertainty studies share the studies' slots (``AUVSIM_STUDY_WORKERS``), 4 rows per slot at most."""
