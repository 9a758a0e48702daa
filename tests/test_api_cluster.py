"""Several ``auvsim serve`` replicas on one PostgreSQL database: both serve the API, one dispatches.

Jobs submitted to either replica run once each, on the holder of the dispatcher lease; a replica
follows (event stream), cancels and replays (Idempotency-Key) jobs run by the other; a replica
restarting leaves the running jobs of the dispatcher alone; after a SIGKILL of the dispatcher the
other replica takes over within the lease (plus a moment) and every job ends once; a dispatcher
paused past its lease stops its stale run when it resumes, and stores nothing.
"""

from __future__ import annotations

import json
import os
import signal
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any

import httpx
import pytest
import test_api_studies as studies
from api_support import Server, assert_problem, start_server, wait_final, wait_for
from conftest import design_doc
from dask_support import DaskCluster

pytestmark = pytest.mark.server

LEASE_S = 2
SHORT = {
    "design": "fig5-myring",
    "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 1.0, "hold_depth": True},
    "duration_s": 5.0,
}
MEDIUM = SHORT | {"duration_s": 6_000.0, "output_every": 1000}  # 600,000 steps: about a second
LONG = SHORT | {"duration_s": 60_000.0, "output_every": 1000}  # 6,000,000 steps: about 12 s
DISPATCHING = "runs the jobs now"  # the holder's log line when it takes the lease


@dataclass
class Replicas:
    """Servers on one database (started at once): ``holder`` runs the jobs, ``standby`` waits."""

    root: Path
    settings: dict[str, str]
    started: list[Server]

    def start(self, *names: str) -> list[Server]:
        with ThreadPoolExecutor(len(names)) as pool:
            servers = list(pool.map(lambda name: start_server(self.root / name, **self.settings), names))
        self.started += servers
        return servers

    @property
    def holder(self) -> Server:
        pid = holder_pid(self.started[0])
        return next(s for s in self.started if s.process.pid == pid and s.process.poll() is None)

    @property
    def standby(self) -> Server:
        holder = self.holder
        return next(s for s in self.started[::-1] if s is not holder and s.process.poll() is None)


@contextmanager
def replicas_on(root: Path, db_url: str, **extra: str) -> Iterator[Replicas]:
    """Two replicas on ``db_url`` (and ``extra`` settings); killed at the end (the database is
    dropped after)."""
    settings = {
        "AUVSIM_DATABASE_URL": db_url,
        "AUVSIM_WORKERS": "1",
        "AUVSIM_LEASE_S": str(LEASE_S),
        "AUVSIM_MAX_STEPS_PER_JOB": "6000000",
        **extra,
    }
    pair = Replicas(root, settings, [])
    try:
        pair.start("a", "b")
        yield pair
    finally:
        for server in pair.started:
            server.crash()


@pytest.fixture(scope="module")
def shared(tmp_path_factory: pytest.TempPathFactory, module_pg_url: str) -> Iterator[Replicas]:
    """Two replicas shared by the tests that leave them as they found them."""
    with replicas_on(tmp_path_factory.mktemp("replicas"), module_pg_url) as pair:
        yield pair


def holder_pid(server: Server) -> int | None:
    """The pid of the replica holding the lease now (None: free or expired)."""
    rows = server.sql("SELECT holder FROM dispatcher_lease WHERE name = 'dispatcher' AND expires_at > now()")
    return int(rows[0][0].rsplit(":", 1)[1]) if rows and rows[0][0] else None


def dispatching(server: Server) -> bool:
    """What the replica's log says last of the lease: it runs the jobs."""
    said = [line for line in server.log().splitlines() if line.startswith("dispatcher lease:")]
    return bool(said) and DISPATCHING in said[-1]


def submit(server: Server, scenario: dict[str, Any], **headers: str) -> dict[str, Any]:
    with server.client() as client:
        response = client.post("/jobs", json={"scenario": scenario}, headers=headers)
        assert response.status_code == 202, response.text
        job: dict[str, Any] = response.json()
        return job


def wait_running(server: Server, job_id: str, attempts: int = 1) -> dict[str, Any]:
    """The job once its run ``attempts`` started (running, or already ended: a short run can end
    between two polls); the timeout names the last state seen."""
    seen: dict[str, Any] = {}
    with server.client() as client:

        def started() -> dict[str, Any] | None:
            seen.update(client.get(f"/jobs/{job_id}").json())
            return dict(seen) if seen["attempts"] >= attempts and seen["status"] != "queued" else None

        try:
            found: dict[str, Any] = wait_for(started, 60, f"run {attempts} of job {job_id}", every_s=0.02)
        except AssertionError as exc:
            raise AssertionError(f"{exc}; last seen: {seen}") from None
        return found


def results(server: Server) -> dict[str, int]:
    """Stored results by job id."""
    rows = server.sql(
        "SELECT job.id, count(*) FROM job_result JOIN job ON job.pk = job_result.job_pk GROUP BY job.id"
    )
    return {ident: int(n) for ident, n in rows}


def test_jobs_submitted_to_both_replicas_run_once_on_the_dispatcher(shared: Replicas) -> None:
    a, b = shared.holder, shared.standby
    ids = [submit(server, SHORT)["id"] for _ in range(4) for server in (a, b)]
    with b.client() as client:
        jobs = [wait_final(client, job_id, timeout_s=120) for job_id in ids]
    assert [(job["status"], job["attempts"]) for job in jobs] == [("succeeded", 1)] * len(ids)
    assert {ident: n for ident, n in results(a).items() if ident in ids} == dict.fromkeys(ids, 1)
    assert dispatching(a) and not dispatching(b), (a.log(), b.log())
    with a.client() as at_a, b.client() as at_b:  # a result reads alike at either replica
        assert at_a.get(f"/jobs/{ids[1]}/metrics").json() == at_b.get(f"/jobs/{ids[1]}/metrics").json()


def test_the_compose_topology_as_processes_runs_each_job_and_point_once(
    tmp_path: Path, pg_url: str, dask_cluster: DaskCluster
) -> None:
    """compose.yaml's topology as plain processes: two replicas on one PostgreSQL, their work on a
    Dask scheduler and two workers. Jobs and a sweep submitted to both replicas run once each, on
    the cluster, dispatched by the lease's holder alone."""
    with replicas_on(tmp_path, pg_url, AUVSIM_DASK_SCHEDULER=dask_cluster.address) as pair:
        a, b = pair.holder, pair.standby
        ids = [submit(server, SHORT)["id"] for server in (a, b, a, b)]
        with b.client() as at_b:
            sweep = studies.submit(at_b, "/sweeps", studies.GRID)
            jobs = [wait_final(at_b, job_id, timeout_s=120) for job_id in ids]
            ended = studies.wait_study(at_b, sweep)
        assert [(job["status"], job["attempts"]) for job in jobs] == [("succeeded", 1)] * 4
        assert (ended["status"], ended["n_done"], ended["attempts"]) == ("succeeded", 9, 1)
        assert {ident: n for ident, n in results(a).items() if ident in ids} == dict.fromkeys(ids, 1)
        assert [(n, attempt) for _, n, attempt in studies.point_rows(a, sweep["id"])] == [(1, 1)] * 9
        assert dispatching(a) and not dispatching(b), (a.log(), b.log())
        assert all(f"on the dask cluster {dask_cluster.address}" in s.log() for s in (a, b))


def test_a_design_changed_at_one_replica_has_a_stale_etag_at_the_other(shared: Replicas) -> None:
    a, b = shared.holder, shared.standby
    doc = design_doc("fig5-myring") | {"name": f"replicas-{time.monotonic_ns()}"}
    with a.client() as at_a, b.client() as at_b:
        location = at_a.post("/designs", json=doc).headers["location"]
        longer = doc | {"hull": doc["hull"] | {"length_m": 1.8}}
        assert at_b.put(location, json=longer, headers={"If-Match": '"v1"'}).headers["etag"] == '"v2"'
        stale = assert_problem(at_a.put(location, json=doc, headers={"If-Match": '"v1"'}), 412)
        assert stale["etag"] == '"v2"'  # the version b wrote, read at a
        assert at_a.get(location).json()["document"]["hull"]["length_m"] == 1.8


def test_a_replica_follows_cancels_and_replays_jobs_the_other_runs(shared: Replicas) -> None:
    a, b = shared.holder, shared.standby
    # an event stream at b of a job that a runs: its progress, then its end
    job = submit(b, MEDIUM)
    kinds: list[str] = []
    with httpx.stream("GET", f"{b.url}/jobs/{job['id']}/events", timeout=60) as stream:
        for line in stream.iter_lines():
            if line.startswith("event:"):
                kinds.append(line.split(":", 1)[1].strip())
    assert kinds[-1] == "end" and kinds.count("progress") >= 3, kinds
    with b.client() as client:
        assert client.get(f"/jobs/{job['id']}").json()["status"] == "succeeded"
    # a cancel at b of a job running at a stops it within a pass of a's dispatcher (a second)
    long = submit(a, LONG)
    wait_running(a, long["id"])
    with b.client() as client:
        asked = time.monotonic()
        assert client.post(f"/jobs/{long['id']}/cancel").status_code == 202
        ended = wait_final(client, long["id"], timeout_s=30)
    assert ended["status"] == "cancelled" and ended["progress"] < 1.0
    assert time.monotonic() - asked < 5
    # one Idempotency-Key, sent to both: one job
    key = {"Idempotency-Key": f"cluster-{time.monotonic_ns()}"}
    first, again = submit(a, SHORT, **key), submit(b, SHORT, **key)
    assert again["id"] == first["id"]
    rows = a.sql("SELECT count(*) FROM job WHERE idempotency_key = :key", key=key["Idempotency-Key"])
    assert rows == [(1,)]


def test_a_restarting_replica_leaves_the_dispatchers_running_job_alone(shared: Replicas) -> None:
    a = shared.holder
    job = submit(a, LONG)
    before = wait_running(a, job["id"])
    assert shared.standby.stop() == 0
    (again,) = shared.start(f"again-{len(shared.started)}")  # its start must not re-queue a's job
    with again.client() as client:
        now = client.get(f"/jobs/{job['id']}").json()
        assert client.post(f"/jobs/{job['id']}/cancel").status_code == 202  # done with it
    assert (now["status"], now["attempts"], now["started_at"]) == ("running", 1, before["started_at"])
    assert holder_pid(a) == a.process.pid
    assert "queued again" not in again.log()


def test_the_other_replica_takes_over_after_a_sigkill_and_every_job_ends_once(
    tmp_path: Path, pg_url: str
) -> None:
    with replicas_on(tmp_path, pg_url) as pair:
        failover(pair.holder, pair.standby)


def failover(a: Server, b: Server) -> None:
    job = submit(b, MEDIUM)
    queued = [submit(server, SHORT)["id"] for server in (a, b, a)]  # behind it (one worker)
    wait_running(b, job["id"])
    killed_at = time.time()
    a.crash()  # SIGKILL of the dispatcher and its workers: its job stays "running" in the database
    rerun = wait_running(b, job["id"], attempts=2)
    failover_s = datetime.fromisoformat(rerun["started_at"]).timestamp() - killed_at
    # the lease ends at most LEASE_S after a's last renewal; b takes it then and claims at once
    assert failover_s <= LEASE_S + 1.0, failover_s
    assert holder_pid(b) == b.process.pid
    with b.client() as client:
        ended = [wait_final(client, ident, timeout_s=120) for ident in (job["id"], *queued)]
    assert [e["status"] for e in ended] == ["succeeded"] * 4
    assert [e["attempts"] for e in ended] == [2, 1, 1, 1]
    assert results(b) == dict.fromkeys([job["id"], *queued], 1)
    assert "jobs of the previous dispatcher: 1 queued again" in b.log(), b.log()
    print(json.dumps({"failover_s": round(failover_s, 2), "lease_s": LEASE_S}))


def test_a_dispatcher_cut_off_past_its_lease_stops_its_run_and_stores_nothing(shared: Replicas) -> None:
    """SIGSTOP of the holder and its workers (a paused VM, a long GC, a network cut) for longer than
    the lease: the other replica takes over and runs the job again; once the first one resumes, it
    knows its lease ran out, stops its stale run (and is the standby now), its result never stored."""
    a, b = shared.holder, shared.standby
    job = submit(b, MEDIUM)
    wait_running(a, job["id"])
    os.killpg(a.process.pid, signal.SIGSTOP)
    try:
        wait_running(b, job["id"], attempts=2)  # b's recovery and claim
    finally:
        os.killpg(a.process.pid, signal.SIGCONT)
    with b.client() as client:
        ended = wait_final(client, job["id"], timeout_s=120)
    assert (ended["status"], ended["attempts"]) == ("succeeded", 2)
    stale = f"job {job['id']}: this replica lost the dispatcher lease during the run"
    wait_for(lambda: stale in a.log(), 30, "a's stale run to stop")
    assert results(b)[job["id"]] == 1
    assert holder_pid(a) == b.process.pid
