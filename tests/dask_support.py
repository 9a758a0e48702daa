"""A real Dask cluster for the tests: ``dask scheduler`` and two ``dask worker`` processes (one worker
process, one thread each) on loopback, started once per test session (per xdist worker), stopped
at exit. The workers import this checkout's code (``PYTHONPATH``), as the service does."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import suppress
from dataclasses import dataclass
from pathlib import Path

import pytest
from api_support import die_with_this_process, free_port

ROOT = Path(__file__).resolve().parents[1]
DASK = Path(sys.executable).with_name("dask")
START_TIMEOUT_S = 60.0


@dataclass
class DaskCluster:
    """A running scheduler (``address``) and its worker processes (each a nanny and its worker)."""

    address: str
    processes: list[subprocess.Popen[bytes]]
    log_dir: Path

    def worker_pids(self) -> dict[str, int]:
        """The worker processes (not their nannies) by address."""
        from distributed import Client

        with Client(self.address, timeout=30, set_as_default=False) as client:
            return dict(client.run(os.getpid))

    def busy_worker_pid(self, key_prefix: str) -> int | None:
        """A worker process running a task whose key starts with ``key_prefix`` now, if any."""
        from distributed import Client

        with Client(self.address, timeout=30, set_as_default=False) as client:
            pids = dict(client.run(os.getpid))
            for address, keys in client.processing().items():
                if any(str(k).startswith(key_prefix) for k in keys) and address in pids:
                    return int(pids[address])
        return None

    def log(self) -> str:
        return "\n".join(p.read_text() for p in sorted(self.log_dir.glob("*.log")))


# Fewer idle wake-ups of the cluster's processes, none of them what the tests test: no sampling
# profiler (a thread walking every stack each 10 ms, for the dashboard), the event loop's tick
# (20 ms: the watch for a blocked loop) and the resource monitor (0.5 s, the dashboard's charts)
# every second and every 5 s. An idle cluster of a scheduler and two workers took 2.96 s of CPU
# in 30 s with Dask's defaults, 0.84 s with these (/proc, this machine).
QUIET = {
    "DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED": "False",
    "DASK_DISTRIBUTED__ADMIN__TICK__INTERVAL": "1s",
    "DASK_DISTRIBUTED__ADMIN__SYSTEM_MONITOR__INTERVAL": "5s",
}


def env() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if not k.startswith("AUVSIM_")} | {
        "PYTHONPATH": str(ROOT),
        **QUIET,
    }


def start_cluster(log_dir: Path, workers: int = 2, nthreads: int = 1, port: int | None = None) -> DaskCluster:
    """A scheduler on ``port`` (a free one by default) and ``workers`` worker processes of
    ``nthreads`` threads each (the service wants one: ``nthreads`` > 1 only to test its warning)."""
    port = port or free_port()
    address = f"tcp://127.0.0.1:{port}"
    processes: list[subprocess.Popen[bytes]] = []

    def launch(name: str, *args: str) -> None:
        log = (log_dir / f"{name}.log").open("ab")
        process = subprocess.Popen(
            [str(DASK), *args], env=env(), stdout=log, stderr=subprocess.STDOUT, start_new_session=True
        )
        die_with_this_process(process.pid)
        processes.append(process)

    launch("scheduler", "scheduler", "--host", "127.0.0.1", "--port", str(port), "--dashboard-address", ":0")
    for i in range(workers):
        launch(
            f"worker-{i}",
            "worker",
            address,
            "--nworkers",
            "1",
            "--nthreads",
            str(nthreads),
            "--host",
            "127.0.0.1",
            "--dashboard-address",
            ":0",
        )
    cluster = DaskCluster(address, processes, log_dir)
    deadline = time.monotonic() + START_TIMEOUT_S
    while True:
        try:
            if len(cluster.worker_pids()) == workers:
                return cluster
        except OSError:
            pass
        if time.monotonic() > deadline or any(p.poll() is not None for p in processes):
            stop_cluster(cluster)
            raise RuntimeError(f"the dask cluster did not start:\n{cluster.log()}")
        time.sleep(0.3)


def kill_scheduler(cluster: DaskCluster) -> None:
    """SIGKILL of the scheduler; its workers end with it (they are stopped here if not yet)."""
    os.killpg(cluster.processes[0].pid, signal.SIGKILL)
    stop_cluster(cluster)


def restart_cluster(cluster: DaskCluster) -> DaskCluster:
    """A new scheduler on the address of ``cluster`` (killed) and as many workers, as a supervisor
    (systemd, compose's restart policy) would start them again."""
    port = int(cluster.address.rsplit(":", 1)[1])
    return start_cluster(cluster.log_dir, workers=len(cluster.processes) - 1, port=port)


def stop_cluster(cluster: DaskCluster) -> None:
    for process in reversed(cluster.processes):  # workers (and their nannies' children) first
        with suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGTERM)
    for process in cluster.processes:
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            with suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
            process.wait(timeout=10)


@pytest.fixture(scope="session")
def dask_cluster(tmp_path_factory: pytest.TempPathFactory) -> Iterator[DaskCluster]:
    pytest.importorskip("distributed", reason="the cluster extra (pip install .[cluster])")
    cluster = start_cluster(tmp_path_factory.mktemp("dask"))
    try:
        yield cluster
    finally:
        stop_cluster(cluster)
