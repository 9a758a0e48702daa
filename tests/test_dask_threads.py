"""The service expects one thread per Dask worker process (``dask worker --nthreads 1``): at connect,
``service.jobs.cluster.Cluster`` reads the workers' thread counts from the scheduler and logs a
warning naming each worker with more, and the fix. A real ``dask scheduler`` and ``dask worker``
processes (tests/dask_support.py), one worker of two threads."""

from __future__ import annotations

import logging
from pathlib import Path

import pytest
from dask_support import start_cluster, stop_cluster

pytestmark = pytest.mark.server


def connect_and_close(address: str) -> None:
    from service.jobs.cluster import Cluster

    Cluster(address).close()


def warnings(caplog: pytest.LogCaptureFixture) -> list[str]:
    """The service's warnings about the cluster (not the warm-up plugin's registration, which the
    close interrupts: an error logged by its thread)."""
    return [
        r.getMessage() for r in caplog.records if r.name == "auvsim.cluster" and r.levelno == logging.WARNING
    ]


def test_a_worker_with_two_threads_is_named_in_a_warning_with_the_fix(
    tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    pytest.importorskip("distributed", reason="the cluster extra (pip install .[cluster])")
    cluster = start_cluster(tmp_path, workers=1, nthreads=2)
    try:
        (address,) = cluster.worker_pids()
        with caplog.at_level(logging.WARNING, logger="auvsim.cluster"):
            connect_and_close(cluster.address)
    finally:
        stop_cluster(cluster)
    (warning,) = warnings(caplog)
    assert f"dask worker {address} runs 2 threads" in warning
    assert "`dask worker --nthreads 1`" in warning


def test_workers_of_one_thread_are_not_warned_about(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    pytest.importorskip("distributed", reason="the cluster extra (pip install .[cluster])")
    cluster = start_cluster(tmp_path, workers=2, nthreads=1)
    try:
        with caplog.at_level(logging.WARNING, logger="auvsim.cluster"):
            connect_and_close(cluster.address)
    finally:
        stop_cluster(cluster)
    assert warnings(caplog) == []
