"""Time to compute geometry + derivatives of one design: median of many runs per shipped demo design,
each as for a new hull (the ring sources' per-hull cache emptied before each run); the last line adds
the median for a hull already estimated, as a study that varies anything but the hull estimates.

python bench/derivatives.py [--repeat N] [--json] [--save]

``--save`` writes bench/results/derivatives.json, a figure of docs/performance.md (bench/report.py).
"""

from __future__ import annotations

import argparse
import statistics
import time

import record

from auvsim_core import library
from auvsim_core.design import parse_design
from auvsim_core.hull import hull_geometry
from auvsim_core.hydro import ring_sources
from auvsim_core.hydro.derivatives import estimate_derivatives


def bench(repeat: int, new_hull: bool = True) -> dict[str, dict[str, float]]:
    """Per design and method: median, min and max wall time [ms] of hull_geometry + estimate_derivatives,
    each run as for a new hull (``new_hull``) or for a hull already estimated."""
    out: dict[str, dict[str, float]] = {}
    for name in library.names("designs"):
        for method in ("seed", "prestero"):
            doc = library.load("designs", name)
            doc["method"] = method
            design = parse_design(doc)
            estimate_derivatives(design)  # warm-up
            times = []
            for _ in range(repeat):
                if new_hull:
                    ring_sources.per_unit_density.cache_clear()
                t0 = time.perf_counter()
                estimate_derivatives(design, geometry=hull_geometry(design.hull))
                times.append(time.perf_counter() - t0)
            out[f"{name}/{method}"] = {
                "median_ms": 1e3 * statistics.median(times),
                "min_ms": 1e3 * min(times),
                "max_ms": 1e3 * max(times),
                "runs": float(repeat),
            }
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=200)
    record.add_arguments(parser)
    args = parser.parse_args()
    results = bench(args.repeat)
    overall = statistics.median(r["median_ms"] for r in results.values())
    known = statistics.median(r["median_ms"] for r in bench(args.repeat, new_hull=False).values())
    figures = {
        "repeat": args.repeat,
        "median_of_medians_ms": round(overall, 4),
        "median_of_medians_known_hull_ms": round(known, 4),
        "designs": {k: {m: round(v, 4) for m, v in r.items() if m != "runs"} for k, r in results.items()},
    }
    if record.emit(args, figures):
        return
    print(f"# geometry + derivatives, {args.repeat} runs each (wall time, ms)")
    print(f"# {'design/method':<26} {'median':>8} {'min':>8} {'max':>8}")
    for key, r in results.items():
        print(f"{key:<28} {r['median_ms']:>8.3f} {r['min_ms']:>8.3f} {r['max_ms']:>8.3f}")
    kept = f"a hull already estimated (ring sources kept): {known:.3f} ms"
    print(f"median of medians: {overall:.3f} ms; {kept}")


if __name__ == "__main__":
    main()
