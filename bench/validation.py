"""The validation page: the model against every data set we can cite, before → after.

    python bench/validation.py                   # the tables (Markdown)
    python bench/validation.py --page > docs/validation.md   # the whole page, written from them
    python bench/validation.py --pin             # the PINNED literal of tests/test_validation.py
    python bench/validation.py --pin --update    # ... written into tests/test_validation.py

"before" is the model as it was before this round (:data:`BEFORE`: Hopkins' slender-body lift,
c_d 1.1 with η = 1, no fin–hull interference, no roll damping of the fins, the fins' added mass in
the Munk couple, no propeller torque, the equivalent spheroid's Xudot); "after" the defaults in force.
The data sets:

- DARPA SUBOFF bare hull (AFF-1), captive model (Roddy 1990), at model scale: L 4.356 m, D 0.508 m,
  primes on L_BP = 4.261 m, moments about 2.013 m from the nose (the model's moments about its CB are
  transferred there);
- the Pirajuba AUV, coefficients identified from sea trials (Cardenas et al., as the paper's Table 6
  quotes them; hull shape assumed, docs/pirajuba.md);
- REMUS 100, Prestero's (2001) tables: estimates by another method, not measurements.
"""

from __future__ import annotations

import argparse
import json
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from auvsim_core import api, library
from auvsim_core.hydro.derivatives import Derivatives

TEST_FILE = Path(__file__).resolve().parents[1] / "tests" / "test_validation.py"
BLOCK = re.compile(r"(    # BEGIN PINNED[^\n]*\n)(.*?)(    # END PINNED)", re.S)

BEFORE = {
    "body_lift": "slender",
    "cross_flow_drag": "constant",
    "fin_interference": "none",
    "fin_roll_damping": "none",
    "fin_coupling": "added_mass",
    "propeller_torque": "none",
    "axial_added_mass": "spheroid",
}
"""The ``hydro`` keys that give the model before this change (the defaults of main at a268fe2)."""

# Roddy (1990), DTRC/SHD-1298-08, Table 4, configuration 3 (bare hull, AFF-1), primes on ½ρL²U
# (forces) and ½ρL³U (moments) with L = 4.261 m, moments about 2.013 m from the nose (transcribed
# from a secondary source, as bench/physics.py)
RODDY_AFF1 = {"Yv": -0.005948, "Nv": -0.012795, "Yr": 0.001811, "Nr": -0.001597}
RODDY_L_M, RODDY_REFERENCE_FROM_NOSE_M = 4.261, 2.013
SUBOFF_MODEL = {"length_m": 4.356, "diameter_m": 0.508}
SUBOFF_SPEED_M_S = 3.344  # the speed of bench/physics.py's SUBOFF runs; it moves only c_d(Re_c)

# Cardenas et al., as the paper's Table 6 quotes them (bench/pirajuba_table.py): Y_uv, Y_R (mapped to
# Yur·U at 1 m/s), N_ur, Y_vv, N_vv [kg/m, kg/s, kg m, kg/m, kg]
PIRAJUBA_IDENTIFIED = {"Yuv": -135.0, "YurU": 51.78, "Nur": -41.9, "Yvv": -130.0, "Nvv": -11.25}

# Prestero (2001), Tables 4.2–4.3 and C.3 (tests/reference_vehicles.py): totals about the CB [SI]
PRESTERO_REMUS = {"Yuv": -28.6, "Nuv": -24.0, "Yur": 5.22, "Nur": -2.00, "Yvv": -1310.0, "Nvv": -3.18}
PRESTERO_MASS_KG = 30.48  # Prestero (2001), Table 4.1

LINEAR = ("Yv", "Nv", "Yr", "Nr")


@dataclass(frozen=True)
class Row:
    """One compared figure: its data set, name, unit, the reference and the model before and after."""

    data: str
    name: str
    reference: float
    before: float
    after: float

    @property
    def ratio_before(self) -> float:
        return self.before / self.reference

    @property
    def ratio_after(self) -> float:
        return self.after / self.reference


def _derivatives(doc: Mapping[str, Any], hydro: Mapping[str, Any]) -> Derivatives:
    return api.derivatives(api.load_design(api.merge_patch(dict(doc), {"hydro": dict(hydro)})))


def suboff_document() -> dict[str, Any]:
    """The shipped ``suboff-auv`` at model scale, bare (AFF-1), neutrally buoyant, at the test speed."""
    doc = api.merge_patch(
        library.load("designs", "suboff-auv"),
        {"hull": SUBOFF_MODEL, "mass": {"mass_kg": None, "zg_m": 0.0}, "speed_m_s": SUBOFF_SPEED_M_S,
         "propeller": {"diameter_m": 0.2}},
    )  # fmt: skip
    doc["fins"] = {"section": "NACA0012", "rudder": None, "stern_plane": None}
    return doc


def suboff_primes(d: Derivatives) -> dict[str, float]:
    """Y'v, N'v, Y'r, N'r, Y'vv, N'vv on L_BP about Roddy's reference point, and C'_h there.

    A point x_ref ahead of the CB: N_ref = N − x_ref Y; a rotation about it carries v = −x_ref r at
    the CB, so Y_r,ref = Y_r − x_ref Y_v and N_r,ref = N_r − x_ref (N_v + Y_r) + x_ref² Y_v. The
    index C'_h = Y'v (N'r − m' x'g) − N'v (Y'r − m') with m' = m/(½ρL³) and the CG at the point.
    """
    v, rho, length = d.values, d.propeller.density_kg_m3, RODDY_L_M
    x = d.geometry.cb_from_nose_m - RODDY_REFERENCE_FROM_NOSE_M  # the point from the CB, forward
    yv, nv, yr, nr = v["Yuv"], v["Nuv"], v["Yur"], v["Nur"]
    ref = {"Yv": yv, "Nv": nv - x * yv, "Yr": yr - x * yv, "Nr": nr - x * (nv + yr) + x * x * yv}
    q2, q3, q4 = (0.5 * rho * length**k for k in (2, 3, 4))
    primes = {"Yv": ref["Yv"] / q2, "Nv": ref["Nv"] / q3, "Yr": ref["Yr"] / q3, "Nr": ref["Nr"] / q4}
    primes["Yvv"] = v["Yvv"] / q2
    primes["Nvv"] = (v["Nvv"] - x * v["Yvv"]) / q3
    mass = d.mass_properties.mass_kg / q3
    primes["index"] = index(primes, mass)
    primes["mass"] = mass
    return primes


def index(primes: Mapping[str, float], mass: float) -> float:
    """C'_h = Y'v N'r − N'v (Y'r − m'), the CG at the moment's reference point."""
    return primes["Yv"] * primes["Nr"] - primes["Nv"] * (primes["Yr"] - mass)


def suboff_rows() -> list[Row]:
    doc = suboff_document()
    before, after = (suboff_primes(_derivatives(doc, h)) for h in (BEFORE, {}))
    rows = [Row("SUBOFF AFF-1", f"{k}'", RODDY_AFF1[k], before[k], after[k]) for k in LINEAR]
    measured = index(RODDY_AFF1, after["mass"])
    rows.append(Row("SUBOFF AFF-1", "C'_h", measured, before["index"], after["index"]))
    return rows


def suboff_quadratic() -> dict[str, dict[str, float]]:
    """Y'vv and N'vv (about Roddy's point) of the bare hull, before and after, and what makes c_d."""
    doc = suboff_document()
    out = {}
    for key, hydro in (("before", BEFORE), ("after", {})):
        d = _derivatives(doc, hydro)
        p = suboff_primes(d)
        a = d.assumptions
        out[key] = {"Yvv": p["Yvv"], "Nvv": p["Nvv"]} | {
            k: a[f"cross_flow_{k}"] for k in ("cd", "eta", "cd_cylinder", "reynolds")
        }
    return out


def _pirajuba(d: Derivatives) -> dict[str, float]:
    v = d.values
    return {
        "Yuv": v["Yuv"],
        "YurU": v["Yur"] * d.speed_m_s,
        "Nur": v["Nur"],
        "Yvv": v["Yvv"],
        "Nvv": v["Nvv"],
    }


def pirajuba_rows() -> list[Row]:
    doc = library.load("designs", "pirajuba")
    before, after = (_pirajuba(_derivatives(doc, h)) for h in (BEFORE, {}))
    names = {"Yuv": "Y_uv", "YurU": "Y_R = Yur·U", "Nur": "N_ur", "Yvv": "Y_vv", "Nvv": "N_vv"}
    return [Row("Pirajuba", names[k], ref, before[k], after[k]) for k, ref in PIRAJUBA_IDENTIFIED.items()]


def remus_rows() -> list[Row]:
    doc = library.load("designs", "remus100")
    before, after = (_derivatives(doc, h) for h in (BEFORE, {}))
    rows = [Row("REMUS 100", k, ref, before.values[k], after.values[k]) for k, ref in PRESTERO_REMUS.items()]
    rho, length = after.propeller.density_kg_m3, after.geometry.length_m
    theirs = _remus_index(PRESTERO_REMUS, PRESTERO_MASS_KG, rho, length)
    rows.append(
        Row(
            "REMUS 100",
            "C'_h",
            theirs,
            _remus_index(before.values, before.mass_properties.mass_kg, rho, length),
            _remus_index(after.values, after.mass_properties.mass_kg, rho, length),
        )
    )
    return rows


def _remus_index(v: Mapping[str, float], mass_kg: float, rho: float, length: float) -> float:
    q2, q3, q4 = (0.5 * rho * length**k for k in (2, 3, 4))
    primes = {"Yv": v["Yuv"] / q2, "Nv": v["Nuv"] / q3, "Yr": v["Yur"] / q3, "Nr": v["Nur"] / q4}
    return index(primes, mass_kg / q3)


def all_rows() -> list[Row]:
    return suboff_rows() + pirajuba_rows() + remus_rows()


def table(rows: list[Row], reference: str) -> str:
    lines = [
        f"| data set | term | {reference} | before | after | before / {reference} | after / {reference} |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]
    lines += [
        f"| {r.data} | {r.name} | {r.reference:.5g} | {r.before:.5g} | {r.after:.5g} | "
        f"{r.ratio_before:.2f} | {r.ratio_after:.2f} |"
        for r in rows
    ]
    return "\n".join(lines) + "\n"


def quadratic_text(q: dict[str, dict[str, float]]) -> str:
    b, a = q["before"], q["after"]
    arm_b, arm_a = (row["Nvv"] / row["Yvv"] for row in (b, a))
    return (
        "| SUBOFF AFF-1, model | c_d used | η | c_d(Re_c) | Re_c | Y'vv | N'vv | N'vv / Y'vv [L] |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n"
        f"| before | {b['cd']:.3f} | {b['eta']:.3f} | {b['cd_cylinder']:.3f} | — | {b['Yvv']:.5f} | "
        f"{b['Nvv']:.5f} | {arm_b:+.3f} |\n"
        f"| after | {a['cd']:.3f} | {a['eta']:.3f} | {a['cd_cylinder']:.3f} | {a['reynolds']:.3g} | "
        f"{a['Yvv']:.5f} | {a['Nvv']:.5f} | {arm_a:+.3f} |\n"
    )


def tables() -> str:
    rows = all_rows()
    suboff = [r for r in rows if r.data.startswith("SUBOFF")]
    piraj = [r for r in rows if r.data == "Pirajuba"]
    remus = [r for r in rows if r.data.startswith("REMUS")]
    return "\n".join(
        [
            table(suboff, "measured"),
            quadratic_text(suboff_quadratic()),
            table(piraj, "identified"),
            table(remus, "Prestero"),
        ]
    )


def page() -> str:
    rows = all_rows()
    suboff = [r for r in rows if r.data.startswith("SUBOFF")]
    piraj = [r for r in rows if r.data == "Pirajuba"]
    remus = [r for r in rows if r.data.startswith("REMUS")]
    q = suboff_quadratic()
    a = q["after"]
    before, length, diameter = json.dumps(BEFORE), SUBOFF_MODEL["length_m"], SUBOFF_MODEL["diameter_m"]
    ref, lbp = RODDY_REFERENCE_FROM_NOSE_M, RODDY_L_M
    return f"""# Validation: the model against captive-model and identified data

Generated by `python bench/validation.py --page > docs/validation.md`; do not edit by hand. The
figures are pinned with their tolerances in `tests/test_validation.py` (`python bench/validation.py
--pin --update` rewrites the pins, for a change that moves them on purpose). The models and their
switches: [physics.md](physics.md).

"before" is the model before this round of physics (`"hydro": {before}`), "after"
the defaults in force. A ratio model / reference of 1 is agreement; the signs are SNAME's (x forward, y
starboard), so a ratio below 0 is a wrong sign.

## DARPA SUBOFF bare hull (AFF-1), captive model

Roddy (1990), DTRC/SHD-1298-08, Table 4, configuration 3 (transcribed from a secondary source; the
primary table was not read here). Model scale: L {length} m, D {diameter} m; primes on ½ρL²U
(forces) and ½ρL³U (moments) with L_BP = {lbp} m; moments about {ref} m from the nose, to which
the model's moments about its centre of buoyancy are transferred (bench/validation.py,
`suboff_primes`). C'_h = Y'v N'r − N'v (Y'r − m'), with m' the neutrally buoyant model's mass and
its CG at the reference point: the same formula on the measured and on the model's derivatives;
C'_h > 0 is stable.

{table(suboff, "measured")}
What stays off, and why:

- The lift terms do not move in this change: the body lift is still Hopkins' slender-body reading
  (`hydro.body_lift: slender`). Its separation station, x₀/L = 0.378 + 0.527 x₁/L, was correlated on
  missile bodies; on SUBOFF it falls where the radius is still about 0.9 R_max, so nearly the whole
  base-area lift survives: Y'v and Y'r come out about 3× measured, N'r 1.6×. A hull-lift method
  developed on submarine bodies (Jones et al. 2002, DSTO-TR-1329, compares several) is the remedy;
  none is implemented, because no readable copy of one's formulas was at hand, and no constant was
  fitted to SUBOFF (it is the validation set). N'v and Y'r move by a few per cent through the
  added-mass couple only (Nuv = Yvdot − Xudot, Yur = Xudot; Fossen 2011, §6.3): the ring sources'
  Xudot is 25 % larger than the equivalent spheroid's on this hull
  ([physics.md](physics.md#axial-added-mass)).
- What was looked for, and what could be read (the project's search over stored public pages,
  documentation, code and issue threads, 2026-12-24). Methods: DSTO-TR-1329 (four stored copies:
  the title page, abstract and executive summary only, not the three methods it compares nor their
  formulas); Peterson (1980), Jorgensen (1977, NASA TR R-474), DATCOM §4.2.1.1, Fedyaevsky &
  Sobolev, Lyons & Bisgood, Humphreys & Watkinson (1978), Lewis (ed., PNA 1989): no readable text;
  de Barros, Pascoal & de Sá (the MAYA AUV's semi-empirical derivatives) and Fernández Ibarz, Lamas &
  López Peña (potential flow with a viscous stern correction, checked on submarines and airships):
  the abstract and introduction only; no public code that implements such a method. A second data
  set to calibrate on, with SUBOFF kept for validation: Azarsina & Williams (2010, the Phoenix bare
  hulls' static yaw tests and the empirical formulae drawn from them) and Dempsey (1977, DTNSRDC
  77-0085, a body of revolution with a systematic series of stern control surfaces) were found, but
  only their abstracts or cover pages were readable, so neither their formulae nor their figures
  are used. With SUBOFF the only bare hull whose derivatives can be read here, any correlation of
  the separation station (e.g. x₀ where the radius has fallen to some fraction of R_max) would be
  calibrated on the validation set, which the issue rules out; so none was made.
- The model's bare hull is more stable than measured (C'_h above the measured value) for the same
  reason: the afterbody's lift, too large and too far aft, damps the yaw.

The quadratic cross flow of the bare hull (Allen & Perkins 1951): the force per unit length
−½ρ η c_d 2R (v + x r)|v + x r| along the whole hull, η(L/D) from Wieselsberger's finite cylinders,
c_d from the cross-flow Reynolds number Re_c = U sin 10° D/ν at the test speed {SUBOFF_SPEED_M_S} m/s
([physics.md](physics.md#cross-flow-along-the-hull)):

{quadratic_text(q)}
N'vv is the quadratic yaw moment about Roddy's point, and N'vv / Y'vv the distance of the quadratic
load ahead of the point, in L: a load aft of it (a negative arm, N'vv > 0) turns the nose into the
cross flow and stabilises. With η uniform along the hull (as Allen & Perkins distribute it) the load
sits at the centroid of the side area, so N'vv stays small: {a["Nvv"]:+.5f}, the load
{abs(a["Nvv"] / a["Yvv"]):.3f} L {"aft of" if a["Nvv"] / a["Yvv"] < 0 else "ahead of"} the point.

One reading of Roddy's static drift runs of SUBOFF puts the quadratic load aft of the point
(a stabilising N'vv, an effective c_d of about 0.5); Roddy's quadratic coefficients are not
tabulated here (no transcription of them was read), so that reading is not checked. A uniform η
cannot move the load aft: that needs a cross flow that grows along the body (separation starting
on the afterbody), which Allen & Perkins' model does not have. Nothing was fitted to close the gap.

## SUBOFF with stern appendages (AFF-3)

Not tabulated: no citable transcription of Roddy's AFF-3 coefficients was found (his report is
DTRC/SHD-1298-08; only its first pages were readable here), and the SUBOFF stern appendages' planform
was not at hand to model them with the project's fin model. Both are open.

## Pirajuba, identified from sea trials (whole vehicle)

Cardenas et al., as [the paper](index.md#the-paper)'s Table 6 quotes them
([pirajuba.md](pirajuba.md): the hull shape is assumed, Y_R is mapped to Yur · U at 1 m/s). The
design `pirajuba` with its fins, the defaults:

{table(piraj, "identified")}
What moved, and what stays off: the fins' lift on the hull (NACA Report 1307's interference,
1.8–2.1 × the free pair's at incidence, [physics.md](physics.md#fins-on-the-hull-interference)) raises
the fins' share of every linear term: Y_uv comes nearer the identified value (0.50 → 0.71 of it),
while the rotary terms, which the model had within 5–8 %, now overshoot by 35–40 %. The hull's own
lift, which the SUBOFF rows above show to be about 3× too large on a bare hull, is unchanged, so
the whole vehicle's damping in yaw is now over-predicted from both ends; no factor was fitted to
bring either back. The identified Y_uv is still larger than the model's (the assumed hull and fins,
and a fit that holds what the linear model does not); N_vv's sign differs (docs/pirajuba.md,
remark I: about the CB, with the tail and fins aft, the lateral drag turns the nose into the flow).
The cross-flow terms fall (the hull's part) by the factor η c_d / 1.1 of the Allen & Perkins drag.

## REMUS 100: Prestero's tables, a comparison of methods

Prestero (2001), Tables 4.2–4.3 and C.3, totals about the CB. These are estimates by Prestero's own
semi-empirical method (Hoerner's body lift, the fins' lift, c_d 1.1 cross flow), not measurements;
the design `remus100` uses `method: prestero`. C'_h with each side's own mass (Prestero's 30.48 kg,
the design's {api.load_design(library.load("designs", "remus100")).mass.mass_kg} kg):

{table(remus, "Prestero")}
What differs, and why: the slender-body lift gives the hull rotary terms (Y_ur, N_ur) where
Prestero's Hoerner constant gives none, and a smaller Nuv (its lift acts further aft), so the model
comes out stable in yaw where his set is not; the fins' interference with the hull and their added
mass kept out of the Munk couple (physics.md) add to the fins' share, so that Nuv changes sign (the
fins' lift aft now outweighs the hull's Munk moment: statically stable in yaw, which Prestero's set
and most AUVs are not) and C'_h is twice what it was. Prestero prints Yvv = −1.31e3 but Zww = −1.31e2 for the
same axisymmetric hull (tests/reference_vehicles.py); the model's cross flow sits near the latter,
lowered by η c_d against his 1.1.

## References

Allen, H. J., Perkins, E. W. (1951). A study of effects of viscosity on flow over slender inclined
bodies of revolution. NACA Report 1048. — Azarsina, F., Williams, C. D. (2010). Manoeuvring
simulation of the MUN Explorer AUV based on the empirical hydrodynamics of axi-symmetric bare hulls.
Applied Ocean Research 32, 443–453. — de Barros, E. A., Pascoal, A., de Sá, E. Progress towards a
method for predicting AUV derivatives. — Dempsey, E. M. (1977). Static stability characteristics of a
systematic series of stern control surfaces on a body of revolution. DTNSRDC 77-0085. — Fernández
Ibarz, J., Lamas, A., López Peña, F. (2003). Study of the dynamic stability of an underwater vehicle.
8th International Conference on the Stability of Ships and Ocean Vehicles, Madrid. — Fossen, T. I.
(2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, §6.3. — Goldstein, S.
(ed.) (1938). Modern Developments in Fluid Dynamics (Wieselsberger's finite cylinders). — Jones,
D. A., Clarke, D. B., Brayshaw, I. B., Barillon, J. L., Anderson, B. (2002). The calculation of
hydrodynamic coefficients for underwater vehicles.
DSTO-TR-1329. — Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the
REMUS autonomous underwater vehicle. MIT/WHOI. — Roddy, R. F. (1990). Investigation of the stability
and control characteristics of several configurations of the DARPA SUBOFF model (DTRC Model 5470)
from captive-model experiments. DTRC/SHD-1298-08. — Roshko, A. (1961). Experiments on the flow past
a circular cylinder at very high Reynolds number. J. Fluid Mech. 10.
"""


def pin(rows: list[Row]) -> str:
    return "".join(
        f'    ("{r.data}", "{r.name}", {r.reference!r}, {r.before:.6g}, {r.after:.6g}),\n' for r in rows
    )


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--page", action="store_true", help="the whole docs/validation.md")
    parser.add_argument("--pin", action="store_true", help="the PINNED literal of tests/test_validation.py")
    parser.add_argument("--update", action="store_true", help="with --pin: write it into the test file")
    args = parser.parse_args()
    if args.pin:
        literal = pin(all_rows())
        if args.update:
            text = TEST_FILE.read_text()
            TEST_FILE.write_text(BLOCK.sub(lambda m: m.group(1) + literal + m.group(3), text, count=1))
        else:
            print(literal, end="")
        return
    print(page() if args.page else tables(), end="")


if __name__ == "__main__":
    main()
