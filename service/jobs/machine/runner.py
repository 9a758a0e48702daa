"""The machine's runner: every kind's rows claimed by one dispatcher thread, their units run on
worker slots, for kinds of one unit (a simulation, a derivative table) and of many (a study).

- **Slots.** Each :class:`~service.jobs.machine.kind.Pool` has its slots: each its own one-process
  ``ProcessPoolExecutor``, spawned and warmed at start (:mod:`service.jobs.worker`), with a shared
  cancel event and a shared number the unit reports (a job's fraction done, a chunk's points
  done). A worker that dies breaks only its slot: only its unit is lost, and the dispatcher starts
  a new process in that slot. On Dask a slot is a task at a time on the cluster, the two shared
  values the scheduler's (:mod:`service.jobs.cluster`). A kind's units run in its pool only:
  studies have slots of their own (``AUVSIM_STUDY_WORKERS``), so a sweep of 10,000 points never
  keeps a simulation job waiting.
- **Claims.** The dispatcher claims rows (:func:`rows.claim`: the team running the fewest first,
  then the oldest) while this replica holds the dispatcher lease (:mod:`service.jobs.lease`), the
  kinds of a pool in turn, each within its ``at_most``: while fewer rows of the pool run than it
  has live slots, and past that, up to the kind's ``runs_per_slot`` per slot, only rows of a team
  running none (a team's 3-point sweep never waits for another team's long ones). It sleeps until
  woken (work was queued or ended, the lease changed hands) or for a second.
- **Units.** A claimed row is a :class:`Run`. A kind of one unit submits its one unit at once; a
  kind of many has a driver thread that submits units as the work goes
  (:meth:`Run.submit`). Waiting units go to free slots of their pool by team in turn, then by row
  within a team, so the teams share the slots whatever number of rows each runs.
- **Progress and cancel.** A monitor thread writes, twice a second at most, each run's progress
  (:meth:`Run.progress`: what its driver stored plus what its units in flight report, never
  going back), and asks which running rows were asked to cancel (at any replica's route). A cancel
  drops the run's waiting units and sets the cancel events of the slots running its units.
- **Lease.** Taking the lease queues again the rows left running by the previous holder (or by
  this service before it was killed): a crash, counted against ``max_attempts``. Losing it stops
  the claims at once and tells the running rows to stop; they go back to the queue, as at a
  shutdown.
- **Stop** (SIGTERM, as a deploy sends): the running rows are told to stop and go back to the
  queue (a study's stored points kept), a graceful stop that never counts against
  ``max_attempts``; one that does not stop within the bound (a BEM solve is not interrupted) is
  queued again from here. A worker process that dies puts a one-unit row back as a crash (after
  ``max_attempts`` crashes it fails with the reason); a study's driver evaluates the dead chunk
  again, one point per chunk.
- **A failing database** (a full disk) refusing a write: the run stops and its row goes back to
  the queue (a graceful stop), at once or at the dispatcher's next passes once the database takes
  the write; nothing is claimed for a couple of seconds meanwhile. It is never left ``running``
  until a restart, nor failed for good. A stored error never carries SQL (:mod:`errors`).
- A pool of 0 slots keeps its kinds queued (a paused service). The workers die with the service,
  even after a SIGKILL (:mod:`service.jobs.lifeline`).
"""

from __future__ import annotations

import functools
import logging
import threading
import time
from collections import deque
from collections.abc import Callable, Sequence
from concurrent.futures import CancelledError, Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Any

from service.db import Database
from service.jobs import cluster, lifeline, worker
from service.jobs.lease import Lease
from service.jobs.machine import rows
from service.jobs.machine.errors import describe, is_storage_error
from service.jobs.machine.kind import Claim, Kind, Pool
from service.jobs.outcomes import Outcome as Failed
from service.models import JobStatus

log = logging.getLogger("auvsim.jobs")
SHUTDOWN = "shutdown"
LEASE_LOST = "lease-lost"
STORAGE = "storage"
USER = "user"
"""The reason of a user's cancel; the others (:data:`INTERRUPTED`) queue the row again."""
STORAGE_FAILED = "the database could not store the run's results (a full disk?)"
INTERRUPTED = {
    SHUTDOWN: rows.STOPPED,
    LEASE_LOST: "this replica lost the dispatcher lease during the run",
    STORAGE: STORAGE_FAILED,
}
CRASHED = "the worker process running the job died"
STORAGE_PAUSE_S = 2.0
"""How long the dispatcher claims nothing after the database refused a write [s]."""
MONITOR_S = 0.5
"""How often progress is written and cancels are looked up [s]."""


class WorkerDied(Exception):
    """The slot's process died while it ran the unit (killed, out of memory)."""


class Withdrawn(Exception):
    """The unit never started: its run was interrupted first."""


def claim_next(db: Database, kind: Kind, *, idle_teams: bool = False) -> Claim | None:
    """Take a queued row of ``kind`` (:func:`rows.claim`; ``idle_teams``: only of a team running
    none of the table), its payload decoded; None when none is queued. Its ``before_claim`` runs first
    (it concerns queued rows only: with none queued, neither it nor the claim's write runs)."""
    if not rows.any_queued(db, kind.table):
        return None
    if kind.before_claim is not None:
        kind.before_claim(db)
    extra: dict[str, Any] = {"progress": 0.0} if hasattr(kind.table, "progress") else {}
    taken = rows.claim(db, kind.table, kind.payload, idle_teams=idle_teams, **extra)
    if taken is None:
        return None
    return Claim(kind.name, taken.pk, taken.id, taken.team_pk, kind.decode(taken.payload), taken.attempt)


def recover(db: Database, kind: Kind, max_attempts: int) -> dict[str, int]:
    """Queue again the rows of ``kind`` left running by the previous dispatcher (:func:`rows.recover`,
    crashes), and fail those its ``before_claim`` fails; the counts."""
    recovered = rows.recover(db, kind.table, max_attempts, **kind.reset)
    if kind.before_claim is not None:
        recovered["failed"] += kind.before_claim(db)
    return recovered


@dataclass(eq=False)
class Unit:
    """A unit of work on its way to a slot: ``fn(*args)`` in the worker; ``future`` gets its answer."""

    run: Run
    fn: Callable[..., Any]
    args: tuple[Any, ...]
    future: Future[Any] = field(default_factory=Future)


@dataclass(eq=False)
class Slot:
    """One worker process (a one-process pool, or a Dask slot), its cancel event and reported value."""

    executor: ProcessPoolExecutor | cluster.Slot
    cancel: Any
    done: Any
    unit: Unit | None = None
    dead: bool = False


class Run:
    """A claimed row as the machine runs it: what a kind's driver sees.

    ``stored`` / ``total`` are the driver's part of the progress (a study: points stored, points);
    a one-unit run's progress is what its unit reports.
    """

    def __init__(self, runner: Runner, kind: Kind, claim: Claim) -> None:
        self.runner = runner
        self.db = runner.db
        self.kind = kind
        self.claim = claim
        self.waiting: deque[Unit] = deque()
        self.stop_reason: str | None = None
        self.lost = False  # the row was claimed again meanwhile (this run is stale)
        self.stored = 0.0
        self.total = 1.0
        self.slot: int | None = None  # the slot its last unit went to (for the logs)
        self.ended = threading.Event()

    @property
    def slots(self) -> int:
        """Slots of the kind's pool (to size its units)."""
        return len(self.runner.slots(self.kind.pool))

    @property
    def interrupted(self) -> bool:
        return self.stop_reason is not None or self.lost

    def interrupt(self, reason: str) -> None:
        """Stop the run: :data:`USER`, it ends cancelled; any other ``reason``, it is queued again."""
        if self.stop_reason is None:
            self.stop_reason = reason
        self.runner.withdraw(self)

    def lose(self) -> None:
        """The run no longer owns its row (a write under its claim matched nothing): stop storing."""
        log.warning(
            "%s %s: run %d no longer owns the row; stops", self.kind.name, self.claim.id, self.claim.attempt
        )
        self.lost = True
        self.runner.withdraw(self)

    def submit(self, fn: Callable[..., Any], *args: Any) -> Future[Any]:
        """Queue the unit ``fn(*args)``; its future gets the answer, or raises :class:`WorkerDied`
        (the slot's process died under it) or :class:`Withdrawn` (the run was interrupted first)."""
        return self.runner.submit(Unit(self, fn, args))

    def progress(self) -> float:
        """(Stored + reported by the units in flight) / total, at most 1."""
        return min(1.0, (self.stored + self.runner.in_flight(self)) / max(self.total, 1e-12))


class Runner:
    """Runs the queued rows of ``kinds`` in ``db`` on the slots of ``pools`` (or as many tasks at a
    time on ``dask``, a :class:`~service.jobs.cluster.Cluster`) while ``lease`` is held; a row whose
    runs crashed ``max_attempts`` times fails."""

    def __init__(
        self,
        db: Database,
        pools: Sequence[Pool],
        max_attempts: int,
        lease: Lease,
        kinds: Sequence[Kind],
        dask: cluster.Cluster | None = None,
    ) -> None:
        self.db = db
        self.pools = {pool.name: pool for pool in pools}
        self.max_attempts = max_attempts
        self.lease = lease
        self.kinds = {kind.name: kind for kind in kinds}
        lease.watch(acquired=self.recover, changed=self.wake)
        self.dask = dask
        self._context = lifeline.context()
        self._wake = threading.Event()
        self._stopping = threading.Event()
        self._lock = threading.Lock()
        self._threads: list[threading.Thread] = []
        self._slots: dict[str, list[Slot]] = {name: [] for name in self.pools}
        self._runs: list[Run] = []
        self._kind_turn: dict[str, int] = {}  # pool -> the kind whose turn it is to claim
        self._last_team: dict[str, int] = {}  # pool -> the team whose unit went to a slot last
        self._team_turns: dict[tuple[str, int], int] = {}  # (pool, team) -> the turn among its runs
        self._owed: list[Run] = []  # runs the database could not take back yet (a full disk)
        self._paused_until = 0.0

    # -- life cycle -------------------------------------------------------------------------------

    def recover(self) -> dict[str, dict[str, int]]:
        """Queue again the rows left running by the previous holder of the lease; the counts, by kind."""
        counts = {}
        for kind in self.kinds.values():
            recovered = recover(self.db, kind, self.max_attempts)
            if any(recovered.values()):
                plural = kind.name[:-1] + "ies" if kind.name.endswith("y") else kind.name + "s"
                log.warning(
                    "%s of the previous dispatcher: %d queued again, %d failed, %d cancelled",
                    plural,
                    recovered["requeued"],
                    recovered["failed"],
                    recovered["cancelled"],
                )
            counts[kind.name] = recovered
        return counts

    def start(self) -> None:
        """Start the slots (their workers wait, warm, until this replica holds the lease) and threads."""
        if not any(pool.workers for pool in self.pools.values()):
            return
        for pool in self.pools.values():
            self._slots[pool.name] = [self._new_slot(pool) for _ in range(pool.workers)]
        for target, name in ((self._dispatch, "auvsim-dispatch"), (self._monitor, "auvsim-progress")):
            thread = threading.Thread(target=target, name=name, daemon=True)
            thread.start()
            self._threads.append(thread)

    def _new_slot(self, pool: Pool, old: Slot | None = None) -> Slot:
        if self.dask is not None:  # the same shared values, on the scheduler
            flag = cluster.Flag(self.dask.name("cancel"))
            counter = cluster.Counter(self.dask.name("done"))
            return Slot(self.dask.slot(worker.use_slot, (flag, counter), rerun=pool.rerun), flag, counter)
        cancel = old.cancel if old else self._context.Event()
        done = old.done if old else self._context.Value("d", 0.0, lock=False)
        executor = lifeline.spawn_worker(worker.init_worker, worker.ready, cancel, done, start=self._context)
        return Slot(executor, cancel, done)

    def stop(self, timeout_s: float = 10.0) -> None:
        """Take no more rows; tell running ones to stop (queued again, not counted); shut the slots."""
        if not self._threads:
            return
        self._stopping.set()
        self._wake.set()
        self._threads[0].join(timeout=timeout_s)  # the dispatcher: no claim after this
        with self._lock:
            runs = list(self._runs)
        for run in runs:
            run.interrupt(SHUTDOWN)
        deadline = time.monotonic() + timeout_s
        stuck = False
        for run in runs:
            if not run.ended.wait(max(0.0, deadline - time.monotonic())):
                log.warning(
                    "%s %s did not stop within %.0f s at shutdown", run.kind.name, run.claim.id, timeout_s
                )
                self._requeue(run, rows.STOPPED, graceful=True)
                stuck = True
        self._threads[1].join(timeout=timeout_s)
        executors = [slot.executor for slots in self._slots.values() for slot in slots]
        if stuck:  # their processes end with the service (lifeline); not waited for
            for executor in executors:
                executor.shutdown(wait=False, cancel_futures=True)
        else:
            lifeline.shut_down(executors)
        self._slots = {name: [] for name in self.pools}
        self._threads = []

    # -- requests from the routes -----------------------------------------------------------------

    def wake(self) -> None:
        """Work was queued: look for it now."""
        self._wake.set()

    def cancel(self, ident: str) -> None:
        """Stop the run of row ``ident`` if it runs here (the monitor also finds cancels in the database)."""
        with self._lock:
            runs = [run for run in self._runs if run.claim.id == ident]
        for run in runs:
            run.interrupt(USER)

    @property
    def workers(self) -> int:
        """Slots of the first pool (the simulation jobs')."""
        return next(iter(self.pools.values())).workers if self.pools else 0

    @property
    def busy(self) -> int:
        """Slots of the first pool running a unit now."""
        with self._lock:
            return sum(1 for slot in self.slots(next(iter(self.pools), "")) if slot.unit is not None)

    def slots(self, pool: str) -> list[Slot]:
        """The slots of ``pool``."""
        return self._slots.get(pool, [])

    # -- units to slots ---------------------------------------------------------------------------

    def submit(self, unit: Unit) -> Future[Any]:
        """Queue ``unit`` for a slot of its kind's pool (see :meth:`Run.submit`)."""
        with self._lock:
            stopped = unit.run.interrupted  # set before withdraw() takes the lock: no unit slips past it
            if not stopped:
                unit.run.waiting.append(unit)
        if stopped:
            unit.future.set_exception(Withdrawn())
        else:
            self._pump()
        return unit.future

    def withdraw(self, run: Run) -> None:
        """Drop ``run``'s waiting units (their futures raise :class:`Withdrawn`) and stop its running ones."""
        with self._lock:
            dropped = list(run.waiting)
            run.waiting.clear()
            for slot in self.slots(run.kind.pool):
                if slot.unit is not None and slot.unit.run is run:
                    slot.cancel.set()
        for unit in dropped:
            unit.future.set_exception(Withdrawn())

    def in_flight(self, run: Run) -> float:
        """What ``run``'s units in flight report (a job's fraction done, a chunk's points done)."""
        with self._lock:
            return sum(
                float(slot.done.value)
                for slot in self.slots(run.kind.pool)
                if slot.unit is not None and slot.unit.run is run
            )

    def _next_unit(self, pool: str) -> Unit | None:
        """The next waiting unit of ``pool`` (under the lock): the teams in turn, then the team's
        running rows in turn, so a team's share of the slots does not grow with its rows."""
        runs = [run for run in self._runs if run.kind.pool == pool and run.waiting]
        teams = sorted({run.claim.team_pk for run in runs})
        if not teams:
            return None
        team = next((t for t in teams if t > self._last_team.get(pool, -1)), teams[0])
        self._last_team[pool] = team
        mine = [run for run in runs if run.claim.team_pk == team]
        turn = self._team_turns.get((pool, team), 0)
        self._team_turns[(pool, team)] = turn + 1
        return mine[turn % len(mine)].waiting.popleft()

    def _pump(self) -> None:
        """Give waiting units to free slots (the done callbacks are added outside the lock: a task
        that has already ended runs its callback at once, which takes the lock)."""
        started: list[tuple[Slot, Unit, Future[Any]]] = []
        with self._lock:
            for pool, slots in self._slots.items():
                while True:
                    free = [i for i, slot in enumerate(slots) if slot.unit is None and not slot.dead]
                    unit = self._next_unit(pool) if free else None
                    if unit is None:
                        break
                    slot, unit.run.slot = slots[free[0]], free[0]
                    slot.cancel.clear()
                    slot.done.value = 0
                    slot.unit = unit
                    try:
                        task = slot.executor.submit(unit.fn, *unit.args)
                    except Exception:  # its idle worker died, the pool is shut, the cluster is gone
                        slot.unit, slot.dead = None, True
                        unit.run.waiting.appendleft(unit)
                        self._wake.set()  # the dispatcher replaces it
                        continue
                    started.append((slot, unit, task))
        for slot, unit, task in started:
            task.add_done_callback(functools.partial(self._unit_done, slot, unit))

    def _unit_done(self, slot: Slot, unit: Unit, task: Future[Any]) -> None:
        failure = None if task.cancelled() else task.exception()
        died = isinstance(failure, BrokenProcessPool)  # its process died (killed, out of memory)
        with self._lock:  # free and dead at once: no unit goes to a slot whose process is gone
            slot.unit = None
            slot.dead = slot.dead or died
        if died:  # only its unit is lost; the dispatcher replaces the slot
            self._wake.set()
            unit.future.set_exception(WorkerDied())
        elif task.cancelled() or failure is not None:
            unit.future.set_exception(failure or CancelledError())
        else:
            unit.future.set_result(task.result())
        self._pump()

    # -- runs -------------------------------------------------------------------------------------

    def _start(self, kind: Kind, claim: Claim) -> None:
        run = Run(self, kind, claim)
        with self._lock:
            self._runs.append(run)
        if kind.driver is not None:
            name = f"auvsim-{kind.name.split()[0]}-{claim.id[:8]}"
            threading.Thread(target=self._drive, args=(run,), name=name, daemon=True).start()
        else:
            assert kind.unit is not None
            run.submit(kind.unit, claim.id, claim.payload).add_done_callback(
                functools.partial(self._one_done, run)
            )

    def _one_done(self, run: Run, future: Future[Any]) -> None:
        """The unit of a one-unit run has ended: store its outcome, or queue the row again."""
        kind, claim, store = run.kind, run.claim, run.kind.store
        assert store is not None
        outcome: Any = None
        died = False
        try:
            outcome = future.result()
        except WorkerDied:
            died = True
        except Withdrawn:
            pass
        except Exception as exc:  # the outcome could not come back (pickling, …): fail, naming it
            outcome = Failed(
                JobStatus.failed, worker.failure("internal-error", "Job error", describe(exc), 500)
            )
        try:
            if died:
                self._requeue(run, CRASHED, graceful=False)
            elif outcome is None or (outcome.kind is JobStatus.cancelled and run.stop_reason in INTERRUPTED):
                self._requeue(
                    run, INTERRUPTED.get(run.stop_reason or "", "cancelled before it started"), graceful=True
                )
            elif not store(self.db, claim, outcome):
                log.warning(
                    "%s %s: run %d no longer owns the job; result dropped", kind.name, claim.id, claim.attempt
                )
            elif outcome.error is not None and outcome.error.get("status") == 500:  # a bug, not the input
                log.error("%s %s failed: %s", kind.name, claim.id, outcome.error.get("detail"))
        except Exception as exc:
            if is_storage_error(exc):  # a full disk: the job goes back to the queue, not counted
                log.warning("%s %s: could not store its outcome: %s", kind.name, claim.id, describe(exc))
                self._owe(run)
            else:
                log.exception("%s %s: could not store its outcome", kind.name, claim.id)
        finally:
            self._forget(run)

    def _drive(self, run: Run) -> None:
        """The driver of a many-unit run, in its thread; then the row queued again if it was stopped."""
        kind, claim = run.kind, run.claim
        try:
            assert kind.driver is not None
            kind.driver(run)
            if run.stop_reason in INTERRUPTED and not run.lost:
                self._requeue(run, INTERRUPTED[run.stop_reason or ""], graceful=True)
        except Exception as exc:
            if is_storage_error(exc):  # a full disk: stop, and back to the queue once the database takes it
                log.warning(
                    "%s %s: run %d stops, the storage failed: %s",
                    kind.name,
                    claim.id,
                    claim.attempt,
                    describe(exc),
                )
                run.interrupt(STORAGE)
                self._owe(run)
            else:  # a bug of the driver: counted as a crash
                log.exception("%s %s: run %d failed", kind.name, claim.id, claim.attempt)
                self._requeue(run, f"its driver failed: {describe(exc)}", graceful=False)
        finally:
            self._forget(run)

    def _forget(self, run: Run) -> None:
        """``run`` has ended: its slots are free for the others."""
        with self._lock:
            if run in self._runs:
                self._runs.remove(run)
        run.ended.set()
        self._wake.set()

    def _requeue(self, run: Run, why: str, *, graceful: bool) -> None:
        """Put an interrupted run back in the queue and log why, and what became of the row."""
        kind, claim = run.kind, run.claim
        status = rows.requeue(
            self.db,
            kind.table,
            claim.pk,
            claim.attempt,
            why,
            self.max_attempts,
            graceful=graceful,
            **kind.reset,
        )
        log.warning(
            "%s %s: %s (%srun %d; %s); the %s is now %s",
            kind.name,
            claim.id,
            why,
            "" if run.slot is None else f"worker {run.slot}, ",
            claim.attempt,
            "a graceful stop, not counted" if graceful else f"a crash, at most {self.max_attempts}",
            kind.name.split()[-1],
            status.value if status else "run by another claim",
        )

    def _owe(self, run: Run) -> None:
        """The database refused a write of ``run``: queue it again (a graceful stop) now, or at the
        dispatcher's next passes until the database takes it; no claim for :data:`STORAGE_PAUSE_S`."""
        with self._lock:
            self._owed.append(run)
            self._paused_until = time.monotonic() + STORAGE_PAUSE_S
        self.settle_owed()

    def settle_owed(self) -> None:
        """Queue again the runs whose write the database refused (:meth:`_owe`), those it takes."""
        with self._lock:
            owed, self._owed = self._owed, []
        for run in owed:
            try:
                self._requeue(run, STORAGE_FAILED, graceful=True)
            except Exception as exc:
                if not is_storage_error(exc):
                    raise
                with self._lock:
                    self._owed.append(run)
                    self._paused_until = time.monotonic() + STORAGE_PAUSE_S

    # -- threads ----------------------------------------------------------------------------------

    def _dispatch(self) -> None:
        while not self._stopping.is_set():
            try:
                self._pass()
            except Exception:
                log.exception("job dispatcher error")
            self._wake.wait(timeout=1.0)
            self._wake.clear()

    def _pass(self) -> None:
        self._replace_dead()
        self.settle_owed()
        if time.monotonic() < self._paused_until:  # the database failed a moment ago
            return
        if not self.lease.held():
            with self._lock:
                runs = list(self._runs)
            for run in runs:
                run.interrupt(LEASE_LOST)
            return
        if self.dask is not None and not self.dask.available():  # the work waits for the scheduler
            return
        for pool in self.pools:
            while not self._stopping.is_set() and self.lease.held() and self._claim(pool):
                pass

    def _replace_dead(self) -> None:
        for pool, slots in self._slots.items():
            for index, slot in enumerate(slots):
                if slot.dead:
                    slot.executor.shutdown(wait=False, cancel_futures=True)
                    fresh = self._new_slot(self.pools[pool], slot)
                    with self._lock:
                        slots[index] = fresh
                    log.warning(
                        "%s worker %d: its process died; a new worker process is started", pool, index
                    )
        self._pump()

    def _claim(self, pool: str) -> bool:
        """Claim a row of the next kind of ``pool`` in turn that has one queued and room for it;
        whether one was claimed."""
        kinds = [kind for kind in self.kinds.values() if kind.pool == pool]
        with self._lock:
            live = sum(1 for slot in self.slots(pool) if not slot.dead)
            running = [run.kind.name for run in self._runs if run.kind.pool == pool]
        turn = self._kind_turn.get(pool, 0)
        for step in range(len(kinds)):
            kind = kinds[(turn + step) % len(kinds)]
            if kind.at_most is not None and running.count(kind.name) >= kind.at_most:
                continue
            if len(running) >= kind.runs_per_slot * live:
                continue
            claim = claim_next(self.db, kind, idle_teams=len(running) >= live)
            if claim is not None:
                self._kind_turn[pool] = (turn + step + 1) % len(kinds)
                self._start(kind, claim)
                return True
        return False

    def _monitor(self) -> None:
        written: dict[tuple[str, int], float] = {}
        while not self._stopping.wait(MONITOR_S):
            with self._lock:
                runs = list(self._runs)
            try:
                self._forward_cancels(runs)
                latest = {(run.kind.name, run.claim.pk): run.progress() for run in runs}
                for kind in self.kinds.values():
                    changed = {
                        pk: p
                        for (name, pk), p in latest.items()
                        if name == kind.name and p > written.get((name, pk), -1.0) + 1e-4
                    }
                    if changed and hasattr(kind.table, "progress"):
                        rows.write_progress(self.db, kind.table, kind.table.pk, changed)
                written = {key: max(p, written.get(key, 0.0)) for key, p in latest.items()}
            except Exception:
                log.exception("could not store the progress of the running rows")

    def _forward_cancels(self, runs: Sequence[Run]) -> None:
        """Stop the runs whose cancel was asked (at any replica)."""
        for kind in self.kinds.values():
            pks = [run.claim.pk for run in runs if run.kind is kind and run.stop_reason is None]
            if kind.cancellable and pks:
                asked = set(rows.cancels_asked(self.db, kind.table, kind.table.pk, pks))
                for run in runs:
                    if run.kind is kind and run.claim.pk in asked:
                        run.interrupt(USER)
