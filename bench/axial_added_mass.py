"""Axial added mass Xudot of the bare hulls by documented methods, against the 3-D BEM, and the cost.

    python bench/axial_added_mass.py [--repeat N]

Reference: tests/data/bem_reference.json (capytaine, 160 x 128 panels, docs/bem.md). Methods, each
an equivalent prolate spheroid with Lamb's k1 (Lamb 1932, §373):

- spheroid(L, V): the hull's length and volume, k1 rho V (``hydro.axial_added_mass = spheroid``
  with ``hydro.added_mass = spheroid``);
- spheroid(L, D): the hull's length and diameter, k1 rho (pi/6) L D^2 (Prestero 2001, after Blevins);
- k1(L/D) rho V: k1 at the geometric L/D times the hull's volume (the paper's seed reading);
- spheroid(D, V): the hull's diameter and volume (the length of the spheroid 6V/(pi D^2)).

And ring sources: the axisymmetric panel method of ``hydro/ring_sources.py`` (Hess & Smith 1966,
the energy by Newman 1977, §4.13; ``hydro.axial_added_mass = ring_sources``, the default), on
n/2 and n bands along the meridian and Richardson's extrapolation of the two; the first table at the
default n (``ring_sources.N_AXIAL``), the second at finer meshes: the largest error on the six hulls
and the median wall time of one hull's extrapolated value (both meshes, meridians included).

The third table: the shipped designs that the reference file does not hold, against the 3-D BEM
solved here on its default mesh (``bem.bem_added_mass``, 80 x 64 panels: m11 within 0.26 % of Lamb's
on a spheroid, docs/bem.md; needs ``pip install .[bem]``).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import statistics
import time
from pathlib import Path

from auvsim_core import library
from auvsim_core.design import parse_design
from auvsim_core.hull.base import Hull
from auvsim_core.hull.geometry import hull_geometry
from auvsim_core.hydro.added_mass import end_corrections, lamb_coefficients
from auvsim_core.hydro.bem import bem_added_mass
from auvsim_core.hydro.ring_sources import N_AXIAL, axial_added_mass

REFERENCE = Path(__file__).resolve().parents[1] / "tests" / "data" / "bem_reference.json"
MESHES = (N_AXIAL, 2 * N_AXIAL, 4 * N_AXIAL, 8 * N_AXIAL)


def reference_hulls() -> list[tuple[str, Hull, float, float]]:
    """(name, hull, ρ [kg/m³], the BEM's m11 [kg]) of each hull of the reference file."""
    out = []
    for name, entry in json.loads(REFERENCE.read_text())["hulls"].items():
        design = parse_design(library.load("designs", entry["design"]))
        hull = design.hull
        if entry.get("hull_length_m") is not None:
            hull = dataclasses.replace(hull, length_m=entry["hull_length_m"])
        out.append((name, hull, design.fluid.density_kg_m3, -entry["bem"]["Xudot"]))
    return out


def other_designs() -> list[tuple[str, Hull, float, float]]:
    """(name, hull, ρ [kg/m³], the BEM's m11, default mesh [kg]) of the shipped designs not in the file."""
    held = {entry["design"] for entry in json.loads(REFERENCE.read_text())["hulls"].values()}
    out = []
    for name in library.names("designs"):
        if name in held:
            continue
        design = parse_design(library.load("designs", name))
        rho, cb = design.fluid.density_kg_m3, hull_geometry(design.hull).cb_from_nose_m
        out.append((name, design.hull, rho, float(bem_added_mass(design.hull, cb, rho).matrix[0, 0])))
    return out


def timed(hull: Hull, rho: float, n_axial: int, repeat: int) -> tuple[tuple[float, float, float], float]:
    """The ring sources' (extrapolated, coarse, fine) m11 [kg] and the median wall time of one [ms]."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = axial_added_mass(hull, rho, n_axial)
        times.append(time.perf_counter() - t0)
    return result, 1e3 * statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20, help="timed runs per hull and mesh")
    args = parser.parse_args()
    hulls = reference_hulls()
    print(
        "| hull | BEM [kg] | spheroid(L, V) (before) | spheroid(L, D) (Prestero) | k1(L/D) ρ∇ (paper) "
        f"| spheroid(D, V) | ring sources ({N_AXIAL // 2}, {N_AXIAL} bands) "
        "| ring sources, extrapolated (default) | time [ms] |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, hull, rho, bem in hulls:
        geo = hull_geometry(hull)
        vol, length, dia = geo.volume_m3, geo.length_m, geo.diameter_m
        length_dv = 6.0 * vol / (math.pi * dia * dia)
        methods = (
            end_corrections(geo)["k1"] * rho * vol,
            lamb_coefficients(length / dia)[0] * rho * math.pi / 6.0 * length * dia * dia,
            lamb_coefficients(length / dia)[0] * rho * vol,
            lamb_coefficients(length_dv / dia)[0] * rho * vol,
        )
        cells = " | ".join(f"{m:.4g} ({m / bem - 1.0:+.0%})" for m in methods)
        (rings, coarse, fine), ms = timed(hull, rho, N_AXIAL, args.repeat)
        mesh = f"{coarse:.4g}, {fine:.4g} ({coarse / bem - 1.0:+.1%}, {fine / bem - 1.0:+.1%})"
        print(
            f"| {name} | {bem:.4g} | {cells} | {mesh} | {rings:.4g} ({rings / bem - 1.0:+.2%}) | {ms:.1f} |"
        )
    print()
    print("| bands (coarse, fine) | largest error, coarse | fine | extrapolated | median time a hull [ms] |")
    print("|---|---:|---:|---:|---:|")
    for n in MESHES:
        rows = [
            (timed(hull, rho, n, max(1, args.repeat // (n // N_AXIAL) ** 2)), bem)
            for _, hull, rho, bem in hulls
        ]
        worst = [max((r[0][i] / bem - 1.0 for r, bem in rows), key=abs) for i in (1, 2, 0)]
        ms = statistics.median(r[1] for r, _ in rows)
        print(f"| {n // 2}, {n} | {worst[0]:+.2%} | {worst[1]:+.2%} | {worst[2]:+.2%} | {ms:.1f} |")
    print()
    print("| design | BEM, 80 x 64 [kg] | spheroid(L, V) (before) | ring sources, extrapolated (default) |")
    print("|---|---:|---:|---:|")
    for name, hull, rho, bem in other_designs():
        geo = hull_geometry(hull)
        spheroid = end_corrections(geo)["k1"] * rho * geo.volume_m3
        rings = axial_added_mass(hull, rho)[0]
        cells = f"{spheroid:.4g} ({spheroid / bem - 1.0:+.0%}) | {rings:.4g} ({rings / bem - 1.0:+.2%})"
        print(f"| {name} | {bem:.4g} | {cells} |")


if __name__ == "__main__":
    main()
