"""A study's points in chunks on a pool of worker processes, or in this process.

The workers are spawned once per pool (``spawn``: no state inherited by fork), each receives the
study once and warms the compiled kernel and the base design's model in its initializer; a task is a
chunk of points, its answer their :class:`PointResult` list. What the pool evaluates is any
:class:`Evaluable` (a study, through :class:`StudyPoints`; an uncertainty study's samples).
Cancel is a shared event that the workers ask between points and during long runs; the pool asks
the caller's ``should_cancel`` every :data:`POLL_S` seconds while chunks are out, and sets it when
it closes (an exception, Ctrl-C in the parent: the workers ignore SIGINT and stop at their next
point).
"""

from __future__ import annotations

import math
import multiprocessing
import os
import signal
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from types import TracebackType
from typing import Any, Generic, Protocol, TypeVar

from auvsim_core.explore.evaluate import PointResult, Progress, evaluate_points, warm_up
from auvsim_core.explore.specs import Point
from auvsim_core.explore.study import Study

POINTS_PER_WORKER = 25
"""A worker costs about a second to start: fewer points than this per worker run on fewer workers."""

CHUNKS_PER_WORKER = 4
MAX_CHUNK = 50
POLL_S = 0.2
"""How often the pool asks ``should_cancel`` while chunks are out [s]."""

_STUDY: Evaluable[Any, Any] | None = None
_CANCEL: Any = None


class Indexed(Protocol):
    """A result with the index of its point."""

    @property
    def index(self) -> int: ...


P = TypeVar("P")
R = TypeVar("R", bound=Indexed)
P_in = TypeVar("P_in", contravariant=True)
R_out = TypeVar("R_out", bound=Indexed, covariant=True)


class Evaluable(Protocol[P_in, R_out]):
    """What a pool evaluates: units (points, samples) with an ``index``, one result each with its
    ``index``, in the calling process."""

    def evaluate(
        self,
        points: Sequence[P_in],
        should_cancel: Callable[[], bool] | None = None,
        progress: Progress | None = None,
    ) -> Sequence[R_out]:
        """The results of ``points``, evaluated here, in their order.

        Parameters
        ----------
        points : Sequence
            The units to evaluate (each with an ``index``).
        should_cancel : Callable[[], bool] | None
            Asked between units; True stops.
        progress : Callable[[int, int], None] | None
            Told ``(done, len(points))`` after each unit.

        Returns
        -------
        Sequence
            One result per unit finished, with its ``index``.
        """
        ...

    def warm_up(self) -> None:
        """Load what the units need in this process (a worker's first act)."""
        ...


class StudyPoints:
    """A study's points as an :class:`Evaluable` (``evaluate_points``, ``warm_up``).

    Parameters
    ----------
    study : Study
        The study.
    """

    def __init__(self, study: Study) -> None:
        self.study = study

    def evaluate(
        self,
        points: Sequence[Point],
        should_cancel: Callable[[], bool] | None = None,
        progress: Progress | None = None,
    ) -> list[PointResult]:
        """The study's ``evaluate_points``.

        Parameters
        ----------
        points : Sequence[Point]
            Points of the study.
        should_cancel : Callable[[], bool] | None
            Asked between units; True stops.
        progress : Callable[[int, int], None] | None
            Told ``(done, len(points))`` after each unit.

        Returns
        -------
        list[PointResult]
            One result per point finished.
        """
        return evaluate_points(self.study, points, should_cancel, progress)

    def warm_up(self) -> None:
        """``warm_up`` of the study."""
        warm_up(self.study)


def cpu_count() -> int:
    """The CPUs this process may run on.

    Returns
    -------
    int
        At least 1.
    """
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def default_workers(n_points: int) -> int:
    """One worker per CPU, but at most one per :data:`POINTS_PER_WORKER` points (at least 1).

    Parameters
    ----------
    n_points : int
        The points to evaluate (an optimisation: one generation).

    Returns
    -------
    int
        The number of workers.
    """
    return max(1, min(cpu_count(), n_points // POINTS_PER_WORKER))


def chunked(points: Sequence[P], workers: int, chunk_size: int | None = None) -> list[list[P]]:
    """``points`` cut into chunks: ``chunk_size`` each, or about 4 per worker and at most 50.

    Parameters
    ----------
    points : Sequence[Point]
        The points, in order.
    workers : int
        The number of workers.
    chunk_size : int | None
        Points per chunk (None: the default above).

    Returns
    -------
    list[list[Point]]
        The chunks, in order.
    """
    size = chunk_size or min(MAX_CHUNK, math.ceil(len(points) / (CHUNKS_PER_WORKER * workers)))
    size = max(1, size)
    return [list(points[i : i + size]) for i in range(0, len(points), size)]


class PointPool(Generic[P, R]):
    """Evaluates batches of one study's points on ``workers`` processes (1: in this process).

    Parameters
    ----------
    study : Evaluable
        What the batches are points of (a study: :class:`StudyPoints`).
    workers : int
        Worker processes (1: none, the points run in the caller).
    chunk_size : int | None
        Points per task (None: about 4 tasks per worker, at most 50 points each).
    """

    def __init__(self, study: Evaluable[P, R], workers: int = 1, chunk_size: int | None = None) -> None:
        self.study = study
        self.workers = max(1, workers)
        self.chunk_size = chunk_size
        self._executor: ProcessPoolExecutor | None = None
        self._cancel: Any = None
        if self.workers > 1:
            context = multiprocessing.get_context("spawn")
            self._cancel = context.Event()
            self._executor = ProcessPoolExecutor(
                self.workers, mp_context=context, initializer=_start_worker, initargs=(study, self._cancel)
            )

    def __enter__(self) -> PointPool[P, R]:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def close(self) -> None:
        """Stop the workers: pending chunks are dropped, running ones stop at their next point."""
        if self._executor is not None:
            self._cancel.set()
            self._executor.shutdown(wait=True, cancel_futures=True)
            self._executor = None

    def pids(self) -> list[int]:
        """The worker processes' ids (empty in-process), e.g. to sample their memory.

        Returns
        -------
        list[int]
            The live workers' pids.
        """
        processes = getattr(self._executor, "_processes", None) or {}
        return [p.pid for p in processes.values() if p.pid is not None]

    def evaluate(
        self,
        points: Sequence[P],
        progress: Progress | None = None,
        should_cancel: Callable[[], bool] | None = None,
    ) -> list[R]:
        """The results of ``points``, in point order (fewer when cancelled: those finished).

        Parameters
        ----------
        points : Sequence[Point]
            The points of this pool's study.
        progress : Callable[[int, int], None] | None
            Told ``(done, len(points))`` as chunks finish (in-process: after each point).
        should_cancel : Callable[[], bool] | None
            True stops: the workers stop between points and within runs, within about a second.

        Returns
        -------
        list[PointResult]
            The results, sorted by index.
        """
        if self._executor is None:
            return list(self.study.evaluate(points, should_cancel, progress))
        self._cancel.clear()
        pending: dict[Future[list[R]], int] = {
            self._executor.submit(_work, chunk): len(chunk)
            for chunk in chunked(points, self.workers, self.chunk_size)
        }
        results: list[R] = []
        while pending:
            done, _ = wait(pending, timeout=POLL_S, return_when=FIRST_COMPLETED)
            for future in done:
                pending.pop(future)
                results.extend(future.result())
            if done and progress is not None:
                progress(len(results), len(points))
            if pending and should_cancel is not None and should_cancel():
                self._cancel.set()
                for future in pending:
                    future.cancel()
                for future in pending:
                    if not future.cancelled():
                        results.extend(future.result())
                break
        return sorted(results, key=lambda r: r.index)


def _start_worker(study: Evaluable[Any, Any], cancel: Any) -> None:
    global _STUDY, _CANCEL
    _STUDY, _CANCEL = study, cancel
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle: it sets ``cancel``
    study.warm_up()


def _work(points: list[Any]) -> list[Any]:
    assert _STUDY is not None, "the worker was started without its study"
    return list(_STUDY.evaluate(points, _CANCEL.is_set))
