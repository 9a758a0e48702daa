"""One dead worker costs one job: of two running jobs only the one whose worker
was killed runs again (attempts 2), the other runs on undisturbed (attempts 1); both end with one
result each, and the lost run and the new worker process are logged."""

from __future__ import annotations

import os
import signal
import sqlite3
import time
from pathlib import Path

import pytest
from api_support import start_server, wait_final, wait_for
from test_api_orphans import descendants
from test_api_restart import SETTINGS, SHORT, cpu_ticks, results, submit

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes

MEDIUM = SHORT | {"duration_s": 10_000.0, "output_every": 1000}  # 1,000,000 steps: seconds of work


def test_one_dead_worker_reruns_only_its_job(tmp_path: Path) -> None:
    server = start_server(tmp_path, **(SETTINGS | {"AUVSIM_WORKERS": "2"}))
    try:
        jobs = [submit(server, MEDIUM) for _ in range(2)]
        with server.client() as client:

            def both_running() -> bool:
                states = [client.get(f"/jobs/{job}").json() for job in jobs]
                return all(s["status"] == "running" and s["progress"] > 0 for s in states)

            wait_for(both_running, 60, "both jobs to run")
            before = {pid: cpu_ticks(pid) for pid in descendants(server.process.pid)}
            time.sleep(0.5)
            busiest = max(before, key=lambda pid: cpu_ticks(pid) - before[pid])  # a worker running a job
            os.kill(busiest, signal.SIGKILL)
            final = {job: wait_final(client, job, timeout_s=180) for job in jobs}
            assert client.get("/health").json()["workers"] == 2
    finally:
        server.stop()
    assert [final[job]["status"] for job in jobs] == ["succeeded", "succeeded"], final
    assert sorted(final[job]["attempts"] for job in jobs) == [1, 2]
    assert all(results(tmp_path, job) == 1 for job in jobs)
    with sqlite3.connect(tmp_path / "auvsim.db") as db:
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    lost = next(job for job in jobs if final[job]["attempts"] == 2)
    log = server.log()
    assert log.count("the worker process running the job died") == 1, log
    assert f"job {lost}: the worker process running the job died" in log
    assert "the job is now queued" in log
    assert "a new worker process is started" in log
