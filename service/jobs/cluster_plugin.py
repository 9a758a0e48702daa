"""The worker plugin the service registers on a Dask cluster at connect (:mod:`service.jobs.cluster`)."""

from __future__ import annotations

import asyncio
import logging
from typing import Any

from distributed import WorkerPlugin

from auvsim_core import api

log = logging.getLogger("auvsim.cluster")


class WarmUp(WorkerPlugin):
    """Warm the simulator's compiled
    kernel when the worker starts, off the worker's event loop (its heartbeats go on)."""

    name = "auvsim-warm-up"
    idempotent = True

    async def setup(self, worker: Any) -> None:
        seconds = await asyncio.get_running_loop().run_in_executor(None, warm_up)
        log.info("dask worker %s: simulator warm in %.1f s", worker.address, seconds)


def warm_up() -> float:
    """Load the compiled kernel and import the BEM solver (seconds, once) if it is installed."""
    seconds = api.warm_up()
    try:
        import capytaine  # noqa: F401
    except ImportError:  # the first BEM job reports it
        log.warning("capytaine is not installed on this dask worker: BEM derivative jobs will fail")
    return seconds
