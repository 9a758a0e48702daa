"""Sweep throughput: ``python bench/sweep.py [--json] [--workers 2] [--output-every 1] [--breakdown]``.

A 1,000-point grid of the Fig. 5 Myring AUV's turning circle: 40 rudder areas (one fin's planform
area, ``design.fins.rudder.area_m2``, 0.004 to 0.016 m² at the design's 0.09 m span, so the chord
grows) × 25 rudder angles (3 to 15 deg), each a 100 s run at dt 0.01 s (10,000 RK4 steps, depth
held by the stern planes), through the library's ``run_study`` on a pool of ``--workers`` processes.

Prints one JSON line (``--json``) or a sentence: points, wall_s (the whole study: the pool's start,
40 distinct designs' derivatives, every run and its metrics), points_per_s, workers, mode and
rss_mb_peak, the process tree's peak resident memory (this process and its children, sampled from
/proc every 50 ms, the tree rescanned every second), and cpu_s, the CPU time of this process and
its workers: on a machine shared with other work the wall time moves with their load, the CPU time
per point much less.
``--breakdown`` adds where one point's time goes, measured in this process. ``--save`` writes
bench/results/sweep.json, figures of docs/performance.md (bench/record.py, bench/report.py).

One function per mode: ``library`` here; a ``service`` mode (posting the same document to a running
service) is added with the service's sweep jobs.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import record

from auvsim_core import api

RUDDER_AREAS = 40
RUDDER_ANGLES = 25


def study_document(output_every: int = 1) -> dict[str, Any]:
    """The benchmark's sweep document (40 × 25 points).

    Parameters
    ----------
    output_every : int
        The scenario's ``output_every`` (1: every row kept, as the metrics of ``auvsim simulate``).

    Returns
    -------
    dict[str, Any]
        The study document.
    """
    return {
        "name": "bench-sweep",
        "scenario": {
            "design": "fig5-myring",
            "speed_m_s": 1.0,
            "initial_depth_m": 5.0,
            "duration_s": 100.0,
            "dt_s": 0.01,
            "output_every": output_every,
            "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 5.0, "hold_depth": True},
        },
        "axes": [
            {"path": "design.fins.rudder.area_m2", "start": 0.004, "stop": 0.016, "num": RUDDER_AREAS},
            {"path": "maneuver.rudder_deg", "start": 3.0, "stop": 15.0, "num": RUDDER_ANGLES},
        ],
        "mode": "grid",
    }


class TreeMemory(threading.Thread):
    """Samples the resident memory of this process and its descendants every ``period_s``.

    The descendants are found by a scan of /proc every ``rescan_s`` (a scan costs milliseconds;
    reading a known process's status, microseconds), so that sampling does not load the machine
    it measures.
    """

    def __init__(self, period_s: float = 0.05, rescan_s: float = 1.0) -> None:
        super().__init__(daemon=True)
        self.period_s, self.rescan_s = period_s, rescan_s
        self.peak_kb = 0
        self._halt = threading.Event()

    def run(self) -> None:
        pids: list[int] = []
        scanned = -float("inf")
        while not self._halt.is_set():
            if time.monotonic() - scanned >= self.rescan_s:
                pids, scanned = _tree(os.getpid()), time.monotonic()
            self.peak_kb = max(self.peak_kb, sum(_rss_kb(pid) for pid in pids))
            self._halt.wait(self.period_s)

    def stop(self) -> float:
        """Stop sampling; the peak in MB."""
        self._halt.set()
        self.join()
        return self.peak_kb / 1024.0


def _tree(root: int) -> list[int]:
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            ppid = int(stat.rsplit(")", 1)[1].split()[1])
            children.setdefault(ppid, []).append(int(entry.name))
    out, todo = [], [root]
    while todo:
        pid = todo.pop()
        out.append(pid)
        todo += children.get(pid, [])
    return out


def _rss_kb(pid: int) -> int:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        pass
    return 0


def library_mode(args: argparse.Namespace) -> dict[str, Any]:
    """The sweep through ``api.run_study`` on ``args.workers`` local processes."""
    study = api.parse_study(study_document(args.output_every), "sweep")
    memory = TreeMemory()
    memory.start()
    cpu_before = _cpu_s()
    began = time.perf_counter()
    result = api.run_study(study, workers=args.workers)
    wall = time.perf_counter() - began
    cpu = _cpu_s() - cpu_before
    peak = memory.stop()
    return {
        "points": len(result.points),
        "failed": result.n_failed,
        "wall_s": round(wall, 3),
        "points_per_s": round(len(result.points) / wall, 1),
        "workers": result.workers,
        "mode": "library",
        "rss_mb_peak": round(peak, 1),
        "output_every": args.output_every,
        "cpu_s": round(cpu, 3),
        "cpu_ms_per_point": round(1e3 * cpu / len(result.points), 2),
    }


def _cpu_s() -> float:
    """CPU seconds (user + system) of this process and its reaped children (the pool's workers)."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


MODES: dict[str, Callable[[argparse.Namespace], dict[str, Any]]] = {"library": library_mode}


def breakdown(output_every: int, n: int = 50) -> dict[str, float]:
    """Where one point's time goes, in this process, over ``n`` points of distinct designs [ms].

    Each stage's median and its fastest (``_min``): on a shared machine the fastest is the closest
    to what an idle core does. ``metrics`` is what a sweep's point pays after its run: the columns
    the metrics read, computed from the kernel's rows, and the metrics; ``trajectory`` is the whole
    27-column table, which only a kept or drawn run builds. The whole point, ``evaluate_ms``, is
    ``api.evaluate_points`` of one point whose design is already cached (its derivatives and model
    are computed once per design).
    """
    import pickle

    from auvsim_core.design import parse_design
    from auvsim_core.dynamics.integrate import integrate_run
    from auvsim_core.dynamics.model import VehicleModel
    from auvsim_core.explore.evaluate import canonical
    from auvsim_core.hydro.derivatives import estimate_derivatives
    from auvsim_core.maneuvers.scenario import parse_scenario
    from auvsim_core.metrics import compute_metrics
    from auvsim_core.simulation.runner import Run, RunColumns, initial_state

    study = api.parse_study(study_document(output_every), "sweep")
    points = study.points()[:: len(study.points()) // n][:n]
    api.evaluate_points(study, points[:1])  # the kernel loaded
    spent: dict[str, list[float]] = {
        key: [] for key in ("document_and_parse", "derivatives_and_model", "kernel", "metrics", "trajectory")
    }
    for point in points:
        t0 = time.perf_counter()
        scenario = parse_scenario(study.scenario_document(point.assignments))
        canonical(scenario.design.document)
        t1 = time.perf_counter()
        design = parse_design(scenario.design.document)
        model = VehicleModel.from_derivatives(estimate_derivatives(design), design, scenario.cross_flow)
        t2 = time.perf_counter()
        n_rps = model.trim_rps(scenario.speed_m_s)
        y0, table = initial_state(scenario), scenario.current.table()
        outcome = integrate_run(
            model, scenario.plan(), y0, scenario.n_steps, scenario.dt_s, scenario.output_every, n_rps, table,
            speed_scale_m_s=scenario.speed_m_s,
        )  # fmt: skip
        t3 = time.perf_counter()
        compute_metrics(
            Run(scenario, RunColumns(outcome.rows, n_rps, {}, scenario.current), {"length_m": model.length_m})
        )
        t4 = time.perf_counter()
        RunColumns(outcome.rows, n_rps, {}, scenario.current).trajectory()
        t5 = time.perf_counter()
        for key, dt in zip(spent, (t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4), strict=True):
            spent[key].append(dt)
    whole = []
    for point in points:
        t0 = time.perf_counter()
        api.evaluate_points(study, [point])
        whole.append(time.perf_counter() - t0)
    spent["evaluate"] = whole
    out: dict[str, float] = {}
    for key, times in spent.items():
        out[f"{key}_ms"] = round(1e3 * statistics.median(times), 3)
        out[f"{key}_min_ms"] = round(1e3 * min(times), 3)
    results = api.evaluate_points(study, points[:10])
    out["result_pickle_bytes"] = round(sum(len(pickle.dumps(r)) for r in results) / len(results))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--json", action="store_true", help="print the figures as one JSON line")
    parser.add_argument("--mode", choices=list(MODES), default="library")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--output-every", type=int, default=1, help="the runs' output_every (default 1)")
    parser.add_argument("--breakdown", action="store_true", help="add a per-point time breakdown")
    record.add_arguments(parser, json_option=False)
    args = parser.parse_args()
    figures = MODES[args.mode](args)
    if args.breakdown:
        figures["breakdown"] = breakdown(args.output_every)
    figures["machine"] = record.one_line_machine()
    if record.emit_line(args, figures):
        return
    print(
        f"{figures['points']} points ({figures['failed']} failed) in {figures['wall_s']} s: "
        f"{figures['points_per_s']} points/s on {figures['workers']} workers ({figures['mode']}), "
        f"peak RSS of the process tree {figures['rss_mb_peak']} MB; {figures['machine']}"
    )
    if args.breakdown:
        print("one point, in this process [ms]:", json.dumps(figures["breakdown"]))


if __name__ == "__main__":
    main()
