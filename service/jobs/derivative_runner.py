"""The derivative-job runner: one worker process (its own pool, started with the first job and
kept), fed by one dispatcher thread.

- The dispatcher claims the oldest queued derivative job (:func:`derivative_queue.claim_next`)
  while this replica holds the dispatcher lease (:mod:`service.jobs.lease`), hands its design
  document to the worker and waits for the table (a BEM design takes seconds, any other design
  milliseconds), stores it, and takes the next; with nothing queued it sleeps until woken (a job
  was submitted, the lease changed hands) or for a second. One job at a time: a BEM solve uses a
  core and hundreds of MB, and simulations have their own pool (:mod:`service.jobs.runner`).
- Before each claim, queued jobs whose design was deleted fail, naming it.
- Stop (service shutdown): no claim after it; the run in progress may finish (a BEM solve is not
  interrupted) within the bound, else it goes back to the queue. A worker process that dies puts
  its job back in the queue and is replaced; after ``max_attempts`` interrupted runs the job fails.
- Taking the lease queues again the jobs left ``running`` by the previous holder, or by this
  service before it was killed (:func:`derivative_queue.recover`). A run in progress when the
  lease is lost is not interrupted: its table is stored if no other replica re-queued the job
  meanwhile (the claim token decides), dropped otherwise.
- ``workers = 0`` (a paused service): no process; jobs stay queued, like simulation jobs.
- The worker dies with the service, even after a SIGKILL (:mod:`lifeline`).
"""

from __future__ import annotations

import logging
import threading
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

from service.db import Database
from service.jobs import cluster, derivative_queue, derivative_worker, lifeline
from service.jobs.lease import Lease
from service.jobs.outcomes import TableOutcome
from service.jobs.worker import failure
from service.models import JobStatus

log = logging.getLogger("auvsim.jobs")


class DerivativeRunner:
    """Runs the queued derivative jobs of ``db`` on one worker process (none when ``enabled`` is
    False) while ``lease`` is held, or one at a time on ``dask``, a
    :class:`~service.jobs.cluster.Cluster`."""

    def __init__(
        self,
        db: Database,
        enabled: bool,
        max_attempts: int,
        lease: Lease,
        dask: cluster.Cluster | None = None,
    ) -> None:
        self.db = db
        self.dask = dask
        self.enabled = enabled
        self.max_attempts = max_attempts
        self.lease = lease
        lease.watch(acquired=self.recover, changed=self.wake)
        self._wake = threading.Event()
        self._stopping = threading.Event()
        self._pool: ProcessPoolExecutor | cluster.Slot | None = None
        self._thread: threading.Thread | None = None
        self._current: derivative_queue.Claim | None = None

    def recover(self) -> dict[str, int]:
        """Queue again the jobs left running by the previous holder of the lease; the counts."""
        recovered = derivative_queue.recover(self.db, self.max_attempts)
        if any(recovered.values()):
            log.warning(
                "derivative jobs of the previous dispatcher: %(requeued)d queued again, %(failed)d failed",
                recovered,
            )
        return recovered

    def start(self) -> None:
        """Start the dispatcher. Its worker process starts with the first job and then stays: BEM
        jobs are rare and long, and its import of the solver (about a second of CPU) is not paid by
        every start of the service."""
        if not self.enabled:
            return
        self._thread = threading.Thread(target=self._dispatch, name="auvsim-derivatives", daemon=True)
        self._thread.start()

    def _new_pool(self) -> ProcessPoolExecutor | cluster.Slot:
        if self.dask is not None:
            return self.dask.slot()
        return lifeline.spawn_worker(derivative_worker.init_worker, derivative_worker.ready)

    def stop(self, timeout_s: float = 10.0) -> None:
        """Stop taking jobs; let the run in progress end within ``timeout_s`` (else queue it again)."""
        if self._thread is None:
            return
        self._stopping.set()
        self._wake.set()
        self._thread.join(timeout=timeout_s)
        claim = self._current
        solving = self._thread.is_alive()
        if solving and claim is not None:
            self._requeue(claim, "the service stopped during the run")
        # an idle pool is shut down and waited for: a pool left running at interpreter exit can
        # race concurrent.futures' exit hook (EBADF on its wake-up pipe, a traceback in the log)
        if self._pool is not None:
            self._pool.shutdown(wait=not solving, cancel_futures=True)
        self._thread = None

    def wake(self) -> None:
        """A job was queued: look for work now."""
        self._wake.set()

    def _dispatch(self) -> None:
        while not self._stopping.is_set():
            try:
                while not self._stopping.is_set() and self._run_next():
                    pass
            except Exception:
                log.exception("derivative job dispatcher error")
            self._wake.wait(timeout=1.0)
            self._wake.clear()

    def _run_next(self) -> bool:
        """Run the oldest queued job to its end; False when none is queued or the lease is not held."""
        if not self.lease.held() or (self.dask is not None and not self.dask.available()):
            return False
        derivative_queue.fail_orphans(self.db)
        claim = derivative_queue.claim_next(self.db)
        if claim is None:
            return False
        self._current = claim
        try:
            outcome = self._estimate(claim)
            if outcome is None:
                self._requeue(claim, "the derivative worker process died during the run")
            elif not derivative_queue.finish(self.db, claim, outcome):
                log.warning(
                    "derivative job %s: run %d no longer owns the job; result dropped",
                    claim.id,
                    claim.attempt,
                )
        finally:
            self._current = None
        return True

    def _estimate(self, claim: derivative_queue.Claim) -> TableOutcome | None:
        """The worker's outcome; None when its process died (it is replaced)."""
        if self._pool is None:
            self._pool = self._new_pool()
        try:
            return self._pool.submit(derivative_worker.estimate, claim.document).result()
        except BrokenProcessPool:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = self._new_pool()
            log.warning("derivative worker: its process died; a new worker process is started")
            return None
        except Exception as exc:  # the outcome could not come back (pickling, …): fail, naming it
            problem = failure("internal-error", "Job error", repr(exc), 500)
            return TableOutcome(JobStatus.failed, problem)

    def _requeue(self, claim: derivative_queue.Claim, why: str) -> None:
        status = derivative_queue.requeue(self.db, claim, why, self.max_attempts)
        log.warning(
            "derivative job %s: %s (run %d of at most %d); the job is now %s",
            claim.id,
            why,
            claim.attempt,
            self.max_attempts,
            status.value if status else "run by another claim",
        )
