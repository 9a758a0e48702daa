"""CPU and status latency with many open event streams, against a fresh ``auvsim serve``.

python bench/streams.py [--streams 500] [--jobs 50] [--seconds 10] [--requests 200]

``--jobs`` queued jobs (no workers: they stay queued, so their streams stay open), ``--streams``
event streams spread over them (plain asyncio sockets: the load generator costs next to nothing),
then the server's CPU over ``--seconds`` and the latency of ``--requests`` ``GET /jobs/{id}``,
one after the other, with every stream open. Loopback only; the server is stopped at the end.
``--save`` writes bench/results/streams.json, figures of docs/performance.md.
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import httpx
import record
from load import cpu_s, percentile, serve


async def open_stream(host: str, port: int, path: str) -> asyncio.StreamWriter:
    reader, writer = await asyncio.open_connection(host, port)
    writer.write(f"GET {path} HTTP/1.1\r\nHost: {host}\r\nAccept: text/event-stream\r\n\r\n".encode())
    await writer.drain()
    status = await reader.readline()
    if b" 200 " not in status:
        raise SystemExit(f"stream refused: {status!r}")
    return writer


async def measure(
    url: str, pid: int, job_ids: list[str], streams: int, seconds: float, requests: int
) -> dict[str, Any]:
    parsed = urlparse(url)
    assert parsed.hostname is not None and parsed.port is not None
    writers = [
        await open_stream(parsed.hostname, parsed.port, f"/jobs/{job_ids[i % len(job_ids)]}/events")
        for i in range(streams)
    ]
    await asyncio.sleep(1.0)
    cpu0, wall0 = cpu_s(pid), time.monotonic()
    await asyncio.sleep(seconds)
    cpu = (cpu_s(pid) - cpu0) / (time.monotonic() - wall0)
    latencies = []
    async with httpx.AsyncClient(base_url=url, timeout=60) as client:
        for i in range(requests):
            began = time.perf_counter()
            response = await client.get(f"/jobs/{job_ids[i % len(job_ids)]}")
            latencies.append(time.perf_counter() - began)
            response.raise_for_status()
    for writer in writers:
        writer.close()
    return {
        "streams": streams,
        "jobs": len(job_ids),
        "seconds": round(seconds, 1),
        "server_cpu_percent_of_one_core": round(cpu * 100, 1),
        "requests": requests,
        "p50_ms": round(statistics.median(latencies) * 1000, 2),
        "p99_ms": round(percentile(latencies, 0.99) * 1000, 2),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--streams", type=int, default=500)
    parser.add_argument("--jobs", type=int, default=50)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--requests", type=int, default=200)
    record.add_arguments(parser)
    args = parser.parse_args()
    scenario = {"design": "fig5-myring", "maneuver": {"type": "straight"}, "duration_s": 5.0}
    with (
        tempfile.TemporaryDirectory(prefix="auvsim-sse-") as folder,
        serve(Path(folder), workers=0) as server,
    ):
        with server.client(timeout=60) as client:
            job_ids = [
                client.post("/jobs", json={"scenario": scenario}).json()["id"] for _ in range(args.jobs)
            ]
        figures = asyncio.run(
            measure(server.url, server.process.pid, job_ids, args.streams, args.seconds, args.requests)
        )
    if record.emit(args, figures):
        return 0
    print(f"{figures['streams']} open event streams over {figures['jobs']} queued jobs")
    print(
        f"server CPU with the streams open: {figures['server_cpu_percent_of_one_core']} % of one core "
        f"(over {figures['seconds']:.0f} s)"
    )
    print(
        f"GET /jobs/{{id}} meanwhile: {figures['requests']} requests, p50 {figures['p50_ms']:.1f} ms, "
        f"p99 {figures['p99_ms']:.1f} ms"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
