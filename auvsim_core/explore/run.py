"""``run_study``: a whole study in the library or the CLI, its points on a local process pool."""

from __future__ import annotations

import time
from collections.abc import Callable

from auvsim_core.errors import SimulationCancelled
from auvsim_core.explore.evaluate import PointResult, Progress
from auvsim_core.explore.optimize import optimize
from auvsim_core.explore.pool import PointPool, StudyPoints, default_workers
from auvsim_core.explore.result import StudyResult
from auvsim_core.explore.specs import Optimization, Point
from auvsim_core.explore.study import Study


def run_study(
    study: Study,
    workers: int | None = None,
    chunk_size: int | None = None,
    progress: Progress | None = None,
    should_cancel: Callable[[], bool] | None = None,
) -> StudyResult:
    """Evaluate every point of ``study`` (an optimisation: generation by generation) and gather them.

    Parameters
    ----------
    study : Study
        A study of any kind (``parse_study``).
    workers : int | None
        Worker processes (1: in this process; None: one per CPU, at most one per 25 points of the
        study or of a generation).
    chunk_size : int | None
        Points per task sent to a worker (None: about 4 tasks per worker, at most 50 points each).
    progress : Callable[[int, int], None] | None
        Told ``(done, total)`` as points finish (an optimisation: of ``max_evaluations``).
    should_cancel : Callable[[], bool] | None
        True stops the study within about a second; the result holds the points finished.

    Returns
    -------
    StudyResult
        The points' results in point order, with the kind's table (``tornado()``, ``comparison()``,
        ``optimization``).

    Examples
    --------
    >>> from auvsim_core.explore import parse_study
    >>> study = parse_study({"scenario": {"design": "fig5-myring", "duration_s": 40,
    ...     "maneuver": {"type": "turning"}},
    ...     "axes": [{"path": "maneuver.rudder_deg", "values": [10, 15]}]}, "sweep")
    >>> result = run_study(study, workers=1)
    >>> [round(row["tactical_diameter_m"], 2) for row in result.rows()]
    [20.15, 13.89]
    """
    began = time.perf_counter()
    spec = study.spec
    points = [] if isinstance(spec, Optimization) else study.points()
    n = spec.population if isinstance(spec, Optimization) else len(points)
    workers = default_workers(n) if workers is None else max(1, workers)
    with PointPool(StudyPoints(study), workers, chunk_size) as pool:
        if not isinstance(spec, Optimization):
            results = pool.evaluate(points, progress, should_cancel)
            wall = time.perf_counter() - began
            return StudyResult(study, tuple(results), wall, workers, cancelled=len(results) < len(points))
        done: list[PointResult] = []

        def evaluate_batch(batch: list[Point]) -> list[PointResult]:
            got = pool.evaluate(batch, should_cancel=should_cancel)
            done.extend(got)
            if progress is not None:
                progress(len(done), spec.max_evaluations)
            return got

        try:
            outcome = optimize(study, evaluate_batch)
        except SimulationCancelled:
            return StudyResult(study, tuple(done), time.perf_counter() - began, workers, cancelled=True)
    return StudyResult(study, outcome.results, time.perf_counter() - began, workers, optimization=outcome)
