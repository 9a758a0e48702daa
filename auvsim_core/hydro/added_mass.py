"""Added mass: strip theory for the body and fins, end-corrected; the equivalent spheroid for surge; M_A.

Strip theory (paper Eq. 18–20, about the CB, x forward): a section at x moving with lateral velocity
v + x r feels −m_a(x)(v̇ + x ṙ), and in heave w − x q, so

    Yvdot = −∫ m_a,   Yrdot = Nvdot = −∫ x m_a,   Nrdot = −∫ x² m_a,
    Zwdot = −∫ m_a,   Zqdot = Mwdot = +∫ x m_a,   Mqdot = −∫ x² m_a.

M_A = −[[Xudot,0,0,0,0,0],[0,Yvdot,0,0,0,Yrdot],[0,0,Zwdot,0,Zqdot,0],[0,0,0,Kpdot,0,0],
        [0,0,Mwdot,0,Mqdot,0],[0,Nvdot,0,0,0,Nrdot]] (docs/architecture.md).

Strip theory ignores the ends, where the flow escapes around the tips instead of across the
section. The default (``hydro.added_mass: spheroid``) corrects the hull's strip integrals by the
ratio exact / strip of its equivalent prolate spheroid, the one with the same length L and volume ∇
(semi-axes a = L/2, b = √(3∇ / (2πL))): for it strip theory gives ρ∇ in sway and ρ∇a²/5 in yaw,
Lamb's exact values are k2 ρ∇ and k′ ρ∇ (a² + b²)/5, so

    Yvdot, Zwdot, Yrdot, Zqdot ×= k2,      Nrdot, Mqdot ×= k′ (1 + b²/a²),      Xudot = −k1 ρ∇,

with k1, k2, k′ at the spheroid's a/b. Same volume keeps the displaced mass that strip theory
already gets right for a slender body; same length keeps the slenderness that sets the end relief
and the moment arms. For a spheroid the corrected values are Lamb's exactly.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from auvsim_core.hull.base import Hull
from auvsim_core.hull.geometry import Geometry
from auvsim_core.hydro.strips import FinPair, HullStrips

Parts = dict[str, float]


def lamb_coefficients(length_to_diameter: float) -> tuple[float, float, float]:
    """Lamb's (1932, §373) added-mass factors (k1, k2, k′) of a prolate spheroid.

    With e = √(1 − (b/a)²), α₀ = 2(1 − e²)/e³ (atanh e − e), β₀ = 1/e² − (1 − e²)/e³ atanh e:
    k1 = α₀/(2 − α₀) (axial), k2 = β₀/(2 − β₀) (lateral),
    k′ = e⁴(β₀ − α₀) / ((2 − e²)(2e² − (2 − e²)(β₀ − α₀))) (rotation about a transverse axis).

    Parameters
    ----------
    length_to_diameter : float
        Axis ratio a/b of the spheroid (L/D) [-]; 1 is a sphere.

    Returns
    -------
    tuple of float
        (k1, k2, k′) [-].

    References
    ----------
    Lamb, H. (1932). Hydrodynamics, §373.
    """
    e = math.sqrt(max(0.0, 1.0 - 1.0 / length_to_diameter**2))
    if e < 1e-3:  # a sphere: the closed forms cancel catastrophically
        return 0.5, 0.5, 0.0
    at = math.atanh(e)
    alpha0 = 2.0 * (1.0 - e * e) / e**3 * (at - e)
    beta0 = 1.0 / (e * e) - (1.0 - e * e) / e**3 * at
    d = beta0 - alpha0
    kprime = e**4 * d / ((2.0 - e * e) * (2.0 * e * e - (2.0 - e * e) * d))
    return alpha0 / (2.0 - alpha0), beta0 / (2.0 - beta0), kprime


def equivalent_spheroid(geometry: Geometry) -> tuple[float, float]:
    """Semi-axes of the prolate spheroid with the hull's length and volume.

    Parameters
    ----------
    geometry : Geometry
        The bare hull's geometry (L and ∇).

    Returns
    -------
    tuple of float
        (a, b) = (L/2, √(3∇ / (4π a))) [m].
    """
    a = 0.5 * geometry.length_m
    return a, math.sqrt(3.0 * geometry.volume_m3 / (4.0 * math.pi * a))


def end_corrections(geometry: Geometry) -> dict[str, float]:
    """Factors exact / strip of the equivalent spheroid (module doc) and its k-factors.

    Parameters
    ----------
    geometry : Geometry
        The bare hull's geometry (L and ∇).

    Returns
    -------
    dict of str to float
        ``k1``, ``k2``, ``kprime``, the ``lateral`` (k2) and ``rotation`` (k′ (1 + b²/a²)) factors
        [-], and the spheroid's semi-axes ``spheroid_a_m``, ``spheroid_b_m`` [m].

    References
    ----------
    Lamb, H. (1932). Hydrodynamics, §373.
    """
    a, b = equivalent_spheroid(geometry)
    k1, k2, kprime = lamb_coefficients(a / b)
    return {"k1": k1, "k2": k2, "kprime": kprime, "lateral": k2, "rotation": kprime * (1.0 + (b / a) ** 2),
            "spheroid_a_m": a, "spheroid_b_m": b}  # fmt: skip


def axial_added_mass(geometry: Geometry, rho: float, method: str, model: str = "spheroid") -> float:
    """Xudot from an equivalent prolate spheroid (strip theory cannot give it).

    spheroid (default): −k1 ρ∇ at the a/b of the spheroid with the hull's length and volume
    (Lamb 1932, §373).
    strip, seed: −k1 ρ∇ with k1 at the hull's geometric L/D (the paper's reading).
    strip, prestero: −k1 ρ (4π/3)(L/2)(D/2)², the spheroid of length L and diameter D (Prestero 2001,
    after Blevins 1979, whose tabulated factor is Lamb's k1).

    Parameters
    ----------
    geometry : Geometry
        The bare hull's geometry.
    rho : float
        Water density ρ [kg/m³].
    method : str
        ``seed`` or ``prestero`` (read with ``model`` ``strip`` only).
    model : str
        ``hydro.added_mass``: ``spheroid`` or ``strip``.

    Returns
    -------
    float
        Xudot [kg].

    References
    ----------
    Lamb, H. (1932). Hydrodynamics, §373.

    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI.

    Blevins, R. D. (1979). Formulas for Natural Frequency and Mode Shape.
    """
    if model == "spheroid":
        return -end_corrections(geometry)["k1"] * rho * geometry.volume_m3
    k1 = lamb_coefficients(geometry.length_to_diameter)[0]
    if method == "seed":
        return -k1 * rho * geometry.volume_m3
    return -k1 * rho * 4.0 / 3.0 * math.pi * (geometry.length_m / 2.0) * (geometry.diameter_m / 2.0) ** 2


def body_added_mass(strips: HullStrips, rho: float, geometry: Geometry | None = None) -> Parts:
    """Cross-flow added mass of the bare hull from circular sections m_a = π ρ R² (Eq. 18–20).

    Parameters
    ----------
    strips : HullStrips
        The hull's stations about the CB.
    rho : float
        Water density ρ [kg/m³].
    geometry : Geometry or None
        The bare hull's geometry: given, the strip integrals carry the end correction of the
        module doc; None, plain strip theory.

    Returns
    -------
    dict of str to float
        ``Yvdot``, ``Yrdot``, ``Nvdot``, ``Nrdot``, ``Zwdot``, ``Zqdot``, ``Mwdot``, ``Mqdot`` and
        ``Kpdot`` (0) [kg, kg m, kg m²].

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, Eq. 18–20.

    Lamb, H. (1932). Hydrodynamics, §373.
    """
    x = strips.x_m
    ma = math.pi * rho * strips.r_m**2  # Eq. 18
    m0, m1, m2 = strips.integrate(ma), strips.integrate(x * ma), strips.integrate(x * x * ma)
    if geometry is not None:
        f = end_corrections(geometry)
        m0, m1, m2 = f["lateral"] * m0, f["lateral"] * m1, f["rotation"] * m2
    return _lateral_parts(m0, m1, m2, sway=True) | _lateral_parts(m0, m1, m2, sway=False) | {"Kpdot": 0.0}


def parts_from_matrix(matrix: np.ndarray) -> Parts:
    """Added-mass derivatives from a 6×6 M_A (the inverse of :func:`added_mass_matrix`'s layout).

    Parameters
    ----------
    matrix : np.ndarray
        M_A (6×6) [kg, kg m, kg m²]; the off-diagonal pairs are averaged.

    Returns
    -------
    dict of str to float
        The ten added-mass derivatives of :func:`added_mass_matrix` [kg, kg m, kg m²].
    """
    m = np.asarray(matrix, dtype=float)
    yr, zq = -0.5 * float(m[1, 5] + m[5, 1]), -0.5 * float(m[2, 4] + m[4, 2])
    diagonal = ("Xudot", "Yvdot", "Zwdot", "Kpdot", "Mqdot", "Nrdot")
    return {name: -float(m[i, i]) for i, name in enumerate(diagonal)} | {
        "Yrdot": yr, "Nvdot": yr, "Zqdot": zq, "Mwdot": zq,
    }  # fmt: skip


def fin_added_mass(pair: FinPair, hull: Hull, cb_from_nose_m: float, rho: float, method: str) -> Parts:
    """Added mass that a fin pair adds to the body's: sway/yaw for rudders, heave/pitch for stern planes.

    seed (paper Eq. 21–22, erratum fixed, docs/errata.md): one flat fin m_f = k_tr π ρ c² b / 4 with
    k_tr = 1/√(1 + 1/AR), c the mean chord S/b, b the span, lumped at the lift point x_f; in roll each
    span station at height y adds k_tr π ρ c²/4 · y² dy.

    prestero (Prestero 2001): over the fin's axial extent the section is a circle with two fins,
    m_af = π ρ (a² − R² + R⁴/a²), a = R + h(x), replacing the body's π ρ R²: the pair adds
    π ρ (a − R²/a)². h(x) is the fin height the section cuts through the trapezoidal planform
    (:meth:`FinPair.sections`). Roll: Kpdot = −(2/π) ρ a⁴ per unit length for a cruciform; half per pair.

    Parameters
    ----------
    pair : FinPair
        The fin pair.
    hull : Hull
        The hull the fins stand on (its radius along the fin, prestero).
    cb_from_nose_m : float
        Centre of buoyancy from the nose tip [m].
    rho : float
        Water density ρ [kg/m³].
    method : str
        ``seed`` or ``prestero``.

    Returns
    -------
    dict of str to float
        ``Yvdot``, ``Yrdot``, ``Nvdot``, ``Nrdot`` (rudders) or ``Zwdot``, ``Zqdot``, ``Mwdot``,
        ``Mqdot`` (stern planes), and ``Kpdot`` [kg, kg m, kg m²].

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, Eq. 21–22.

    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI.
    """
    plan = pair.planform
    sway = pair.name == "rudder"
    if method == "seed":
        ar = plan.aspect_ratio
        k_tr = 1.0 / math.sqrt(1.0 + 1.0 / ar)  # Eq. 22
        per_span = k_tr * math.pi * rho * plan.mean_chord_m**2 / 4.0  # Eq. 21 per unit span
        m_f = pair.n_fins * per_span * plan.span_m
        xf = pair.x_m
        parts = _lateral_parts(m_f, m_f * xf, m_f * xf * xf, sway=sway)
        kpdot = -pair.n_fins * per_span * pair.roll_arm_moments()[0]
    else:
        x, w, r, h = pair.sections(hull, cb_from_nose_m)
        a = r + h
        extra = math.pi * rho * (a - r * r / a) ** 2  # m_af − π ρ R²
        m0, m1, m2 = float(np.sum(w * extra)), float(np.sum(w * x * extra)), float(np.sum(w * x * x * extra))
        parts = _lateral_parts(m0, m1, m2, sway=sway)
        kpdot = -0.5 * 2.0 / math.pi * rho * float(np.sum(w * a**4))
    return parts | {"Kpdot": kpdot}


def _lateral_parts(m0: float, m1: float, m2: float, *, sway: bool) -> Parts:
    """Derivatives from the moments ∫m, ∫x m, ∫x² m of a cross-flow added mass distribution."""
    if sway:
        return {"Yvdot": -m0, "Yrdot": -m1, "Nvdot": -m1, "Nrdot": -m2}
    return {"Zwdot": -m0, "Zqdot": m1, "Mwdot": m1, "Mqdot": -m2}


def added_mass_matrix(v: Mapping[str, float]) -> np.ndarray:
    """M_A (6×6) from the added-mass derivatives (docs/architecture.md).

    Parameters
    ----------
    v : Mapping[str, float]
        Derivatives holding ``Xudot``, ``Yvdot``, ``Zwdot``, ``Kpdot``, ``Mqdot``, ``Nrdot``,
        ``Yrdot``, ``Nvdot``, ``Zqdot``, ``Mwdot`` [kg, kg m, kg m²].

    Returns
    -------
    np.ndarray
        M_A = −[[Xudot, …], …], rows and columns u v w p q r [kg, kg m, kg m²].
    """
    return 0.0 - np.array(  # 0.0 − x: no negative zeros in the output
        [
            [v["Xudot"], 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, v["Yvdot"], 0.0, 0.0, 0.0, v["Yrdot"]],
            [0.0, 0.0, v["Zwdot"], 0.0, v["Zqdot"], 0.0],
            [0.0, 0.0, 0.0, v["Kpdot"], 0.0, 0.0],
            [0.0, 0.0, v["Mwdot"], 0.0, v["Mqdot"], 0.0],
            [0.0, v["Nvdot"], 0.0, 0.0, 0.0, v["Nrdot"]],
        ]
    )


def coupling_terms(v: Mapping[str, float]) -> Parts:
    """The added-mass cross terms that −C_A(ν)ν reproduces from M_A (Fossen 2011, §6.3; Prestero 2001).

    With a = M₁₁ν₁ + M₁₂ν₂, b = M₂₁ν₁ + M₂₂ν₂ the added-mass force is a × ω and the moment
    a × (u, v, w) + b × ω. Expanded for this M_A (m₁₁ = −Xudot, m₂₆ = −Yrdot, …):
    X = −Yvdot vr − Yrdot r² + Zwdot wq + Zqdot q²;  Y = Xudot ur − Zwdot wp − Zqdot pq;
    Z = −Xudot uq + Yvdot vp + Yrdot rp;  M = (Xudot − Zwdot) uw − Zqdot uq − Nvdot vp + (Kpdot − Nrdot) rp;
    N = (Yvdot − Xudot) uv + Yrdot ur + Mwdot wp + (Mqdot − Kpdot) pq (the Munk moments in uw, uv);
    K = (Zwdot − Yvdot) vw − (Yrdot + Mwdot) wr + (Zqdot + Nvdot) vq + (Nrdot − Mqdot) qr, which vanishes
    only when the rudders and the stern planes are alike (M_A axisymmetric).

    Parameters
    ----------
    v : Mapping[str, float]
        Derivatives holding the ten added-mass names of :func:`added_mass_matrix` [kg, kg m, kg m²].

    Returns
    -------
    dict of str to float
        The cross terms ``Xvr``, ``Yur``, ``Muw``, ``Nuv``, ``Kqr``, … [SI, see sname.UNITS].

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, §6.3.

    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI.
    """
    return {
        "Xvr": -v["Yvdot"],
        "Xrr": -v["Yrdot"],
        "Xwq": v["Zwdot"],
        "Xqq": v["Zqdot"],
        "Yur": v["Xudot"],
        "Ywp": -v["Zwdot"],
        "Ypq": -v["Zqdot"],
        "Zuq": -v["Xudot"],
        "Zvp": v["Yvdot"],
        "Zrp": v["Yrdot"],
        "Muw": v["Xudot"] - v["Zwdot"],
        "Muq": -v["Zqdot"],
        "Mvp": -v["Nvdot"],
        "Mrp": v["Kpdot"] - v["Nrdot"],
        "Nuv": v["Yvdot"] - v["Xudot"],
        "Nur": v["Yrdot"],
        "Nwp": v["Mwdot"],
        "Npq": v["Mqdot"] - v["Kpdot"],
        "Kvw": v["Zwdot"] - v["Yvdot"],
        "Kwr": -(v["Yrdot"] + v["Mwdot"]),
        "Kvq": v["Zqdot"] + v["Nvdot"],
        "Kqr": v["Nrdot"] - v["Mqdot"],
    }
