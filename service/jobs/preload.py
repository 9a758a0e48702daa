"""Imported by the fork server of the service's children (:func:`service.jobs.lifeline.context`)
before it forks any: the workers' modules, and the compiled simulator loaded from numba's cache, so
that every worker forked from it starts with them in memory (shared, copy-on-write)."""

from __future__ import annotations

import logging

from auvsim_core import api
from service.jobs import (  # noqa: F401  (imported to be inherited)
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
