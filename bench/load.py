"""Load figures of the web service, against a fresh ``auvsim serve`` on 127.0.0.1 (bounded).

python bench/load.py [--clients 50] [--requests 5000] [--jobs 100] [--workers 2] [--json] [--save]

1. ``GET /jobs/{id}``: ``--requests`` requests from ``--clients`` concurrent httpx clients;
   requests per second, p50 and p99 latency.
2. The paper's turning maneuver (250 s at dt 0.01, 15° rudder; the shipped ``turning`` scenario
   when there is one): time from ``POST /jobs`` to ``succeeded`` and to the txt file downloaded.
3. ``--jobs`` turning jobs submitted at once: wall time until the queue is drained.

The server runs in a temporary data folder and is stopped at the end; nothing leaves loopback.
It is started by the API tests' harness (tests/api_support.py), as every service bench does through
:func:`serve`. ``--save`` writes bench/results/load.json, figures of docs/performance.md.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import statistics
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx
import record

from auvsim_core import library

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))  # the one harness
import api_support
from api_support import Server, running

TIMEOUT_S = 600.0


def paper_turning() -> dict[str, Any]:
    """The paper's turning maneuver (section 6.1, Table 7): Fig. 5 design, 15° rudder, 250 s at 0.01 s."""
    if "turning" in library.names("scenarios"):
        return library.load("scenarios", "turning")
    return {
        "design": "fig5-myring",
        "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 5.0},
        "speed_m_s": 1.0,
        "duration_s": 250.0,
        "dt_s": 0.01,
    }


@contextmanager
def serve(data_dir: Path, workers: int, demo: bool = False) -> Iterator[Server]:
    """A fresh ``auvsim serve`` on ``data_dir`` with ``workers`` processes, ready (``/health``
    answers), stopped at the end; a team may queue 1,000 jobs (the drain submits them at once)."""
    with running(
        data_dir, *(["--demo"] if demo else []), AUVSIM_WORKERS=str(workers), AUVSIM_MAX_JOBS_PER_TEAM="1000"
    ) as server:
        yield server


def wait_final(client: httpx.Client, job_id: str, every_s: float = 0.02) -> dict[str, Any]:
    return api_support.wait_final(client, job_id, TIMEOUT_S, every_s)


def cpu_s(pid: int) -> float:
    """User + system CPU time of process ``pid`` and its reaped children [s] (Linux /proc)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def throughput(latencies: list[float], wall: float, errors: int) -> dict[str, float]:
    """Requests (their ``latencies`` [s]) answered in ``wall`` [s]: counts, rate, p50 and p99 [ms]."""
    return {
        "requests": len(latencies),
        "errors": errors,
        "wall_s": round(wall, 2),
        "requests_per_s": round(len(latencies) / wall, 1),
        "p50_ms": round(1e3 * percentile(latencies, 0.50), 2),
        "p99_ms": round(1e3 * percentile(latencies, 0.99), 2),
    }


def summary(
    latencies: list[float], wall: float, clients: int, errors: int, server_cpu: float
) -> dict[str, float]:
    return {
        "clients": clients,
        **throughput(latencies, wall, errors),
        "server_cpu_ms_per_request": round(1e3 * server_cpu / len(latencies), 2),
    }


async def hammer(url: str, path: str, clients: int, requests: int, pid: int) -> dict[str, float]:
    """``requests`` GETs of ``path`` from ``clients`` concurrent connections (httpx.AsyncClient)."""
    latencies: list[float] = []
    errors = 0
    remaining = requests

    async def one_client(client: httpx.AsyncClient) -> None:
        nonlocal remaining, errors
        while remaining > 0:
            remaining -= 1
            began = time.perf_counter()
            try:
                response = await client.get(path)
            except httpx.TransportError:  # counted, not fatal: the figure says how many
                errors += 1
                continue
            latencies.append(time.perf_counter() - began)
            errors += response.status_code != 200

    limits = httpx.Limits(max_connections=clients, max_keepalive_connections=clients)
    async with httpx.AsyncClient(base_url=url, limits=limits, timeout=60) as client:
        await client.get(path)  # connection warm-up
        began, cpu0 = time.perf_counter(), cpu_s(pid)
        await asyncio.wait_for(asyncio.gather(*(one_client(client) for _ in range(clients))), TIMEOUT_S)
        wall = time.perf_counter() - began
    return summary(latencies, wall, clients, errors, cpu_s(pid) - cpu0)


async def hammer_lean(url: str, path: str, clients: int, requests: int, pid: int) -> dict[str, float]:
    """The same load from a minimal keep-alive HTTP/1.1 client on asyncio streams: httpx costs more
    CPU per request than the server, and both share the machine; this shows the server's own pace."""
    host, port = url.removeprefix("http://").split(":")
    request = f"GET {path} HTTP/1.1\r\nHost: {host}\r\n\r\n".encode()
    latencies: list[float] = []
    errors = 0

    async def one_client(count: int) -> None:
        nonlocal errors
        reader, writer = await asyncio.open_connection(host, int(port))
        for _ in range(count):
            began = time.perf_counter()
            writer.write(request)
            await writer.drain()
            head = await reader.readuntil(b"\r\n\r\n")
            lines = head.decode().split("\r\n")
            length = next(
                int(line.split(":")[1]) for line in lines if line.lower().startswith("content-length")
            )
            await reader.readexactly(length)
            latencies.append(time.perf_counter() - began)
            errors += not lines[0].startswith("HTTP/1.1 200")
        writer.close()

    began, cpu0 = time.perf_counter(), cpu_s(pid)
    shares = [requests // clients + (i < requests % clients) for i in range(clients)]
    await asyncio.wait_for(asyncio.gather(*(one_client(n) for n in shares)), TIMEOUT_S)
    wall = time.perf_counter() - began
    return summary(latencies, wall, clients, errors, cpu_s(pid) - cpu0)


def turning_latency(client: httpx.Client, scenario: dict[str, Any], repeat: int) -> dict[str, float]:
    """POST /jobs → succeeded, and → the txt trajectory downloaded (median of ``repeat``)."""
    to_done, to_txt, run = [], [], []
    for _ in range(repeat):
        began = time.perf_counter()
        job_id = client.post("/jobs", json={"scenario": scenario}).json()["id"]
        job = wait_final(client, job_id, every_s=0.01)
        to_done.append(time.perf_counter() - began)
        if job["status"] != "succeeded":
            raise SystemExit(f"the turning job failed: {job['error']}")
        txt = client.get(f"/jobs/{job_id}/trajectory", params={"format": "txt"})
        to_txt.append(time.perf_counter() - began)
        run.append(job["run_s"])
    return {
        "n_steps": job["n_steps"],
        "txt_bytes": len(txt.content),
        "post_to_succeeded_s": round(statistics.median(to_done), 3),
        "post_to_txt_downloaded_s": round(statistics.median(to_txt), 3),
        "run_s_in_worker": round(statistics.median(run), 3),
        "repeat": repeat,
    }


def drain(client: httpx.Client, scenario: dict[str, Any], jobs: int) -> dict[str, float]:
    """Submit ``jobs`` at once; wall time until every one has ended."""
    began = time.perf_counter()
    ids = [client.post("/jobs", json={"scenario": scenario}).json()["id"] for _ in range(jobs)]
    submitted = time.perf_counter() - began
    statuses = [wait_final(client, job_id, every_s=0.1)["status"] for job_id in ids]
    wall = time.perf_counter() - began
    return {
        "jobs": jobs,
        "submit_s": round(submitted, 2),
        "drained_s": round(wall, 2),
        "jobs_per_s": round(jobs / wall, 2),
        "succeeded": statuses.count("succeeded"),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--clients", type=int, default=50)
    parser.add_argument("--requests", type=int, default=5000)
    parser.add_argument("--jobs", type=int, default=100)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=5, help="turning jobs timed one after the other")
    record.add_arguments(parser)
    args = parser.parse_args()
    if not (1 <= args.clients <= 200 and 1 <= args.requests <= 50_000 and 1 <= args.jobs <= 500):
        raise SystemExit("bounded: clients 1-200, requests 1-50000, jobs 1-500")
    scenario = paper_turning()
    with tempfile.TemporaryDirectory(prefix="auvsim-load-") as tmp, serve(Path(tmp), args.workers) as server:
        url, pid = server.url, server.process.pid
        with server.client(timeout=60) as client:
            turning = turning_latency(client, scenario, args.repeat)
            short = scenario | {"duration_s": 10.0}
            probe = client.post("/jobs", json={"scenario": short}).json()["id"]
            wait_final(client, probe)
            reads = asyncio.run(hammer(url, f"/jobs/{probe}", args.clients, args.requests, pid))
            lean = asyncio.run(hammer_lean(url, f"/jobs/{probe}", args.clients, args.requests, pid))
            drained = drain(client, scenario, args.jobs)
    figures = {
        "workers": args.workers,
        "get_job": reads,
        "get_job_lean_client": lean,
        "turning_250s": turning,
        "drain": drained,
    }
    if record.emit(args, figures):
        return 0
    machine = record.machine()
    print(
        f"machine: {machine['cpu']}, {machine['logical_cpus']} logical CPUs, Python {machine['python']}; "
        f"service: {args.workers} worker processes, SQLite"
    )
    for label, load in (("httpx.AsyncClient", reads), ("minimal asyncio client", lean)):
        print(
            f"GET /jobs/{{id}} ({label}): {load['requests']} requests, {load['clients']} concurrent "
            f"clients: {load['requests_per_s']} req/s, p50 {load['p50_ms']} ms, p99 {load['p99_ms']} ms, "
            f"{load['errors']} errors; server CPU {load['server_cpu_ms_per_request']} ms per request"
        )
    print(
        f"turning maneuver ({turning['n_steps']} steps): "
        f"POST /jobs -> succeeded {turning['post_to_succeeded_s']} s, "
        f"-> txt downloaded ({turning['txt_bytes']} bytes) {turning['post_to_txt_downloaded_s']} s "
        f"(run in the worker {turning['run_s_in_worker']} s; median of {turning['repeat']})"
    )
    print(
        f"{drained['jobs']} queued turning jobs drained in {drained['drained_s']} s "
        f"({drained['jobs_per_s']} jobs/s; submitting took {drained['submit_s']} s; "
        f"{drained['succeeded']} succeeded)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
