"""The linear models of the straight level run, one per plane: their matrices M and A.

The model of ``dynamics/model.py``,

    M_RB ν̇ + C_RB(ν)ν + g(η) + M_A ν̇ + C_A(ν)ν + D ν = τ,

linearised about the straight level run at speed U (u = U, v = w = p = q = r = 0, φ = θ = 0,
fins at zero, propeller trimmed), split into the two classic decoupled planes (Fossen 2011,
§7.5, the linear manoeuvring and diving models; Prestero 2001, ch. 5). With the derivative
totals of ``Derivatives.values`` (they already hold the C_A cross terms and the fin incidence):

    Y_v = Yv + Yuv U,   Y_r = Yur U,   N_v = Nuv U,   N_r = Nr + Nur U
    Z_w = Zw + Zuw U,   Z_q = Zuq U,   M_w = Muw U,   M_q = Mq + Muq U

(the force model has no linear Yr, Nv, Zq, Mw terms; Eq. 25's Yv, Nr, Zw, Mq are speed-independent;
the quadratic terms Yvv, Yrr, … vanish in the linearisation about v = r = 0). The rigid-body
Coriolis term C_RB(ν)ν of M_RB about the CB with r_g = (x_g, 0, z_g), linearised, moves
−m U r into Y, −m x_g U r into N, +m U q into Z and −m x_g U q into M.

Horizontal (sway–yaw), x = (v, r):

    [[m − Yvdot, m x_g − Yrdot], [m x_g − Nvdot, Izz − Nrdot]] ẋ = [[Y_v, Y_r − m U], [N_v, N_r − m x_g U]] x

Vertical (heave–pitch), x = (w, q, θ), with the restoring moment of g(η) for small θ about the CB,
M = −z_g W θ (Fossen 2011, Eq. 4.6; x_g W and W − B enter only as constant terms at θ = 0, and
W − B in surge, which is not in this model):

    [[m − Zwdot, −m x_g − Zqdot, 0], [−m x_g − Mwdot, Iyy − Mqdot, 0], [0, 0, 1]] ẋ
        = [[Z_w, Z_q + m U, 0], [M_w, M_q − m x_g U, −z_g W], [0, 1, 0]] x

Left out on purpose, and stated in every result: the heading ψ (a root at 0 in the horizontal
plane), the depth z (a root at 0 in the vertical plane), the roll coupling of the sway–yaw model
(through −m z_g in M_RB, the z_g terms of C_RB and (W − B) φ in g; reported as a check beside the
verdict, ``with_roll``) and the surge coupling of the heave–pitch model (through m z_g in M_RB).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from auvsim_core.errors import DesignError
from auvsim_core.stability.plane import PlaneStability
from auvsim_core.stability.roots import (
    ZERO_ROOT_TOLERANCE,
    ComplexArray,
    FloatArray,
    all_decay,
    characteristic_polynomial,
    roots,
    roots_json,
)

if TYPE_CHECKING:
    from auvsim_core.hydro.derivatives import Derivatives

HORIZONTAL_STATES = ("v_m_s", "r_rad_s")
VERTICAL_STATES = ("w_m_s", "q_rad_s", "theta_rad")

MODEL_TEXT = (
    "linearised about u = U, all else 0, fins at 0, propeller trimmed (docs/stability.md)",
    "horizontal: M_h [v' r'] = A_h [v r]; heading psi omitted (it only adds a root at 0); "
    "roll coupling not in the verdict (with_roll: the check with it)",
    "vertical: M_v [w' q' theta'] = A_v [w q theta], restoring -z_g W theta; depth z omitted (a root at 0), "
    "surge coupling omitted",
    "C_h = Y_v (N_r - m x_g U) - N_v (Y_r - m U); with a1 > 0: C_h > 0 <=> stable "
    "(2x2 Routh-Hurwitz: a2, a1, a0 > 0)",
    "C_v = Z_w (M_q - m x_g U) - M_w (Z_q + m U): speed-only index; a1 = C_v + z_g W (m - Zwdot) includes "
    "the restoring moment; stable <=> a3, a2, a1, a0 > 0 and a2 a1 - a3 a0 > 0",
    f"a root with |Re| <= {ZERO_ROOT_TOLERANCE:g} x max|root| of its plane counts as 0 (not stable)",
)


def linear_planes(
    derivatives: Derivatives, speed_m_s: float, density_kg_m3: float
) -> tuple[PlaneStability, PlaneStability]:
    """The sway–yaw and heave–pitch models at U (module doc) and their roots.

    Parameters
    ----------
    derivatives : Derivatives
        The design's derivative set (its totals and mass properties).
    speed_m_s : float
        Speed U of the straight run [m/s].
    density_kg_m3 : float
        Water density ρ, for the prime system of the indices [kg/m³].

    Returns
    -------
    horizontal, vertical : PlaneStability
        x = (v, r) with the check with roll (``with_roll``), and x = (w, q, θ) with the restoring
        moment −z_g W θ.

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, §7.5
    and Eq. 4.6.

    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI, ch. 5.
    """
    u = speed_m_s
    v = derivatives.values
    mp = derivatives.mass_properties
    m, xg, zg, weight = mp.mass_kg, mp.xg_m, mp.zg_m, mp.weight_n
    length = derivatives.geometry.length_m
    index_scale = (0.5 * density_kg_m3) ** 2 * length**6 * u**2  # the prime system's (½ρL³U)²

    # sway-yaw (Fossen 2011 §7.5; Prestero 2001 ch. 5): totals at U, rigid-body Coriolis -m U r, -m x_g U r
    yv, yr = v["Yv"] + v["Yuv"] * u, v["Yur"] * u
    nv, nr = v["Nuv"] * u, v["Nr"] + v["Nur"] * u
    m_h = np.array([[m - v["Yvdot"], m * xg - v["Yrdot"]], [m * xg - v["Nvdot"], mp.izz_kg_m2 - v["Nrdot"]]])
    a_h = np.array([[yv, yr - m * u], [nv, nr - m * xg * u]])
    c_h = float(np.linalg.det(a_h))  # = Y_v (N_r − m x_g U) − N_v (Y_r − m U)
    poly_h = characteristic_polynomial(m_h, a_h)
    x_np_h = nv / _force_per_velocity(yv, "Y_v = Yv + Yuv U")  # N = x_np Y for a side slip v
    horizontal = PlaneStability(
        plane="horizontal",
        states=HORIZONTAL_STATES,
        mass_matrix=m_h,
        system_matrix=a_h,
        coefficients={"Y_v": yv, "Y_r": yr, "N_v": nv, "N_r": nr},
        eigenvalues=roots(m_h, a_h),
        polynomial=poly_h,
        index=c_h,
        index_nondimensional=c_h / index_scale,
        hurwitz={"a2": poly_h[0], "a1": poly_h[1], "a0": poly_h[2]},
        neutral_point_m=x_np_h,
        static_margin_m=xg - x_np_h,
        length_m=length,
        extra={
            "omitted": "heading psi (a root at 0); roll p, phi (see with_roll)",
            "with_roll": _with_roll(derivatives, m_h, a_h, u),
        },
    )

    # heave-pitch (Fossen 2011 §7.5): rigid-body Coriolis +m U q, −m x_g U q; restoring −z_g W θ (Eq. 4.6)
    zw, zq = v["Zw"] + v["Zuw"] * u, v["Zuq"] * u
    mw, mq = v["Muw"] * u, v["Mq"] + v["Muq"] * u
    k_theta = -zg * weight
    m_v = np.array(
        [
            [m - v["Zwdot"], -m * xg - v["Zqdot"], 0.0],
            [-m * xg - v["Mwdot"], mp.iyy_kg_m2 - v["Mqdot"], 0.0],
            [0.0, 0.0, 1.0],
        ]
    )
    a_v = np.array([[zw, zq + m * u, 0.0], [mw, mq - m * xg * u, k_theta], [0.0, 1.0, 0.0]])
    c_v = zw * (mq - m * xg * u) - mw * (zq + m * u)
    poly_v = characteristic_polynomial(m_v, a_v)
    a3, a2, a1, a0 = poly_v
    x_np_v = -mw / _force_per_velocity(zw, "Z_w = Zw + Zuw U")  # M = −x_np Z for a heave velocity w
    vertical = PlaneStability(
        plane="vertical",
        states=VERTICAL_STATES,
        mass_matrix=m_v,
        system_matrix=a_v,
        coefficients={"Z_w": zw, "Z_q": zq, "M_w": mw, "M_q": mq, "M_theta": k_theta},
        eigenvalues=roots(m_v, a_v),
        polynomial=poly_v,
        index=c_v,
        index_nondimensional=c_v / index_scale,
        hurwitz={"a3": a3, "a2": a2, "a1": a1, "a0": a0, "a2*a1-a3*a0": a2 * a1 - a3 * a0},
        neutral_point_m=x_np_v,
        static_margin_m=xg - x_np_v,
        length_m=length,
        extra={
            "index_with_restoring": a1,
            "restoring_moment_n_m_per_rad": k_theta,
            "untrimmed_heave_force_n": weight - mp.buoyancy_n,
            "untrimmed_pitch_moment_n_m": xg * weight,
            "omitted": "depth z (a root at 0); surge u (coupled through m z_g and (W - B) theta)",
        },
    )
    return horizontal, vertical


def _with_roll(derivatives: Derivatives, m_h: FloatArray, a_h: FloatArray, u: float) -> dict[str, Any]:
    """The sway–yaw model with roll, x = (v, p, r, φ): a check of the decoupling, not the verdict.

    M_RB couples sway and roll through −m z_g; linearised C_RB(ν)ν puts −m z_g U r on the left of K;
    g(η) for small φ gives Y = (W − B) φ, K = −z_g W φ, N = x_g W φ (Fossen 2011, Eq. 4.6); roll
    damping Kp p + Kup U p (the fins' lift, ``lift.fin_roll_damping``); φ̇ = p at θ = 0. C_A has no
    term linear in p about the run. ``roll`` is the roll mode: the root of this model nearest the
    one-degree-of-freedom roll (I_xx − Kpdot) φ̈ − (Kp + Kup U) φ̇ + z_g W φ = 0, with its damping ratio.
    """
    v, mp = derivatives.values, derivatives.mass_properties
    m, zg, w, b = mp.mass_kg, mp.zg_m, mp.weight_n, mp.buoyancy_n
    mass = np.zeros((4, 4))
    mass[np.ix_([0, 2], [0, 2])] = m_h
    mass[0, 1] = mass[1, 0] = -m * zg
    mass[1, 1] = mp.ixx_kg_m2 - v["Kpdot"]
    mass[3, 3] = 1.0
    system = np.zeros((4, 4))
    system[np.ix_([0, 2], [0, 2])] = a_h
    kp = v["Kp"] + v["Kup"] * u
    system[1, 1], system[1, 2] = kp, m * zg * u
    system[:3, 3] = (w - b, -zg * w, mp.xg_m * w)
    system[3, 1] = 1.0
    lam = roots(mass, system)
    return {
        "states": ["v_m_s", "p_rad_s", "r_rad_s", "phi_rad"],
        "eigenvalues": roots_json(lam),
        "stable": all_decay(lam),
        "largest_real_part_per_s": float(lam.real.max()),
        "roll": roll_mode(lam, mass[1, 1], kp, zg * w),
        "mass_matrix": mass.tolist(),
        "system_matrix": system.tolist(),
    }


def roll_mode(lam: ComplexArray, inertia: float, damping: float, stiffness: float) -> dict[str, Any]:
    """The roll mode among the roots ``lam``: the one nearest the one-degree-of-freedom roll root.

    The roll alone, I φ̈ − K_p φ̇ + K_φ φ = 0 (I = I_xx − Kpdot, K_p = Kp + Kup U, K_φ = z_g W), has
    ω_n = √(K_φ/I) and ζ = −K_p / (2 √(I K_φ)) (Fossen 2011, §7.5: the roll subsystem).

    Parameters
    ----------
    lam : complex array
        The roots of the sway–yaw–roll model [1/s].
    inertia : float
        I_xx − Kpdot [kg m²].
    damping : float
        Kp + Kup U [kg m²/s].
    stiffness : float
        z_g W [N m/rad].

    Returns
    -------
    dict
        ``damping_ratio`` and ``natural_frequency_rad_s`` of the chosen root (−Re/|λ|, |λ|),
        ``time_to_half_s`` (ln 2 / −Re, None when it does not decay), the root itself, and the
        one-degree-of-freedom ``damping_ratio_1dof`` and ``natural_frequency_1dof_rad_s``;
        None-valued ratios when z_g W ≤ 0 (no restoring: no roll oscillation).
    """
    if stiffness <= 0.0 or inertia <= 0.0:
        return {"damping_ratio": None, "natural_frequency_rad_s": None, "time_to_half_s": None}
    wn = math.sqrt(stiffness / inertia)
    zeta = -damping / (2.0 * math.sqrt(inertia * stiffness))
    one_dof = complex(-zeta * wn, wn * math.sqrt(max(1.0 - zeta * zeta, 0.0)))
    root = complex(min((z for z in lam if z.imag >= 0.0), key=lambda z: abs(z - one_dof)))
    mag = abs(root)
    decay = -root.real
    return {
        "damping_ratio": decay / mag if mag > 0.0 else None,
        "natural_frequency_rad_s": mag,
        "time_to_half_s": math.log(2.0) / decay if decay > 0.0 else None,
        "root": [root.real, root.imag],
        "damping_ratio_1dof": zeta,
        "natural_frequency_1dof_rad_s": wn,
    }


def _force_per_velocity(value: float, name: str) -> float:
    """The force per sway or heave velocity, which a neutral point divides by: never 0 from the
    methods (the hull's and fins' lift give it), so a 0 is the design's ``derivatives_override``."""
    if value == 0.0:
        raise DesignError(
            "derivatives_override",
            0.0,
            f"derivatives whose {name} is not 0 (the neutral point divides by it)",
        )
    return value
