"""Paper Table 6 side by side with ours (seed and prestero) for the Pirajuba demo design.

python bench/pirajuba_table.py > docs/pirajuba.md
"""

from __future__ import annotations

from collections.abc import Callable

from auvsim_core import library
from auvsim_core.design import parse_design
from auvsim_core.hydro.derivatives import Derivatives, estimate_derivatives

Getter = Callable[[Derivatives], float]


def _v(name: str) -> Getter:
    return lambda d: d.values[name]


def _m_minus(name: str) -> Getter:
    return lambda d: d.mass_properties.mass_kg - d.values[name]


# (Table 6 entry, unit, Cardenas et al. identified, paper "present value", ours as mapped, mapping, remark)
ROWS: list[tuple[str, str, float, float, Getter, str, str]] = [
    ("m − X_u̇", "kg", 75.42, 74.45, _m_minus("Xudot"), "m − Xudot", "A"),
    ("X_uu", "kg/m", -5.165, -5.33, _v("Xuu"), "Xuu", "B"),
    ("m + X_vr", "kg", 74.2, 72.92, lambda d: d.mass_properties.mass_kg + d.values["Xvr"], "m + Xvr", "C"),
    ("X_rr", "kg m", 16.7, 15.47, _v("Xrr"), "Xrr", "D"),
    ("m − Y_v̇", "kg", 145.5, 145.72, _m_minus("Yvdot"), "m − Yvdot", "A"),
    ("Y_ṙ", "kg m", 5.775, 5.47, _v("Yrdot"), "Yrdot", "E"),
    ("Y_uv", "kg/m", -135.0, -90.45, _v("Yuv"), "Yuv", "F"),
    ("Y_vv", "kg/m", -130.0, -113.43, _v("Yvv"), "Yvv", "G"),
    ("Y_R", "kg/s", 51.78, 65.35, lambda d: d.values["Yur"] * d.speed_m_s, "Yur · U", "H"),
    ("N_vv", "kg", -11.25, -6.67, _v("Nvv"), "Nvv", "I"),
    ("N_ur", "kg m", -41.9, -56.64, _v("Nur"), "Nur", "F"),
    ("N_v̇", "kg m", 6.548, 5.47, _v("Nvdot"), "Nvdot", "E"),
    (
        "I_zz − N_ṙ",
        "kg m²",
        31.51,
        39.48,
        lambda d: d.mass_properties.izz_kg_m2 - d.values["Nrdot"],
        "Izz − Nrdot",
        "A",
    ),
    ("N_R", "kg m²/s", -32.94, -41.17, _v("Nr"), "Nr (Eq. 25)", "H"),
]

REMARKS = {
    "A": "Added mass on the diagonal. Strip theory (Eq. 18–19) plus the fins; Xudot from Lamb's k1. Both "
    "methods are within 15 % of the paper's value (tested in tests/test_hydro_pirajuba.py).",
    "B": "ITTC-57 friction with a form factor on the wetted area plus the fins' profile drag (constants in "
    "README.md, Hydrodynamic derivatives). The identified value also holds the propeller hub, sensors and "
    "gaps that a smooth hull does not have, so ours is lower.",
    "C": "With Fossen's C_A (Eq. 8) the added-mass part of X in vr is Xvr = −Yvdot ≈ m, so m + Xvr ≈ 2m. "
    "The paper's 72.92 is exactly its own −Yvdot (145.72 − 72.8): its column holds −Yvdot, or an "
    "equation where m and Xvr enter differently. Cardenas' 74.2 is ≈ m too. No definition of ours "
    "gives both.",
    "D": "C_A gives Xrr = −Yrdot, small about the CB. 15–17 kg m would need an origin far from the CB "
    "(m x_g with x_g ≈ 0.2 m) or a term we do not model; the cause is not known.",
    "E": "About the CB the body's ∫x πρR² dx vanishes (the CB is the centroid of πR²), so Yrdot = Nvdot "
    "come from the fins alone. Seed's flat fins (k_tr πρc²b/4, Eq. 21–22) give far less than Table 6; "
    "Prestero's fin–body section πρ(a² − R² + R⁴/a²) gives a value within 15 %. The paper's Eq. 19–20 "
    "integrate over [−l/2, l/2], which suggests SUT-AUVSIM took x from mid-length (see the diagnostic "
    "below).",
    "F": "Hoerner body lift at 0.65 L from the nose plus the fins' incidence (Yuv_f = Yuudr) and, for Nur, "
    "the C_A term Yrdot. The paper does not say how it got these; the identified Yuv is larger than both.",
    "G": "Cross-flow drag with Hoerner's cylinder c_d = 1.1 over the hull's side area plus the fins "
    "(c_df = 0.1 + 0.7 λ). The identified value is the quadratic part of a fit; the paper's is lower "
    "than ours, which suggests a smaller c_d in SUT-AUVSIM (not stated).",
    "H": "Definition not stated in the paper. Y_R is mapped to our Yur at U = 1 m/s (the rigid-body m u r "
    "is in C_RB, not in Yur); N_R to Eq. 25's linear Nr (seed; prestero has no linear damping).",
    "I": "The sign of Nvv depends on where the side area lies relative to the origin: about the CB, with "
    "the tail and fins aft, the lateral drag turns the nose into the flow (Nvv > 0 here). The paper's "
    "negative value implies more side area ahead of its origin, or x positive aft.",
}


def _estimate(method: str, preset: str | None = "paper") -> Derivatives:
    """The paper's literal reading by default (Table 6 holds its strip-theory values); None: defaults."""
    doc = library.load("designs", "pirajuba")
    doc["method"] = method
    doc["hydro"] = {"preset": preset}
    return estimate_derivatives(parse_design(doc))


def _pct(ours: float, paper: float) -> str:
    return f"{100.0 * (ours - paper) / abs(paper):+.0f} %"


def main() -> None:
    doc = library.load("designs", "pirajuba")
    seed, prestero, default = _estimate("seed"), _estimate("prestero"), _estimate("seed", None)
    geo, mp = seed.geometry, seed.mass_properties
    hull = doc["hull"]["myring"]
    fin = doc["fins"]["rudder"]
    lines = [
        "# Pirajuba: paper Table 6 side by side with AUVSIM",
        "",
        "Generated by `python bench/pirajuba_table.py > docs/pirajuba.md`; do not edit by hand.",
        "",
        "Source: [the paper](index.md#the-paper) (SUT-AUVSIM, 2026), "
        'Table 6 "Calculated coefficients by GUI and [22]": the '
        "values that Cardenas et al. identified from sea trials of the AUV Pirajuba, and the paper's own "
        'strip-theory estimate ("present value"). Inputs the paper gives: L = 1.88 m, D = 0.234 m, '
        "m = 72.8 kg.",
        "",
        "## The assumed vehicle",
        "",
        "The Pirajuba hull shape is not published. The demo design `pirajuba` assumes a Myring profile "
        f"(n = {hull['n']:g}, tail half-angle {hull['tail_half_angle_deg']:g}°) with a "
        f"{hull['nose_length_m']:g} m nose and a {hull['tail_length_m']:g} m tail. An earlier assumption "
        "(0.25 m nose, 0.5 m tail) displaced ρ∇ = 68.0 kg. The nose and tail were shortened together "
        "(ratio 1 : 2 kept) for one physical reason: the vehicle is neutrally buoyant, ρ∇ = m. An AUV is "
        "ballasted so; the paper says its GUI sizes the body from the length, diameter **and mass**; and "
        "both Table 6 columns of m − Yvdot (≈ 2m) say −Yvdot ≈ m, i.e. ρ∇ ≈ m, for the real and the "
        f"paper's hull. The assumed hull has ρ∇ = {1026.0 * geo.volume_m3:.2f} kg, prismatic coefficient "
        f"{geo.prismatic_coefficient:.3f}, CB {geo.cb_from_nose_m:.3f} m from the nose. No coefficient was "
        "changed to meet Table 6.",
        "",
        "The fins are assumed too: a C-type cross of NACA 0012 fins, "
        f"{fin['area_m2'] * 1e4:g} cm² and {fin['span_m']:g} m span each, taper {fin['taper_ratio']:g}, "
        f"root chord centred {fin['position_from_nose_m']:g} m from the nose "
        f"(x_f = {seed.fins['rudder'].x_m:.3f} m from the CB). Inertia from the paper's Eq. 30–31: "
        f"I_zz = (0.25 L)² m = {mp.izz_kg_m2:.2f} kg m². Speed U = {seed.speed_m_s:g} m/s.",
        "",
        "## Table 6",
        "",
        "Differences are ours relative to the paper's present value. Signs and names are SNAME, body "
        "axes at the CB, x forward (docs/derivatives.md). The seed and prestero columns "
        'are under the paper preset (`"hydro": {"preset": "paper"}`: plain strip added mass, Hoerner\'s '
        "body lift, Eq. 25 damping), the reading Table 6's present values come from; the last column is "
        "the seed method with AUVSIM's physical defaults (docs/physics.md).",
        "",
        "| Table 6 entry | unit | Cardenas et al. (identified) | paper (present value) | ours, as | "
        "ours seed | ours prestero | seed vs paper | prestero vs paper | note | seed, defaults |",
        "|---|---|---:|---:|---|---:|---:|---:|---:|---|---:|",
    ]
    for entry, unit, ident, paper, get, mapped, note in ROWS:
        s, p = get(seed), get(prestero)
        lines.append(
            f"| {entry} | {unit} | {ident:g} | {paper:g} | {mapped} | {s:.4g} | {p:.4g} | "
            f"{_pct(s, paper)} | {_pct(p, paper)} | {note} | {get(default):.4g} |"
        )
    lines += ["", "## Notes", ""]
    lines += [f"- **{key}.** {text}" for key, text in REMARKS.items()]
    # Diagnostic for E: the seed Yrdot with the strip integrals taken about mid-length instead of the CB.
    x_mid = geo.cb_from_nose_m - 0.5 * geo.length_m  # mid-length from the CB, forward positive
    yrdot_mid = seed.components["body"]["Yrdot"] - x_mid * seed.components["body"]["Yvdot"]
    lines += [
        "",
        "Diagnostic for note E: about the mid-length (x_mid = "
        f"{x_mid:+.3f} m from the CB) the bare hull alone would give Yrdot = {yrdot_mid:+.2f} kg m "
        f"(seed; about the CB it is {seed.components['body']['Yrdot']:+.1e}), of the size of Table 6's "
        "5.47 but not its sign under our axes; the paper's axes are not defined well enough to say more.",
        "",
        "Tested (tests/test_hydro_pirajuba.py, 15 %): m − Xudot, m − Yvdot, Izz − Nrdot for both methods; "
        "Yrdot and Nvdot for prestero only (seed's flat-fin value is outside, note E).",
        "",
    ]
    print("\n".join(lines))


if __name__ == "__main__":
    main()
