"""Memory and first-byte time of concurrent trajectory downloads, against a fresh ``auvsim serve``.

python bench/downloads.py [--downloads 8] [--steps 200000] [--format json]

One turning job of ``--steps`` steps with every row kept (the largest the default limit allows),
then ``--downloads`` concurrent downloads of its trajectory while ``/health`` is polled. Prints the
idle and peak resident memory of the server's main process, each download's first-byte and total
time and size, and the ``/health`` latency meanwhile. Loopback only; the server is stopped at the end.
``--save`` writes bench/results/downloads.json, figures of docs/performance.md.
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import sys
import tempfile
import time
from pathlib import Path

import httpx
import record
from load import paper_turning, serve, wait_final


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


async def download(url: str, path: str) -> tuple[float, float, int]:
    began = time.perf_counter()
    first = None
    size = 0
    async with (
        httpx.AsyncClient(base_url=url, timeout=600) as client,
        client.stream("GET", path) as response,
    ):
        response.raise_for_status()
        async for chunk in response.aiter_bytes():
            if first is None:
                first = time.perf_counter() - began
            size += len(chunk)
    return first or 0.0, time.perf_counter() - began, size


async def measure(url: str, pid: int, path: str, n: int) -> dict[str, object]:
    peak = rss_mb(pid)
    health: list[float] = []
    done = asyncio.Event()

    async def watch() -> None:
        nonlocal peak
        async with httpx.AsyncClient(base_url=url, timeout=60) as client:
            while not done.is_set():
                began = time.perf_counter()
                await client.get("/health")
                health.append(time.perf_counter() - began)
                peak = max(peak, rss_mb(pid))
                await asyncio.sleep(0.05)

    watcher = asyncio.create_task(watch())
    results = await asyncio.gather(*(download(url, path) for _ in range(n)))
    done.set()
    await watcher
    return {"peak_mb": peak, "downloads": results, "health": health}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--downloads", type=int, default=8)
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--format", choices=["txt", "csv", "json"], default="json")
    record.add_arguments(parser)
    args = parser.parse_args()
    scenario = paper_turning() | {"duration_s": args.steps * 0.01, "dt_s": 0.01, "output_every": 1}
    with tempfile.TemporaryDirectory(prefix="auvsim-dl-") as folder, serve(Path(folder), workers=1) as server:
        with server.client(timeout=600) as client:
            job = client.post("/jobs", json={"scenario": scenario}).json()
            final = wait_final(client, job["id"])
            assert final["status"] == "succeeded", final
            time.sleep(1.0)  # let the server settle after storing the result
        idle = rss_mb(server.process.pid)
        path = f"/jobs/{job['id']}/trajectory?format={args.format}"
        figures = asyncio.run(measure(server.url, server.process.pid, path, args.downloads))
    downloads = figures["downloads"]
    assert isinstance(downloads, list)
    health = figures["health"]
    assert isinstance(health, list)
    firsts = [d[0] for d in downloads]
    totals = [d[1] for d in downloads]
    peak = figures["peak_mb"]
    assert isinstance(peak, float)
    result = {
        "rows": args.steps + 1,
        "downloads": args.downloads,
        "format": args.format,
        "bytes_each": downloads[0][2],
        "server_rss_mb_idle": round(idle, 1),
        "server_rss_mb_peak": round(peak, 1),
        "first_byte_s": [round(min(firsts), 3), round(max(firsts), 3)],
        "whole_s": [round(min(totals), 2), round(max(totals), 2)],
        "health_requests": len(health),
        "health_median_ms": round(statistics.median(health) * 1000, 1) if health else None,
        "health_max_ms": round(max(health) * 1000, 1) if health else None,
    }
    if record.emit(args, result):
        return 0
    print(
        f"{result['rows']} rows, {args.downloads} concurrent {args.format} downloads "
        f"of {result['bytes_each']} bytes each"
    )
    print(f"server main process: idle {idle:.0f} MB, peak {peak:.0f} MB (+{peak - idle:.0f} MB)")
    print(f"first byte: {min(firsts):.3f}-{max(firsts):.3f} s; whole: {min(totals):.2f}-{max(totals):.2f} s")
    if health:
        print(
            f"/health meanwhile: {len(health)} requests, median {result['health_median_ms']:.1f} ms, "
            f"max {result['health_max_ms']:.0f} ms"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
