"""Imported by the fork server of the service's children (:func:`service.jobs.lifeline.context`)
before it forks any: the workers' modules, and the compiled simulator loaded from numba's cache, so
that every worker forked from it starts with them in memory (shared, copy-on-write)."""

from __future__ import annotations

import logging
import os

# One unit per worker, one worker per core: BLAS's threads (OpenBLAS starts one per core) only take
# the cores from the other workers. Handing a large product to them (the turn's circle fit over
# 20,000 points, before it summed without BLAS) made a 250 s turn's metrics 13 ms of CPU on a busy
# machine, 2 ms on one thread (``python bench/uncertainty.py``); this stays the guard for any other
# product. Read when numpy loads its BLAS, below; the fork server's children inherit it. A value
# the operator set is kept.
for _threads in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_threads, "1")

from auvsim_core import api  # noqa: E402  (after the BLAS threads are set)
from service.jobs import (  # noqa: E402, F401  (imported to be inherited, after the BLAS threads)
    derivative_worker,
    lifeline,
    study_worker,
    uncertainty_worker,
    worker,
)

lifeline.leave_stop_signals()

try:
    api.warm_up()
except Exception:  # a head start only: an error here would stop the fork server, so each worker tries again
    logging.getLogger("auvsim.jobs").exception("the fork server could not load the simulator")
