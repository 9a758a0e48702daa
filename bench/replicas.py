"""Replicas of the service on one PostgreSQL: status reads with one and two replicas, and the time
a job waits when the dispatching replica dies.

python bench/replicas.py [--clients 32] [--seconds 10] [--failovers 3] [--lease-s 6] [--json] [--save]

1. One ``auvsim serve`` on a throwaway PostgreSQL cluster (tests/pg_support.py), one finished job:
   ``GET /jobs/{id}`` from ``--clients`` concurrent keep-alive connections for ``--seconds``;
   requests per second, p50 and p99 latency.
2. A second replica on the same database, the same clients spread over both.
3. ``--failovers`` times: SIGKILL of the replica holding the dispatcher lease (``--lease-s``), a job
   submitted to the survivor at once, and the time from the kill to that job's start (its
   ``started_at``); the killed replica is started again as the standby of the next round.

The servers come from the API tests' harness (tests/api_support.py); everything listens on
127.0.0.1 and is stopped at the end, the cluster removed. ``--json`` prints the record (bench/record.py:
the command, the machine, the figures), ``--save`` writes it to bench/results/replicas.json, figures of
docs/performance.md (bench/report.py); otherwise a summary is printed.
"""

from __future__ import annotations

import argparse
import asyncio
import shutil
import sys
import tempfile
import time
from datetime import datetime
from pathlib import Path
from typing import Any

import record  # first: the machine's load average as the script starts

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))  # the one harness
import api_support
import pg_support
from api_support import Server, wait_final
from load import throughput

SHORT = {
    "design": "fig5-myring",
    "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 1.0, "hold_depth": True},
    "duration_s": 5.0,
}


async def reads(urls: list[str], path: str, clients: int, seconds: float) -> dict[str, float]:
    """GETs of ``path`` for ``seconds`` from ``clients`` keep-alive HTTP/1.1 connections (a lean
    client on asyncio streams: httpx would cost more CPU per request than the servers), spread
    evenly over ``urls``."""
    latencies: list[float] = []
    errors = 0
    deadline = time.perf_counter() + seconds

    async def one_client(url: str) -> None:
        nonlocal errors
        host, port = url.removeprefix("http://").split(":")
        request = f"GET {path} HTTP/1.1\r\nHost: {host}\r\n\r\n".encode()
        reader, writer = await asyncio.open_connection(host, int(port))
        while time.perf_counter() < deadline:
            began = time.perf_counter()
            writer.write(request)
            await writer.drain()
            head = (await reader.readuntil(b"\r\n\r\n")).decode().split("\r\n")
            length = next(int(h.split(":")[1]) for h in head if h.lower().startswith("content-length"))
            await reader.readexactly(length)
            latencies.append(time.perf_counter() - began)
            errors += not head[0].startswith("HTTP/1.1 200")
        writer.close()

    began = time.perf_counter()
    await asyncio.wait_for(
        asyncio.gather(*(one_client(urls[i % len(urls)]) for i in range(clients))), seconds + 60
    )
    wall = time.perf_counter() - began
    return {"replicas": len(urls), "clients": clients, **throughput(latencies, wall, errors)}


def measured(urls: list[str], path: str, clients: int, seconds: float) -> dict[str, float]:
    """:func:`reads` after a second of the same load, not counted (connections, pools, caches)."""
    asyncio.run(reads(urls, path, clients, 1.0))
    return asyncio.run(reads(urls, path, clients, seconds))


def holder_pid(server: Server) -> int | None:
    rows = server.sql("SELECT holder FROM dispatcher_lease WHERE name = 'dispatcher' AND expires_at > now()")
    return int(rows[0][0].rsplit(":", 1)[1]) if rows and rows[0][0] else None


def failover(servers: list[Server], root: Path, settings: dict[str, Any], round_: int) -> float:
    """Kill the holder, submit a job to the other; seconds from the kill to the job's start."""
    api_support.wait_for(lambda: holder_pid(servers[0]) is not None, 60, "a dispatcher")
    holder = next(s for s in servers if s.process.pid == holder_pid(s))
    survivor = next(s for s in servers if s is not holder)
    killed_at = time.time()
    holder.crash()
    with survivor.client() as client:
        job_id = client.post("/jobs", json={"scenario": SHORT}).json()["id"]
        job = wait_final(client, job_id, timeout_s=120)
    if job["status"] != "succeeded":
        raise SystemExit(f"the job after the failover did not succeed: {job}")
    started = datetime.fromisoformat(job["started_at"]).timestamp()
    servers.remove(holder)
    servers.append(api_support.start_server(root / f"again-{round_}", **settings))  # the next standby
    return started - killed_at


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--clients", type=int, default=32)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--failovers", type=int, default=3)
    parser.add_argument("--lease-s", type=int, default=6)
    record.add_arguments(parser)
    args = parser.parse_args(argv)

    cluster = pg_support.start_cluster()
    servers: list[Server] = []
    root = Path(tempfile.mkdtemp(prefix="auvsim-replicas-"))
    try:
        settings: dict[str, Any] = {
            "AUVSIM_DATABASE_URL": cluster.url(cluster.create_database()),
            "AUVSIM_WORKERS": "1",
            "AUVSIM_LEASE_S": str(args.lease_s),
        }
        servers.append(api_support.start_server(root / "a", **settings))
        with servers[0].client() as client:
            job_id = client.post("/jobs", json={"scenario": SHORT}).json()["id"]
            wait_final(client, job_id)
        path = f"/jobs/{job_id}"
        one = measured([servers[0].url], path, args.clients, args.seconds)
        servers.append(api_support.start_server(root / "b", **settings))
        two = measured([s.url for s in servers], path, args.clients, args.seconds)
        waits = [failover(servers, root, settings, i) for i in range(args.failovers)]
        figures: dict[str, Any] = {
            "bench": "replicas",
            "database": "postgresql",
            "status_reads": {"one_replica": one, "two_replicas": two},
            "failover": {
                "lease_s": args.lease_s,
                "kill_to_job_started_s": [round(w, 2) for w in waits],
                "max_s": round(max(waits), 2) if waits else None,
            },
        }
    finally:
        for server in servers:
            server.crash()
        cluster.stop()
        shutil.rmtree(root, ignore_errors=True)
    if record.emit(args, figures):
        return 0
    for label, read in (("one replica", one), ("two replicas", two)):
        print(
            f"GET /jobs/{{id}}, {label}, {read['clients']} clients: {read['requests_per_s']} req/s, "
            f"p50 {read['p50_ms']} ms, p99 {read['p99_ms']} ms, {read['errors']} errors"
        )
    print(f"failover (lease {args.lease_s} s), kill -> job started: {', '.join(f'{w:.2f} s' for w in waits)}")
    machine = record.machine()
    print(
        f"machine: {machine['cpu']}, {machine['logical_cpus']} logical CPUs, "
        f"load average {machine['load_average_1min_at_start']} at the start"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
