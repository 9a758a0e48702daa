"""Uncertainty of the paper's maneuvers: ``python bench/uncertainty.py [--samples 500] [--workers 2]``.

The Fig. 5 Myring AUV (``fig5-myring``) through the paper's three maneuvers (the shipped scenarios
``turning`` (6.1, 250 s), ``depth-change`` (6.2, 150 s) and ``helical`` (6.3, 75 s), dt 0.01 s)
with ``--samples`` Latin-hypercube samples of the default uncertainty model (docs/uncertainty.md):

- first, 20 samples of the turn one by one in a fresh process (``--breakdown``), twice: with
  numpy's BLAS threads as they come (OpenBLAS: one per core) and on one thread, as the service's
  workers run (``service/jobs/preload.py``): the mean CPU time of one sample and of each of its
  stages (the estimate from the design's basis, the stability verdict, the vehicle model, the
  compiled run, its metrics, the fan's rows);
- the turn posted to ``POST /uncertainties`` of a real ``auvsim serve`` (the API tests' harness,
  ``tests/api_support.py``, a fresh data folder, ``--workers`` study worker processes): ``wall_s``
  from the POST to ``succeeded`` (polled every 50 ms), after a 16-sample study that warms the workers;
- the turn again, the depth change and the helix here on a local pool of ``--workers`` processes
  (``api.run_uncertainty``), their wall time with the pool's start.

Beside each wall time, the CPU time it took (the service's process tree during the study, from
/proc; a local run's own and its reaped workers'): on a machine shared with other work the wall time
moves with their load, the CPU time per sample much less.

For each: every main metric's median and 5–95 % interval with its Monte-Carlo error and undefined
count, the share stable per plane, and the families that drive the tactical diameter's (the helix's
diameter's, the depth change's rise time's) spread (RBD-FAST first-order indices by family).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

sys.path.insert(0, str(ROOT / "bench"))

from api_support import start_server  # noqa: E402  (the tests' harness, not a package)
from sweep_service import tree_cpu_s  # noqa: E402  (the process tree's CPU time, from /proc)

from auvsim_core import api  # noqa: E402

MAIN = {
    "turning": (
        "tactical_diameter_L",
        "advance_m",
        "transfer_m",
        "steady_turning_diameter_L",
        "speed_loss_fraction",
    ),
    "depth-change": ("rise_time_s", "overshoot_m", "settling_time_s", "max_pitch_deg"),
    "helical": ("helix_diameter_L", "descent_rate_m_s", "max_pitch_deg"),
}
DRIVEN = {"turning": "tactical_diameter_L", "depth-change": "rise_time_s", "helical": "helix_diameter_L"}


def request(scenario: str, samples: int, seed: int = 0) -> dict[str, Any]:
    """The uncertainty request of ``scenario`` with fig5-myring."""
    return {"design": "fig5-myring", "scenario": scenario, "samples": samples, "seed": seed}


def through_service(samples: int, workers: int) -> tuple[dict[str, Any], float, float]:
    """The turn's result, wall time and CPU time through a real service."""
    with tempfile.TemporaryDirectory() as folder:
        server = start_server(Path(folder), AUVSIM_WORKERS="1", AUVSIM_STUDY_WORKERS=str(workers))
        try:
            with server.client(timeout=60.0) as client:
                warm = {**request("turning", 16), "indices": "none"}
                wait(client, client.post("/uncertainties", json=warm).json())
                cpu_before = tree_cpu_s(server.process.pid)
                began = time.perf_counter()
                ended = wait(client, client.post("/uncertainties", json=request("turning", samples)).json())
                wall = time.perf_counter() - began
                cpu_after = tree_cpu_s(server.process.pid)
                cpu = sum(cpu_after.values()) - sum(v for k, v in cpu_before.items() if k in cpu_after)
        finally:
            server.stop()
    if ended["status"] != "succeeded":
        raise SystemExit(f"the service's study ended {ended['status']}: {ended['error']}")
    return ended["result"], wall, cpu


def wait(client: Any, study: dict[str, Any]) -> dict[str, Any]:
    while True:
        now: dict[str, Any] = client.get(study["links"]["self"]).json()
        if now["status"] in ("succeeded", "failed", "cancelled"):
            return now
        time.sleep(0.05)


def _cpu_s() -> float:
    me, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + children.ru_utime + children.ru_stime


def locally(scenario: str, samples: int, workers: int) -> tuple[dict[str, Any], float, float]:
    """A maneuver's result, wall time and CPU time on a local pool."""
    began, cpu = time.perf_counter(), _cpu_s()
    result = api.run_uncertainty(api.parse_uncertainty_study(request(scenario, samples)), workers=workers)
    return result, time.perf_counter() - began, _cpu_s() - cpu


STAGES = ("estimate", "stability", "vehicle_model", "run", "metrics", "fan")


def breakdown(n: int = 20) -> dict[str, float]:
    """The mean CPU time of one sample of the turn in this process, whole and by stage [ms].

    The stages are the calls of ``UncertaintyStudy._run`` one by one, timed apart, on the same
    samples after the whole samples (``whole``).
    """
    import numpy as np

    from auvsim_core.dynamics.model import VehicleModel
    from auvsim_core.hydro.derivatives import EstimationBasis, estimate_derivatives
    from auvsim_core.metrics import compute_metrics
    from auvsim_core.simulation.runner import run
    from auvsim_core.stability import stability
    from auvsim_core.uncertainty.study import fan_series

    study = api.parse_uncertainty_study({**request("turning", n + 1), "indices": "none"})
    samples = study.all_samples()
    study.evaluate(samples[:1])  # the design's first run loads what it needs
    began = time.process_time()
    study.evaluate(samples[1:])
    spent = {"whole": time.process_time() - began} | dict.fromkeys(STAGES, 0.0)
    design, scenario, model = study.designs[0], study.scenarios[0], study.models[0]
    basis = EstimationBasis.of(design)
    for sample in samples[1:]:
        z = np.asarray(sample.z, dtype=float)
        clock = [time.process_time()]
        derivatives = estimate_derivatives(design, factors=model.factors(z), basis=basis)
        clock.append(time.process_time())
        stability(derivatives, design, scenario.speed_m_s)
        clock.append(time.process_time())
        vehicle = VehicleModel.from_derivatives(derivatives, design, scenario.cross_flow)
        clock.append(time.process_time())
        done = run(scenario, model=vehicle)
        clock.append(time.process_time())
        compute_metrics(done)
        clock.append(time.process_time())
        fan_series(done.columns)
        clock.append(time.process_time())
        for key, start, end in zip(STAGES, clock[:-1], clock[1:], strict=True):
            spent[key] += end - start
    return {key: round(1000.0 * value / n, 2) for key, value in spent.items()}


def figures(scenario: str, result: dict[str, Any], wall_s: float, cpu_s: float, where: str) -> dict[str, Any]:
    """The figures of one maneuver."""
    drivers = sorted(result["indices"].get(DRIVEN[scenario]) or [], key=lambda r: -r["first_order"])
    return {
        "scenario": scenario,
        "where": where,
        "samples": result["samples"],
        "wall_s": round(wall_s, 2),
        "cpu_s": round(cpu_s, 2),
        "stable_share": result["stable_share"],
        "metrics": {name: result["metrics"][name] for name in MAIN[scenario] if name in result["metrics"]},
        "drivers_of": DRIVEN[scenario],
        "drivers": [{"family": r["name"], "first_order": round(r["first_order"], 3)} for r in drivers],
    }


def text(rows: list[dict[str, Any]], workers: int) -> str:
    lines = []
    for row in rows:
        share = row["stable_share"]
        lines.append(
            f"{row['scenario']} ({row['where']}, {workers} workers): {row['samples']} samples in "
            f"{row['wall_s']:.1f} s "
            f"({row['cpu_s']:.1f} s of CPU, {1000 * row['cpu_s'] / row['samples']:.0f} ms a sample); "
            f"stable: horizontal {share['horizontal']:.1%}, vertical {share['vertical']:.1%}"
        )
        for name, m in row["metrics"].items():
            if m["median"] is None:
                lines.append(f"  {name}: undefined on all {row['samples']}")
                continue
            lines.append(
                f"  {name}: {m['median']:.4g} (5–95 %: {m['p05']:.4g} … {m['p95']:.4g}; MC error "
                f"{m['mc_error']:.2g}; undefined {m['undefined']})"
            )
        drivers = ", ".join(f"{d['family']} {d['first_order']:.2f}" for d in row["drivers"][:4])
        lines.append(f"  what drives {row['drivers_of']} (RBD-FAST first order): {drivers}")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=500)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--breakdown", action="store_true", help="only one sample's stages, as JSON")
    args = parser.parse_args()
    if args.breakdown:
        print(json.dumps(breakdown()))
        return
    one = {threads: in_process(threads) for threads in ("as numpy starts them", "1")}
    if not args.json:
        for threads, ms in one.items():
            stages = ", ".join(f"{key} {ms[key]:.1f}" for key in STAGES)
            print(
                f"one sample of the turn in a process, BLAS threads {threads}: {ms['whole']:.1f} ms of "
                f"CPU (mean of 20; {stages})",
                flush=True,
            )
    api.warm_up()
    turn, wall, cpu = through_service(args.samples, args.workers)
    rows = [figures("turning", turn, wall, cpu, "service")]
    for scenario in ("turning", "depth-change", "helical"):
        if not args.json:
            print(text(rows[-1:], args.workers), flush=True)
        result, wall, cpu = locally(scenario, args.samples, args.workers)
        rows.append(figures(scenario, result, wall, cpu, "local pool"))
    if args.json:
        print(json.dumps({"maneuvers": rows, "one_turn_sample_cpu_ms": one}))
    else:
        print(text(rows[-1:], args.workers))


def in_process(threads: str) -> dict[str, float]:
    """:func:`breakdown` in a fresh process, ``threads`` its OPENBLAS_NUM_THREADS (a number) or
    numpy's own count."""
    env = {k: v for k, v in os.environ.items() if not k.endswith("_NUM_THREADS")}
    if threads.isdigit():
        env |= {"OPENBLAS_NUM_THREADS": threads, "MKL_NUM_THREADS": threads, "OMP_NUM_THREADS": threads}
    out = subprocess.run(
        [sys.executable, __file__, "--breakdown"], env=env, capture_output=True, text=True, check=True
    )
    ms: dict[str, float] = json.loads(out.stdout)
    return ms


if __name__ == "__main__":  # the local pool's workers are spawned: they import this module
    main()
