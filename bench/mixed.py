"""Mixed load: concurrent clients reading and submitting for a while, against a fresh ``auvsim serve``.

python bench/mixed.py [--clients 50] [--seconds 60] [--workers 2] [--seed 1]

Each client loops over a random choice of: a job's status, the job list, the design list, one
design, a job's metrics, and a submission of a short job (one in ten). Prints the error count
(transport errors and statuses other than the expected ones), p50 / p99 per route, and the server
main process's resident memory every ten seconds. Loopback only, bounded (clients 1-200,
seconds 1-600); the server is stopped at the end. ``--save`` writes bench/results/mixed.json, figures
of docs/performance.md.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import random
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import httpx
import record
from downloads import rss_mb
from load import percentile, serve, wait_final

SHORT = {"design": "fig5-myring", "maneuver": {"type": "turning", "rudder_deg": 15.0}, "duration_s": 20.0}


async def run(url: str, pid: int, clients: int, seconds: float, seed: int) -> dict[str, Any]:
    with httpx.Client(base_url=url, timeout=60) as setup:
        designs = setup.get("/designs").json()["items"]
        job = setup.post("/jobs", json={"scenario": SHORT}).json()
        wait_final(setup, job["id"])
    routes = {
        "GET /jobs/{id}": ("GET", f"/jobs/{job['id']}", None),
        "GET /jobs": ("GET", "/jobs?limit=20", None),
        "GET /designs": ("GET", "/designs", None),
        "GET /designs/{id}": ("GET", f"/designs/{designs[0]['id']}", None),
        "GET /jobs/{id}/metrics": ("GET", f"/jobs/{job['id']}/metrics", None),
        "POST /jobs": ("POST", "/jobs", {"scenario": SHORT}),
    }
    weights = [3, 2, 2, 2, 1, 1]
    expected = {"POST /jobs": {202, 429}}
    latencies: dict[str, list[float]] = defaultdict(list)
    errors: dict[str, int] = defaultdict(int)
    kinds: dict[str, int] = defaultdict(int)
    memory: list[tuple[float, float]] = []
    began = time.monotonic()
    deadline = began + seconds
    rng = random.Random(seed)

    async def one_client(client: httpx.AsyncClient) -> None:
        while time.monotonic() < deadline:
            name = rng.choices(list(routes), weights)[0]
            method, path, body = routes[name]
            start_s = time.perf_counter()
            try:
                response = await client.request(method, path, json=body)
            except httpx.TransportError as exc:
                errors[name] += 1
                kinds[type(exc).__name__] += 1
                continue
            latencies[name].append(time.perf_counter() - start_s)
            if response.status_code not in expected.get(name, {200}):
                errors[name] += 1
                kinds[f"{response.status_code} {response.headers.get('content-type', '')}"] += 1

    async def watch_memory() -> None:
        while time.monotonic() < deadline:
            memory.append((time.monotonic() - began, rss_mb(pid)))
            await asyncio.sleep(10.0)
        memory.append((time.monotonic() - began, rss_mb(pid)))

    limits = httpx.Limits(max_connections=clients, max_keepalive_connections=clients)
    async with httpx.AsyncClient(base_url=url, limits=limits, timeout=60) as client:
        await asyncio.gather(watch_memory(), *(one_client(client) for _ in range(clients)))
    return {
        "clients": clients,
        "seconds": seconds,
        "requests": sum(len(v) for v in latencies.values()),
        "errors": sum(errors.values()),
        "error_kinds": dict(kinds),
        "routes": {
            name: {
                "requests": len(latencies[name]),
                "p50_ms": round(percentile(latencies[name], 0.5) * 1000, 1),
                "p99_ms": round(percentile(latencies[name], 0.99) * 1000, 1),
                "errors": errors[name],
            }
            for name in routes
            if latencies[name]
        },
        "server_rss_mb": [[round(t), round(mb, 1)] for t, mb in memory],
    }


def show(figures: dict[str, Any]) -> None:
    print(
        f"{figures['clients']} clients for {figures['seconds']:.0f} s: {figures['requests']} requests, "
        f"{figures['errors']} errors",
        figures["error_kinds"],
    )
    for name, r in figures["routes"].items():
        print(
            f"  {name:24s} {r['requests']:6d} requests  p50 {r['p50_ms']:7.1f} ms  "
            f"p99 {r['p99_ms']:7.1f} ms  errors {r['errors']}"
        )
    print(
        "server main process memory: " + ", ".join(f"{t} s {mb:.0f} MB" for t, mb in figures["server_rss_mb"])
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=50)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seed", type=int, default=1)
    record.add_arguments(parser)
    args = parser.parse_args()
    if not (1 <= args.clients <= 200 and 1 <= args.seconds <= 600):
        raise SystemExit("bounded: clients 1-200, seconds 1-600")
    with tempfile.TemporaryDirectory(prefix="auvsim-mixed-") as folder:
        with serve(Path(folder), args.workers, demo=True) as server:
            figures = asyncio.run(run(server.url, server.process.pid, args.clients, args.seconds, args.seed))
        log = server.log().splitlines()
        problems = [line for line in log if "Error" in line or "error" in line]
        figures["workers"] = args.workers
        figures["server_log_lines_naming_an_error"] = len(problems)
        if record.emit(args, figures):
            return 0
        show(figures)
        print(f"server log: {len(log)} lines, {len(problems)} naming an error", *problems[:10], sep="\n  ")
        if os.environ.get("AUVSIM_BENCH_LOG"):
            print("\n".join(log))
    return 0


if __name__ == "__main__":
    sys.exit(main())
