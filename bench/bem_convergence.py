"""Mesh convergence of the BEM added mass (capytaine) on prolate spheroids, against Lamb's exact values.

python bench/bem_convergence.py [--ratios 4 8] [--json] [--save]

For each L/D and mesh (n_axial × n_theta panels): the error of m11, m22 (= m33) and m66 (= m55) against
Lamb (1932, §373) and the wall time of one 6×6 solution. Ends with one JSON line (all the figures).
``--save`` writes bench/results/bem_convergence.json, figures of docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

import record

from auvsim_core.hull.spheroid import ProlateSpheroid
from auvsim_core.hydro.added_mass import lamb_coefficients
from auvsim_core.hydro.bem import bem_added_mass

RHO = 1026.0
DIAMETER_M = 0.2
MESHES = ((20, 16), (40, 32), (80, 64), (160, 64), (80, 128), (160, 128))


def convergence(ratio: float, meshes: tuple[tuple[int, int], ...] = MESHES) -> list[dict[str, Any]]:
    """One row per mesh: panels, time [s] and the relative errors of m11, m22, m66 [-]."""
    hull = ProlateSpheroid(ratio * DIAMETER_M, DIAMETER_M)
    a, b = 0.5 * hull.length_m, 0.5 * DIAMETER_M
    mass = RHO * 4.0 / 3.0 * math.pi * a * b * b
    k1, k2, kprime = lamb_coefficients(ratio)
    exact = {"m11": k1 * mass, "m22": k2 * mass, "m66": kprime * mass * (a * a + b * b) / 5.0}
    rows = []
    for n_axial, n_theta in meshes:
        result = bem_added_mass(hull, a, RHO, n_axial=n_axial, n_theta=n_theta)
        m = result.matrix
        got = {"m11": m[0, 0], "m22": m[1, 1], "m66": m[5, 5]}
        rows.append(
            {
                "length_to_diameter": ratio,
                "n_axial": n_axial,
                "n_theta": n_theta,
                "n_panels": result.n_panels,
                "time_s": result.solve_time_s,
                **{f"err_{k}": float(got[k] / exact[k] - 1.0) for k in exact},
                "asymmetry": result.asymmetry,
            }
        )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ratios", type=float, nargs="+", default=[4.0, 8.0])
    parser.add_argument("--json", action="store_true", help="print only the JSON line")
    record.add_arguments(parser, json_option=False)
    args = parser.parse_args()
    rows = [row for ratio in args.ratios for row in convergence(ratio)]
    if not args.json:
        print("# BEM (capytaine, direct method, unbounded fluid) vs Lamb's prolate spheroid, errors in %")
        head = ("L/D", "n_ax", "n_th", "panels", "time s", "m11", "m22", "m66")
        print("# {:>4} {:>5} {:>5} {:>7} {:>7} {:>8} {:>8} {:>8}".format(*head))
        for r in rows:
            print(
                f"  {r['length_to_diameter']:>4g} {r['n_axial']:>5d} {r['n_theta']:>5d} {r['n_panels']:>7d}"
                f" {r['time_s']:>7.2f} {100 * r['err_m11']:>+8.3f} {100 * r['err_m22']:>+8.3f}"
                f" {100 * r['err_m66']:>+8.3f}"
            )
    figures = {"rho_kg_m3": RHO, "diameter_m": DIAMETER_M, "rows": rows}
    if args.save:
        record.save(record.record(figures))
    print(json.dumps({"bench": "bem_convergence", **figures}))


if __name__ == "__main__":
    main()
