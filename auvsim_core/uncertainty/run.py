"""``run_uncertainty``: a whole uncertainty study in the library or the CLI, on a local process pool
(``explore.pool``, the pool of the sweeps)."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from auvsim_core.explore.evaluate import Progress
from auvsim_core.explore.pool import PointPool, default_workers
from auvsim_core.uncertainty.study import UncertaintyStudy
from auvsim_core.uncertainty.summary import summarize


def run_uncertainty(
    study: UncertaintyStudy,
    workers: int | None = None,
    progress: Progress | None = None,
    should_cancel: Callable[[], bool] | None = None,
) -> dict[str, Any]:
    """Evaluate every sample of ``study`` and summarise them.

    Parameters
    ----------
    study : UncertaintyStudy
        The study (``parse_uncertainty_study``).
    workers : int | None
        Worker processes (1: in this process; None: one per CPU, at most one per 25 samples).
    progress : Callable[[int, int], None] | None
        Told ``(done, total)`` as samples finish.
    should_cancel : Callable[[], bool] | None
        True stops within about a second; the result holds the samples finished.

    Returns
    -------
    dict
        :func:`summarize`'s result, with ``wall_time_s`` and ``workers``.
    """
    began = time.perf_counter()
    samples = study.all_samples()
    workers = default_workers(len(samples)) if workers is None else max(1, workers)
    with PointPool(study, workers) as pool:
        results = pool.evaluate(samples, progress, should_cancel)
    return summarize(study, results) | {"wall_time_s": time.perf_counter() - began, "workers": workers}
