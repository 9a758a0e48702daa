"""The physics issue's figures, from the shipped designs: ``python bench/physics.py [--json]``.

- fin lift slopes: the free-fin reading (paper Eq. 27 at the geometric AR) against the hull-mounted
  fin (effective AR = 2 AR, Hoerner & Borst 1985) for every design;
- added mass: strip theory against the end-corrected default (equivalent spheroid, same L and ∇),
  both with the spheroid's Xudot, and the default (its Xudot by ring sources), against the BEM
  reference of ``tests/data/bem_reference.json`` where it has the design;
- body lift: the DARPA SUBOFF bare hull at model scale (L 4.356 m, D 0.508 m) by the slender-body
  default and by Hoerner's constant, against Roddy's (1990) captive-model values;
- cross flow: the hull's yaw moment at the steady state of the shipped 15° turn, integrated along
  the hull against the split Nvv v|v| + Nrr r|r|;
- the shipped turning-in-current scenario: diameters through the water and over the ground.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from auvsim_core import api, library
from auvsim_core.dynamics.model import VehicleModel
from auvsim_core.dynamics.rhs import cross_flow_forces
from auvsim_core.hydro.derivatives import estimate_derivatives
from auvsim_core.maneuvers.scenario import merge_patch

BEM_REFERENCE = Path(__file__).resolve().parents[1] / "tests" / "data" / "bem_reference.json"
TERMS = ("Xudot", "Yvdot", "Nrdot")

# Roddy (1990), DTRC/SHD-1298-08, Table 4, configuration 3 (bare hull, AFF-1), prime on ½ρL²U
# (forces) and ½ρL³U (moments) with L = 4.261 m: Y'v, N'v, Y'r, N'r (transcribed; see docs/physics.md)
RODDY_BARE = {"Yv": -0.005948, "Nv": -0.012795, "Yr": 0.001811, "Nr": -0.001597}
RODDY_L_M = 4.261


def _design(name: str, **hydro: Any) -> Any:
    return api.load_design(merge_patch(library.load("designs", name), {"hydro": hydro}))


def fin_slopes() -> dict[str, dict[str, float]]:
    out = {}
    for name in library.names("designs"):
        free = api.derivatives(_design(name, fin_aspect_ratio_factor=1.0)).fins["rudder"]
        mounted = api.derivatives(_design(name)).fins["rudder"]
        out[name] = {"aspect_ratio": free.aspect_ratio, "free_per_rad": free.lift_slope_per_rad,
                     "mounted_per_rad": mounted.lift_slope_per_rad}  # fmt: skip
    return out


def added_mass() -> dict[str, dict[str, dict[str, float]]]:
    bem = json.loads(BEM_REFERENCE.read_text())["hulls"] if BEM_REFERENCE.exists() else {}
    out = {}
    for name in library.names("designs"):
        rows = {}
        for label, model, axial in (
            ("strip", "strip", "spheroid"),
            ("spheroid", "spheroid", "spheroid"),
            ("default", "spheroid", "ring_sources"),
        ):
            body = api.derivatives(_design(name, added_mass=model, axial_added_mass=axial)).components["body"]
            rows[label] = {t: body[t] for t in TERMS}
        if name in bem:
            rows["bem"] = {t: bem[name]["bem"][t] for t in TERMS}
        out[name] = rows
    return out


def suboff_bare_hull() -> dict[str, dict[str, float]]:
    doc = merge_patch(
        library.load("designs", "suboff-auv"),
        {"hull": {"length_m": 4.356, "diameter_m": 0.508}, "mass": {"mass_kg": None, "zg_m": 0.0},
         "speed_m_s": 3.344, "propeller": {"diameter_m": 0.2}},
    )  # fmt: skip
    doc["fins"] = {"section": "NACA0012", "rudder": None, "stern_plane": None}
    out = {"roddy_1990": dict(RODDY_BARE)}
    for lift in ("slender", "hoerner"):
        design = api.load_design(merge_patch(doc, {"hydro": {"body_lift": lift}}))
        v, rho, length = api.derivatives(design).values, design.fluid.density_kg_m3, RODDY_L_M
        out[lift] = {
            "Yv": v["Yuv"] / (0.5 * rho * length**2),
            "Nv": v["Nuv"] / (0.5 * rho * length**3),
            "Yr": v["Yur"] / (0.5 * rho * length**3),
            "Nr": v["Nur"] / (0.5 * rho * length**4),
        }
    return out


def turn_cross_flow() -> dict[str, float]:
    result = api.simulate(api.parse_scenario(library.load("scenarios", "turning")))
    traj = result.trajectory
    tail = slice(-2000, None)
    vr = float(np.mean(np.tan(np.radians(traj["drift_deg"][tail])) * traj["u_m_s"][tail]))
    r = math.radians(float(np.mean(traj["r_deg_s"][tail])))
    u = float(np.mean(traj["u_m_s"][tail]))
    design = result.scenario.design
    d = estimate_derivatives(design)
    integrated = VehicleModel.from_derivatives(d, design, "integrated")
    nu = np.array([u, vr, 0.0, 0.0, 0.0, r])
    n_int = float(cross_flow_forces(integrated, nu)[5])
    v = d.values
    n_split = v["Nvv"] * vr * abs(vr) + v["Nrr"] * r * abs(r)
    munk = (v["Yvdot"] - v["Xudot"]) * u * vr
    return {"u_m_s": u, "v_m_s": vr, "r_rad_s": r, "integrated_n_m": n_int, "split_n_m": n_split,
            "munk_n_m": munk}  # fmt: skip


def turning_in_current() -> dict[str, float]:
    m = api.simulate(api.parse_scenario(library.load("scenarios", "turning-in-current"))).metrics
    keys = ("tactical_diameter_L", "tactical_diameter_over_ground_L", "steady_turning_diameter_L",
            "steady_turning_diameter_over_ground_L")  # fmt: skip
    return {k: m[k] for k in keys}


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    figures: dict[str, Any] = {
        "fin_slopes": fin_slopes(),
        "added_mass": added_mass(),
        "suboff_bare_hull": suboff_bare_hull(),
        "turn_cross_flow": turn_cross_flow(),
        "turning_in_current": turning_in_current(),
    }
    if args.json:
        print(json.dumps(figures))
        return
    print("| design | AR | C_Lα free fin [1/rad] | C_Lα on the hull [1/rad] |\n|---|---:|---:|---:|")
    for name, f in figures["fin_slopes"].items():
        print(f"| {name} | {f['aspect_ratio']:.3f} | {f['free_per_rad']:.3f} | {f['mounted_per_rad']:.3f} |")
    print(
        "\n| design | model | " + " | ".join(f"−{t} (body)" for t in TERMS) + " |\n|---|---|---:|---:|---:|"
    )
    for name, rows in figures["added_mass"].items():
        for model, row in rows.items():
            print(f"| {name} | {model} | " + " | ".join(f"{-row[t]:.4g}" for t in TERMS) + " |")
    print("\n| SUBOFF bare hull | Y'v | N'v | Y'r | N'r |\n|---|---:|---:|---:|---:|")
    for source, row in figures["suboff_bare_hull"].items():
        print(f"| {source} | " + " | ".join(f"{row[k]:.5f}" for k in ("Yv", "Nv", "Yr", "Nr")) + " |")
    t = figures["turn_cross_flow"]
    print(
        f"\nfig5 steady 15° turn (u {t['u_m_s']:.3f} m/s, v_r {t['v_m_s']:.3f} m/s, "
        f"r {t['r_rad_s']:.4f} rad/s): "
        f"cross-flow yaw moment integrated {t['integrated_n_m']:.3f} N m, split {t['split_n_m']:.3f} N m; "
        f"Munk moment {t['munk_n_m']:.3f} N m"
    )
    c = figures["turning_in_current"]
    print(
        f"turning-in-current: tactical {c['tactical_diameter_L']:.2f} L through the water "
        f"({c['tactical_diameter_over_ground_L']:.2f} L over the ground), "
        f"steady {c['steady_turning_diameter_L']:.2f} L "
        f"({c['steady_turning_diameter_over_ground_L']:.2f} L over the ground)"
    )


if __name__ == "__main__":
    main()
