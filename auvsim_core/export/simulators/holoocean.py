"""HoloOcean: the torpedo's Fossen dynamics parameters, an agent entry of a scenario's ``agents``.

What HoloOcean's Fossen-based torpedo reads (byu-holoocean's ``holoocean/fossen_dynamics/torpedo.py``,
a port of the Python Vehicle Simulator's ``remus100.py``): ``configure_torpedo_from_scenario``
finds the agent by ``agent_name`` and updates its defaults (REMUS 100's) with the agent's
``dynamics`` and ``actuator`` dictionaries; a key not given keeps its default. From them:

- ``calculate_vehicle_parameters``: a spheroid of semi-axes a = ``length``/2, b = ``diam``/2 and
  ``mass`` gives the inertia (I_x = 2/5 m b², I_y = I_z = 1/5 m (a² + b²)) and the added mass
  (Lamb's k-factors; A_44 = ``r44`` I_x); W = B (neutral); the hull's drag and lift
  ``forceLiftDrag`` from ``Cd`` (F = ½ρ Cd πb² U² at zero incidence), S = ``area_fraction`` L d and
  ``e``; ``crossFlowDrag`` its own strip cross flow; linear damping
  D = diag(M_11/T_surge e^{−3U}, M_22/T_sway e^{−3U}, M_33/T_sway, 2ζ_roll ω_roll M_44,
  2ζ_pitch ω_pitch M_55, M_66/T_yaw) with ω = √(W z_g / M_ii); the Munk moments and the pitch and
  yaw C_A terms zeroed.
- ``set_torpedo_actuator_parameters``: ``fin_count`` equal fins spaced round the axis from
  ``fin_offset_deg`` (0: starboard, z down), each of ``fin_area``, ``CL_delta``, at ``fin_center``
  from the axis and at x = −L/2 (``x_fin`` is in the defaults but not read), lift ½ρA·CL_δ·δ·u_r²
  from its local flow; the thruster's K_T, K_Q from ``KT_0``, ``KT_max`` over J from 0 to
  ``Ja_max`` (linear), ``D_prop``, ``t_prop``, ``w``, ``nMax``.

The body axes are SNAME's (x forward, y starboard, z down), the origin (CO) here the CB.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np

from auvsim_core.design import MAX_SPEED_M_S
from auvsim_core.dynamics.model import DAMPING_TERMS, LIFT_TERMS, VehicleModel
from auvsim_core.errors import DesignError
from auvsim_core.export.simulators.vehicle import (
    CROSS_FLOW,
    FIN_LIFT,
    ExportVehicle,
    Reduction,
    dropped_shares,
    header_lines,
    turning_states,
    without_terms,
)

KEPT_HULL_TERMS = ("Xuu", "Nur", "Muq", "Kp", "Kup")
"""The hull terms HoloOcean's parameters carry: Xuu as ``Cd``; Nur, Muq, Kp + Kup u at the export
speed as the linear yaw, pitch and roll damping (``T_yaw``, ``zeta_pitch``, ``zeta_roll``)."""


def one_fin_for_all(model: VehicleModel, speed_m_s: float) -> VehicleModel:
    """The stern planes with the rudders' lift per fin and roll arm, both pairs at x = −L/2.

    HoloOcean's fins share one ``fin_area``, ``CL_delta`` and ``fin_center``, and stand at −L/2
    from the origin (``set_torpedo_actuator_parameters``).

    Parameters
    ----------
    model : VehicleModel
        A model.
    speed_m_s : float
        Unused (a reduction's signature).

    Returns
    -------
    VehicleModel
        The same with Zuuds scaled to the rudders' |Yuudr|, the pairs' lift points at −L/2 (N = x Y,
        M = −x Z) and the stern planes' roll arm the rudders'.
    """
    c = model.coefficient
    x = -model.length_m / 2.0
    zuuds = math.copysign(abs(c("Yuudr")), c("Zuuds")) if c("Zuuds") != 0.0 else 0.0
    coefficients = {**model.coefficients, "Zuuds": zuuds, "Muuds": -x * zuuds, "Nuudr": x * c("Yuudr")}
    return replace(
        model,
        coefficients=coefficients,
        x_rudder_m=x,
        x_stern_m=x,
        stern_roll_arm_m=model.rudder_roll_arm_m,
    )


def secant_thrust(model: VehicleModel, speed_m_s: float) -> VehicleModel:
    """K_T(J) as its secant from J = 0 to the self-propulsion J₀, and no propeller torque.

    Parameters
    ----------
    model : VehicleModel
        A model.
    speed_m_s : float
        The straight-run speed whose trim gives J₀ [m/s].

    Returns
    -------
    VehicleModel
        The same propeller with K_T = k0 + (K_T(J₀) − k0)/J₀ J and K_Q = 0.
    """
    prop = model.propulsion
    j0 = prop.advance_ratio(model.trim_rps(speed_m_s), speed_m_s)
    k0, k1, k2 = prop.kt
    return replace(model, propulsion=replace(prop, kt=(k0, k1 + k2 * j0, 0.0), kq=(0.0, 0.0, 0.0)))


REDUCTIONS = (
    CROSS_FLOW,
    FIN_LIFT,
    Reduction(
        "the hull's terms but Xuu, Nur, Muq and the roll damping (the body's lift Yuv, Zuw, its Munk "
        "moment, the cross flow Yvv, Nrr, ...: HoloOcean's forceLiftDrag, crossFlowDrag and zeroed Munk "
        "moments are its own); Nur, Muq, Kp + Kup u linearised at the export speed",
        without_terms(*(t for t in DAMPING_TERMS + LIFT_TERMS if t not in KEPT_HULL_TERMS)),
    ),
    Reduction(
        "the added-mass Coriolis couple and AUVSIM's M_A and inertia (HoloOcean's are a spheroid's of the "
        "same length, diameter and mass, Lamb's k-factors; only A_44 is set, through r44)",
        lambda m, u: replace(m, coupling_added_mass=np.zeros((6, 6))),
    ),
    Reduction(
        "the hull-fin interference's kappa (a fin's lift goes with its local flow's angle and its "
        "deflection alike)",
        lambda m, u: replace(m, rudder_incidence=1.0, stern_incidence=1.0),
    ),
    Reduction(
        "one fin for all: the stern planes take the rudders' lift per fin and roll arm, both pairs at "
        "x = -L/2 from the CB (HoloOcean's fins share fin_area, CL_delta, fin_center and stand at -L/2)",
        one_fin_for_all,
    ),
    Reduction(
        "K_T(J) as its secant from J = 0 to the trim J (HoloOcean's K_T is linear from KT_0 to KT_max at "
        "Ja_max) and the propeller's torque",
        lambda m, u: secant_thrust(m, u),
    ),
)
"""What HoloOcean's torpedo cannot hold of AUVSIM's model, in the order applied."""

HOLOOCEAN_GRAVITY_M_S2 = 9.81
"""The gravity ``set_torpedo_parameters`` uses (fixed in its source; the design's is not read)."""

WRITTEN_FOR = (
    "HoloOcean's Fossen dynamics (byu-holoocean, holoocean/fossen_dynamics/torpedo.py with "
    "configure_torpedo_from_scenario, set_torpedo_parameters, set_torpedo_actuator_parameters; the "
    "release is not named in that file)"
)


def spheroid_mass_matrix(mass_kg: float, length_m: float, diameter_m: float, r44: float) -> np.ndarray:
    """HoloOcean's diagonal M_RB + M_A of a torpedo (``calculate_vehicle_parameters``), about the CG.

    Parameters
    ----------
    mass_kg : float
        ``mass`` [kg].
    length_m, diameter_m : float
        ``length`` and ``diam`` [m].
    r44 : float
        ``r44``: A_44 / I_x [-].

    Returns
    -------
    (6,) float array
        The diagonal [kg, kg m²].

    References
    ----------
    Fossen, T. I. (2021). Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed. Wiley,
    Section 8.4.2 (a spheroid's inertia and Lamb's k-factors k1, k2, k').
    """
    a, b, m = length_m / 2.0, diameter_m / 2.0, mass_kg
    ix, iy = 0.4 * m * b**2, 0.2 * m * (a**2 + b**2)
    e = math.sqrt(1.0 - (b / a) ** 2)
    log = math.log((1.0 + e) / (1.0 - e))
    alpha0 = 2.0 * (1.0 - e**2) / e**3 * (0.5 * log - e)
    beta0 = 1.0 / e**2 - (1.0 - e**2) / (2.0 * e**3) * log
    k1, k2 = alpha0 / (2.0 - alpha0), beta0 / (2.0 - beta0)
    kp = e**4 * (beta0 - alpha0) / ((2.0 - e**2) * (2.0 * e**2 - (2.0 - e**2) * (beta0 - alpha0)))
    return np.array([m * (1 + k1), m * (1 + k2), m * (1 + k2), ix * (1 + r44), iy * (1 + kp), iy * (1 + kp)])


def parameters(vehicle: ExportVehicle) -> tuple[dict[str, object], dict[str, object]]:
    """The agent's ``dynamics`` and ``actuator`` dictionaries.

    Parameters
    ----------
    vehicle : ExportVehicle
        The design's kept model (:data:`REDUCTIONS`).

    Returns
    -------
    dynamics, actuator : dict
        The keys HoloOcean reads, from the kept model; those AUVSIM's model has nothing for are
        left out and keep HoloOcean's defaults (``e``, ``T_surge``, ``T_sway``, ``T_delta``, ``T_n``).

    Raises
    ------
    DesignError
        A fin layout HoloOcean has no place for (its fins are equal and equally spaced: a cruciform of
        two rudders and two stern planes), a CG not below the CB (HoloOcean's roll and pitch damping
        ratios are of the pendulum's frequency √(W z_g / M)), or no yaw or pitch damping (Nur, Muq not
        negative: its time constant and damping ratio would be infinite or negative).
    """
    k = vehicle.kept
    design = vehicle.design
    fins = vehicle.derivatives.fins
    if set(fins) != {"rudder", "stern_plane"} or any(f.n_fins != 2 for f in fins.values()):
        raise DesignError("fins", sorted(fins), "two rudders and two stern planes (HoloOcean's equal fins)")
    if k.zg_m <= 0.0:
        raise DesignError("mass.zg_m", k.zg_m, "> 0 (HoloOcean's damping ratios need a CG below the CB)")
    if not (k.coefficient("Nur") < 0.0 and k.coefficient("Muq") < 0.0):
        raise DesignError(
            "derivatives",
            (k.coefficient("Nur"), k.coefficient("Muq")),
            "Nur < 0 and Muq < 0 (HoloOcean's yaw and pitch damping are a time constant and a damping ratio)",
        )
    rho = design.fluid.density_kg_m3
    length, diam, u0 = design.hull.length_m, design.hull.diameter_m, vehicle.speed_m_s
    c = k.coefficient
    r44 = float(k.added_mass[3, 3] / (0.4 * k.mass_kg * (diam / 2.0) ** 2))  # A_44 = r44 I_x
    m = spheroid_mass_matrix(k.mass_kg, length, diam, r44)
    # HoloOcean's M about the CO (the CB here): H(r_g)ᵀ M_RB H(r_g) + M_A (Fossen 2021, Eq. 3.29)
    m[3:] += k.mass_kg * np.array([k.zg_m**2, k.xg_m**2 + k.zg_m**2, k.xg_m**2])
    weight = k.mass_kg * HOLOOCEAN_GRAVITY_M_S2
    x = design.hull.stations()
    planform = float(np.trapezoid(2.0 * design.hull.radius(x), x))
    rows, _ = turning_states(design)
    steady = rows[-len(rows) // 5 :]  # the last fifth of the paper's turn: the steady turn
    prop = k.propulsion
    j0 = prop.advance_ratio(vehicle.trim_rps, u0)
    net = 1.0 - prop.thrust_deduction
    dynamics: dict[str, object] = {
        "rho": rho,
        "mass": k.mass_kg,
        "length": length,
        "diam": diam,
        "r_bg": [k.xg_m, 0.0, k.zg_m],
        "r_bb": [0.0, 0.0, 0.0],
        "area_fraction": planform / (length * diam),  # "pi/4 for a spheroid": the planform's share
        "Cd": -2.0 * c("Xuu") / (rho * math.pi * (diam / 2.0) ** 2),  # F = ½ρ Cd πb² U² = −Xuu U²
        "T_yaw": m[5] / (-c("Nur") * u0),  # D_66 = M_66 / T_yaw = −Nur u
        "zeta_pitch": -c("Muq") * u0 / (2.0 * math.sqrt(weight * k.zg_m * m[4])),  # D_55 = 2ζωM_55
        "zeta_roll": -(c("Kp") + c("Kup") * u0) / (2.0 * math.sqrt(weight * k.zg_m * m[3])) + 0.0,
        "K_nomoto": float(np.mean(np.abs(steady[:, 5])) / np.mean(np.abs(steady[:, 6]))),  # r / δ
        "r44": r44,
    }
    rudder = fins["rudder"]
    actuator: dict[str, object] = {
        "fin_count": 4,
        "fin_offset_deg": 0.0,
        "fin_center": k.rudder_roll_arm_m,
        "fin_area": rudder.area_m2,
        "CL_delta": abs(2.0 * c("Yuudr") / rudder.n_fins / (rho * rudder.area_m2)),  # ½ρA CL_δ = |Yuudr|/fin
        "deltaMax_fin_deg": math.degrees(k.max_deflection_rad),
        # no rate limit in AUVSIM's propeller: the trim rate at the largest design speed (n ∝ u at the trim J)
        "nMax": 60.0 * vehicle.trim_rps * MAX_SPEED_M_S / u0,
        "D_prop": prop.diameter_m,
        "t_prop": 0.0,  # the thrust deduction is folded into KT_0, KT_max
        "KT_0": net * prop.kt[0],
        "KQ_0": 0.0,
        "KT_max": net * (prop.kt[0] + prop.kt[1] * j0),
        "KQ_max": 0.0,
        "w": prop.wake_fraction,
        "Ja_max": j0,
    }
    return dynamics, actuator


def write_json(vehicle: ExportVehicle) -> str:
    """The HoloOcean scenario fragment: the torpedo agent with its ``dynamics`` and ``actuator``.

    Parameters
    ----------
    vehicle : ExportVehicle
        The design's kept model (:data:`REDUCTIONS`).

    Returns
    -------
    str
        JSON: ``{"auvsim_export": [header lines], "agents": [agent]}``.
    """
    dynamics, actuator = parameters(vehicle)
    k = vehicle.kept
    holo = spheroid_mass_matrix(k.mass_kg, vehicle.design.hull.length_m, vehicle.design.hull.diameter_m,
                                float(dynamics["r44"]))  # type: ignore[arg-type]  # fmt: skip
    ours = np.diag(k.rigid_body_mass() + k.added_mass)
    notes = (
        "frames: SNAME body axes (x forward, y starboard, z down), the origin (CO) at the centre of buoyancy",
        "merge the agent into a scenario's 'agents' (add its sensors, location and control scheme); "
        "configure_torpedo_from_scenario reads its 'dynamics' and 'actuator' by agent_name",
        "used by HoloOcean: mass, length, diam, r_bg, rho; Xuu as Cd; Nur, Muq, Kp + Kup u at the export "
        "speed as T_yaw, zeta_pitch, zeta_roll; M_A's A_44 as r44; the rudders' lift per fin as CL_delta, "
        "fin_area, fin_center; K_T's secant as KT_0, KT_max, Ja_max with the thrust deduction folded in; "
        "K_nomoto (its autopilot's feed-forward) from AUVSIM's steady 15 deg turn",
        "ignored by HoloOcean (computed from length, diam and mass as a spheroid's): the inertia and added "
        "mass, diagonal M_RB + M_A "
        + " ".join(f"{h:.4g}" for h in holo)
        + " against AUVSIM's "
        + " ".join(f"{o:.4g}" for o in ours)
        + "; HoloOcean's own crossFlowDrag, forceLiftDrag (with e) and low-speed surge, sway damping "
        "(T_surge, T_sway: left at HoloOcean's defaults); the fins' rate limit (HoloOcean's fin is a "
        "first-order lag, T_delta: left at its default); x_fin (the fins stand at -L/2)",
        "fins: HoloOcean commands each fin (starboard, bottom, port, top at fin_offset_deg 0); its stepInput "
        "gives [delta_r, -delta_r, -delta_s, delta_s, n]",
        "propeller: command the trim rate above in rpm",
    )
    head = header_lines(vehicle, "holoocean", WRITTEN_FOR, dropped_shares(vehicle), notes)
    agent = {
        "agent_name": vehicle.design.name,
        "agent_type": "TorpedoAUV",
        "dynamics": dynamics,
        "actuator": actuator,
    }
    return json.dumps({"auvsim_export": head, "agents": [agent]}, indent=2) + "\n"
