"""Simulator speed on one core: ``python bench/simulate.py [--repeats N] [--json] [--save]``.

``--save`` writes bench/results/simulate.json, figures of docs/performance.md (bench/report.py).

- turning_250s_ms: the compiled RK4 run of the demo ``turning`` scenario (250 s, dt = 0.01 s,
  every row kept), warm, the fastest of the repeats [ms] (median and CPU time beside it);
- rhs_eval_us: one right-hand-side evaluation inside a compiled loop, fastest of 5 × 10⁶ [µs];
- cold_start_s: a fresh process importing the core and simulating the same 250 s turn, with
  numba's on-disk cache in place, fastest of 3 [s] (its CPU time beside it;
  ``cold_start_no_cache_s``: with an empty cache, compiling);
- reference_path_ratio: the plain-numpy reference run of the same turn / the compiled run;
- split_250s_ms, integrated_over_split: the same turn with the paper's split cross-flow terms
  (``cross_flow: split``) and the ratio of the default (integrated along 48 + 2 stations) to it,
  measured in the same process, alternating.
"""

from __future__ import annotations

import argparse
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from typing import Any

import numpy as np
import record

from auvsim_core import library
from auvsim_core.dynamics import kernel
from auvsim_core.dynamics.integrate import integrate_run, start_memory
from auvsim_core.dynamics.rhs import reference_run
from auvsim_core.maneuvers.scenario import parse_scenario
from auvsim_core.metrics import compute_metrics
from auvsim_core.simulation.runner import initial_state, run, vehicle_model

FRESH = """
import time
t0 = time.perf_counter()
from auvsim_core import api, library
r = api.simulate(api.parse_scenario(library.load("scenarios", "turning")))
print(time.perf_counter() - t0, len(r.trajectory))
"""


def _fresh_process(env: dict[str, str], repeats: int = 3) -> tuple[float, float]:
    """(wall, CPU) seconds of the fastest of ``repeats`` fresh processes running the turn."""
    best = (math.inf, math.inf)
    for _ in range(repeats):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        begin = time.perf_counter()
        out = subprocess.run(
            [sys.executable, "-c", FRESH], env=env, capture_output=True, text=True, check=True
        )
        wall = time.perf_counter() - begin
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        assert int(out.stdout.split()[1]) == 25_001
        best = min(best, (wall, cpu))
    return best


def measure(repeats: int = 20) -> dict[str, Any]:
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})  # one core
    scenario = parse_scenario(library.load("scenarios", "turning"))
    model = vehicle_model(scenario.design)
    n_rps = model.trim_rps(scenario.speed_m_s)
    plan, y0, table = scenario.plan(), initial_state(scenario), scenario.current.table()

    def fast() -> np.ndarray:
        return integrate_run(model, plan, y0, scenario.n_steps, scenario.dt_s, 1, n_rps, table).rows

    split_model = vehicle_model(scenario.design, "split")

    def split() -> np.ndarray:
        return integrate_run(split_model, plan, y0, scenario.n_steps, scenario.dt_s, 1, n_rps, table).rows

    fast()  # compile or load from the cache
    split()
    times, cpu, split_times = [], [], []
    for _ in range(repeats):
        t, c = time.perf_counter(), time.thread_time()
        rows = fast()
        times.append(time.perf_counter() - t)
        cpu.append(time.thread_time() - c)
        t = time.perf_counter()
        split()
        split_times.append(time.perf_counter() - t)
    # the minimum: the machine is shared, the other runs were interrupted (CPU time shown beside)
    turning_s = min(times)

    full = []
    for _ in range(repeats // 2):
        t = time.perf_counter()
        done = run(scenario, model=model)  # what api.simulate does, the model given:
        compute_metrics(done), done.trajectory  # the metrics and the whole trajectory
        full.append(time.perf_counter() - t)

    arrays = kernel.pack(model, n_rps, table, scenario.dt_s, 1.0)
    state = rows[len(rows) // 2, 1:13].copy()
    kernel.time_rhs(state, 10, arrays)
    n_eval = 1_000_000
    rhs = []
    for _ in range(5):
        t = time.perf_counter()
        kernel.time_rhs(state, n_eval, arrays)
        rhs.append((time.perf_counter() - t) / n_eval * 1e6)
    rhs_us = min(rhs)

    t = time.perf_counter()
    slow = reference_run(model, plan.arrays(), y0, start_memory(plan, y0, model.max_deflection_rad),
                         scenario.n_steps, scenario.dt_s, 1, n_rps, table)  # fmt: skip
    reference_s = time.perf_counter() - t
    agree = float(np.max(np.abs(slow - rows)))

    env = dict(os.environ)
    cold, cold_cpu = _fresh_process(env)
    with tempfile.TemporaryDirectory() as empty:
        cold_no_cache, _ = _fresh_process({**env, "NUMBA_CACHE_DIR": empty}, repeats=1)

    return {
        "turning_250s_ms": round(turning_s * 1e3, 2),
        "rhs_eval_us": round(rhs_us, 4),
        "cold_start_s": round(cold, 3),
        "reference_path_ratio": round(reference_s / turning_s, 1),
        "split_250s_ms": round(min(split_times) * 1e3, 2),
        "integrated_over_split": round(turning_s / min(split_times), 3),
        "turning_250s_median_ms": round(statistics.median(times) * 1e3, 2),
        "turning_250s_cpu_ms": round(min(cpu) * 1e3, 2),
        "simulate_250s_ms": round(min(full) * 1e3, 1),
        "step_ns": round(turning_s / scenario.n_steps * 1e9, 1),
        "reference_250s_s": round(reference_s, 2),
        "reference_max_abs_difference": agree,
        "cold_start_cpu_s": round(cold_cpu, 3),
        "cold_start_no_cache_s": round(cold_no_cache, 3),
        "repeats": repeats,
    }


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--repeats", type=int, default=20)
    record.add_arguments(parser)
    args = parser.parse_args()
    figures = measure(args.repeats)
    if record.emit(args, figures):
        return
    machine = record.machine()
    print(f"machine: {machine['cpu']}, {machine['logical_cpus']} logical CPUs, Python {machine['python']}")
    print(
        f"250 s turning, dt 0.01, RK4, every row kept (warm):  {figures['turning_250s_ms']:.2f} ms "
        f"(median {figures['turning_250s_median_ms']:.2f}, CPU {figures['turning_250s_cpu_ms']:.2f}; "
        f"{figures['step_ns']:.0f} ns per step)"
    )
    print(f"the same through run() and the metrics:               {figures['simulate_250s_ms']} ms")
    print(
        f"the same with the split cross-flow terms:             {figures['split_250s_ms']:.2f} ms "
        f"(integrated / split = {figures['integrated_over_split']:.2f})"
    )
    print(f"one right-hand-side evaluation:                       {figures['rhs_eval_us']:.3f} us")
    print(
        f"fresh process, first call (numba cache warm):         {figures['cold_start_s']:.2f} s "
        f"(CPU {figures['cold_start_cpu_s']:.2f} s; "
        f"empty cache, compiling: {figures['cold_start_no_cache_s']:.2f} s)"
    )
    print(f"plain-numpy reference path:                           {figures['reference_250s_s']:.2f} s = "
          f"{figures['reference_path_ratio']:.0f} x the compiled path (max |difference| "
          f"{figures['reference_max_abs_difference']:.1e})")  # fmt: skip


if __name__ == "__main__":
    main()
