"""The local job runner: worker processes fed from the job table by one dispatcher thread.

- Each worker is its own one-process ``ProcessPoolExecutor`` (a *slot*): a worker that dies
  breaks only its slot, so only the job it ran is queued again (a shared pool would fail every
  running job). The dispatcher starts a new process in that slot and logs it.
- The dispatcher claims queued jobs (atomically, :func:`queue.claim_next`) while a slot is
  free and this replica holds the dispatcher lease (:mod:`service.jobs.lease`), and sleeps until woken (a job
  was submitted or finished, the lease changed hands) or for a second (jobs written by another
  process are seen too).
- Taking the lease recovers the jobs left running by the previous holder (or by this service
  before a restart): they are queued again (:func:`queue.recover`), before the first claim.
  Losing it (another replica took it over) stops the claims at once and tells the running jobs to
  stop; they go back to the queue, as at a shutdown.
- Workers report progress on a Manager queue; one thread writes it to the database, the latest
  value per job, a few times per second at most.
- Cancel: the job id is put in a Manager dict that the worker's ``should_cancel`` reads; a cancel
  asked at another replica (the job's ``cancel_requested``) is read from the database at each
  pass of the dispatcher.
- Stop (service shutdown): running jobs are told to stop and go back to the queue, so the next
  start runs them again; a worker process that dies puts its job back too (logged with the
  reason). After ``max_attempts`` interrupted runs a job fails with the reason.
- ``workers = 0``: no pool; jobs stay queued (a paused service).
- The workers and the manager die with the service, even after a SIGKILL (:mod:`lifeline`).
"""

from __future__ import annotations

import functools
import logging
import multiprocessing
import os
import queue as stdlib_queue
import threading
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from multiprocessing.managers import SyncManager
from typing import Any

from service.db import Database
from service.jobs import cluster, lifeline, queue, worker
from service.jobs.lease import Lease
from service.models import JobStatus

log = logging.getLogger("auvsim.jobs")
SHUTDOWN = "shutdown"
LEASE_LOST = "lease-lost"
USER = "user"
INTERRUPTED = {
    SHUTDOWN: "the service stopped during the run",
    LEASE_LOST: "this replica lost the dispatcher lease during the run",
}


class JobRunner:
    """Runs the queued jobs of ``db`` on ``workers`` processes (or as many tasks at a time on
    ``dask``, a :class:`~service.jobs.cluster.Cluster`) while ``lease`` is held."""

    def __init__(
        self,
        db: Database,
        workers: int,
        max_attempts: int,
        lease: Lease,
        dask: cluster.Cluster | None = None,
    ) -> None:
        self.db = db
        self.workers = workers
        self.max_attempts = max_attempts
        self.lease = lease
        lease.watch(acquired=self.recover, changed=self.wake)
        self.dask = dask
        self._wake = threading.Event()
        self._stopping = threading.Event()
        self._lock = threading.Lock()
        self._inflight: dict[str, tuple[queue.Claim, Future[queue.Outcome]]] = {}
        self._threads: list[threading.Thread] = []
        self._slots: list[ProcessPoolExecutor | cluster.Slot] = []
        self._running: dict[int, str] = {}  # slot -> id of the job it runs
        self._dead: set[int] = set()  # slots whose worker died, to be replaced by the dispatcher
        self._manager: Any = None
        self._progress: Any = None
        self._cancels: Any = None

    # -- life cycle -------------------------------------------------------------------------------

    def recover(self) -> dict[str, int]:
        """Queue again the jobs left running by the previous holder of the lease; the counts."""
        recovered = queue.recover(self.db, self.max_attempts)
        if any(recovered.values()):
            log.warning(
                "jobs of the previous dispatcher: %(requeued)d queued again, %(failed)d failed, "
                "%(cancelled)d cancelled",
                recovered,
            )
        return recovered

    def start(self) -> None:
        """Start the pool (its workers wait, warm, until this replica holds the lease)."""
        if self.workers == 0:
            return
        if self.dask is not None:
            self._progress = cluster.ProgressQueue(self.dask.name("progress"))
            self._cancels = cluster.Cancels(self.dask.name("jobs"))
        else:
            self._manager = SyncManager(ctx=multiprocessing.get_context("spawn"))
            self._manager.start(initializer=lifeline.adopt, initargs=(os.getpid(),))
            self._progress = self._manager.Queue()
            self._cancels = self._manager.dict()
        self._slots = [self._new_worker() for _ in range(self.workers)]
        for target, name in ((self._dispatch, "auvsim-dispatch"), (self._store_progress, "auvsim-progress")):
            thread = threading.Thread(target=target, name=name, daemon=True)
            thread.start()
            self._threads.append(thread)

    def _new_worker(self) -> ProcessPoolExecutor | cluster.Slot:
        """One worker process, spawned and warmed now (the no-op task makes the executor start it),
        or a slot on the cluster (its workers are warm)."""
        if self.dask is not None:
            return self.dask.slot()
        return lifeline.spawn_worker(worker.init_worker, worker.ready)

    def stop(self, timeout_s: float = 10.0) -> None:
        """Stop taking jobs; tell running ones to stop (they are queued again); shut the pool."""
        if not self._slots:
            return
        self._stopping.set()
        self._wake.set()
        self._threads[0].join(timeout=timeout_s)  # the dispatcher: no claim after this
        for future in self._interrupt(SHUTDOWN):
            try:
                future.result(timeout=timeout_s)
            except Exception:
                log.warning("a job did not stop within %.0f s at shutdown", timeout_s)
        lifeline.shut_down(self._slots)  # meanwhile the progress thread sees the stop (within 0.5 s)
        self._threads[1].join(timeout=timeout_s)
        if self._manager is not None:
            self._manager.shutdown()
        self._slots = []

    # -- requests from the routes -----------------------------------------------------------------

    def wake(self) -> None:
        """A job was queued: look for work now."""
        self._wake.set()

    def cancel(self, job_id: str) -> None:
        """Ask the run of ``job_id`` (if it runs here) to stop."""
        with self._lock:
            if job_id in self._inflight and self._cancels is not None and job_id not in self._cancels:
                self._cancels[job_id] = USER

    @property
    def busy(self) -> int:
        return len(self._inflight)

    # -- threads ----------------------------------------------------------------------------------

    def _dispatch(self) -> None:
        while not self._stopping.is_set():
            try:
                self._fill()
            except Exception:
                log.exception("job dispatcher error")
            self._wake.wait(timeout=1.0)
            self._wake.clear()

    def _replace(self, index: int) -> None:
        """Start a new worker process in slot ``index`` (its process died)."""
        self._slots[index].shutdown(wait=False, cancel_futures=True)
        self._slots[index] = self._new_worker()
        log.warning("worker %d: its process died; a new worker process is started", index)

    def _fill(self) -> None:
        with self._lock:
            dead, self._dead = sorted(self._dead), set()
        for index in dead:
            self._replace(index)
        if not self.lease.held():
            self._interrupt(LEASE_LOST)
            return
        self._forward_cancels()
        if self.dask is not None and not self.dask.available():  # the jobs wait for the scheduler
            return
        while not self._stopping.is_set() and self.lease.held():
            with self._lock:
                free = [i for i in range(len(self._slots)) if i not in self._running and i not in self._dead]
            if not free:
                return
            claim = queue.claim_next(self.db)
            if claim is None:
                return
            index = free[0]
            with self._lock:
                try:
                    try:
                        future = self._submit(index, claim)
                    except BrokenProcessPool:  # its idle worker died: replace it and run the job there
                        self._replace(index)
                        future = self._submit(index, claim)
                except Exception:  # not handed over (the cluster is gone): back in the queue at once
                    self._requeue(claim, index, "the job could not be handed to a worker")
                    raise
                self._inflight[claim.id] = (claim, future)
                self._running[index] = claim.id
            future.add_done_callback(functools.partial(self._finished, claim, index))

    def _interrupt(self, reason: str) -> list[Future[queue.Outcome]]:
        """Tell every running job to stop for ``reason`` (once); their futures."""
        with self._lock:
            running = list(self._inflight.values())
            for claim, _ in running:
                if claim.id not in self._cancels:
                    self._cancels[claim.id] = reason
        return [future for _, future in running]

    def _forward_cancels(self) -> None:
        """Stop the running jobs whose cancel was asked at another replica."""
        with self._lock:
            running = list(self._inflight)
        for job_id in queue.cancel_requested(self.db, running) if running else ():
            self.cancel(job_id)

    def _submit(self, index: int, claim: queue.Claim) -> Future[queue.Outcome]:
        return self._slots[index].submit(
            worker.run_job, claim.id, claim.scenario, self._progress, self._cancels
        )

    def _finished(self, claim: queue.Claim, index: int, future: Future[queue.Outcome]) -> None:
        try:
            reason = self._cancels.pop(claim.id, None) if self._cancels is not None else None
        except Exception:  # the manager is gone at shutdown
            reason = SHUTDOWN
        outcome: queue.Outcome | None = None
        try:
            outcome = future.result()
        except BrokenProcessPool:  # this slot's process died (killed, out of memory): only its job is lost
            with self._lock:
                self._dead.add(index)
        except Exception as exc:
            outcome = queue.Outcome(
                JobStatus.failed, worker.failure("internal-error", "Job error", repr(exc), 500)
            )
        try:
            if outcome is None:
                self._requeue(claim, index, "the worker process running the job died")
            elif outcome.kind is JobStatus.cancelled and reason in INTERRUPTED:
                self._requeue(claim, index, INTERRUPTED[reason])
            elif not queue.finish(self.db, claim, outcome):
                log.warning("job %s: run %d no longer owns the job; result dropped", claim.id, claim.attempt)
            elif outcome.error is not None and outcome.error.get("status") == 500:  # a bug, not the input
                log.error("job %s failed: %s", claim.id, outcome.error.get("detail"))
        except Exception:
            log.exception("job %s: could not store its outcome", claim.id)
        finally:
            with self._lock:
                self._inflight.pop(claim.id, None)
                self._running.pop(index, None)
            self._wake.set()

    def _requeue(self, claim: queue.Claim, index: int, why: str) -> None:
        """Put an interrupted run back in the queue and log why, and what became of the job."""
        status = queue.requeue(self.db, claim, why, self.max_attempts)
        log.warning(
            "job %s: %s (worker %d, run %d of at most %d); the job is now %s",
            claim.id,
            why,
            index,
            claim.attempt,
            self.max_attempts,
            status.value if status else "run by another claim",
        )

    def _store_progress(self) -> None:
        while not self._stopping.is_set():
            try:
                ident, fraction = self._progress.get(timeout=0.5)
            except stdlib_queue.Empty:
                continue
            except (EOFError, OSError, BrokenPipeError):
                return
            latest = {ident: fraction}
            try:
                while len(latest) < 1000:
                    ident, fraction = self._progress.get_nowait()
                    latest[ident] = fraction
            except stdlib_queue.Empty:
                pass
            except (EOFError, OSError):
                return
            try:
                queue.record_progress(self.db, latest)
            except Exception:
                log.exception("could not store job progress")
