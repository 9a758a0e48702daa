"""Gazebo (gz-sim) SDF model: inertial with ``<fluid_added_mass>``, hydrodynamics, LiftDrag, thruster.

What gz-sim does with each part (gazebosim/gz-sim, ``src/systems/hydrodynamics/Hydrodynamics.cc``
and ``HydrodynamicsUtils.hh``, ``src/systems/lift_drag/LiftDrag.cc``, ``src/systems/thruster/
Thruster.cc``; sdformat ``sdf/1.10/inertial.sdf``):

- ``<fluid_added_mass>`` (SDF 1.10 on): positive M_A about the link origin, added to the link's
  inertia by the physics engine (DART), which also makes its Coriolis term C_A(ν)ν, implicitly
  and unconditionally stable.
- The hydrodynamics system's force, in the link's axes, at the link origin, is
  F_i = Σ_j ν_j (L_ij + Σ_k A_ijk |ν_k| + Q_ijk ν_k) from the tags ``<{F}{V}>``,
  ``<{F}{V}abs{V}>`` and ``<{F}{V}{V}>`` (F in xyzkmn, V in UVWPQR; ``buildDampingMatrix``).
  Its legacy ``<{F}Dot{V}>`` tags (Fossen's sign, negative) apply −M_A ν̇ from the previous step's
  acceleration, with a Coriolis matrix built from their diagonal only (``buildCoriolisMatrix``,
  its signs changed by gazebosim/gz-sim#3456, 2026; the export disables it and writes the couple
  as quadratic terms): the only added mass of the Bullet and MuJoCo engines, conditionally stable
  (gazebosim/gz-sim#1923).
- LiftDrag: lift ½ρV²A·(cla α + control_joint_rad_to_cl δ) normal to the local flow in the plane of
  ``forward`` and ``upward``, at ``cp`` in the link frame (α from the flow at cp).
- Thruster: thrust = (α₁ + α₂ (1 − w) |V| / (ω D)) ρ D⁴ ω|ω|, ω the propeller rate [rad/s].

The link origin is the CB, its axes FLU; the fins' and propeller's links carry no mass worth
counting and no collision, so the base link's collision (the hull's ∇ as a cylinder centred on the
CB) is the buoyancy system's volume.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable

import numpy as np

from auvsim_core.export.simulators.vehicle import (
    AXES,
    CROSS_FLOW,
    FIN_LIFT,
    THRUST,
    VELOCITIES,
    ExportVehicle,
    coupling_correction,
    damping_tensors,
    fin_roll_damping,
    flow_normal_fin_lift_note,
    header_lines,
    to_flu,
)

REDUCTIONS = (CROSS_FLOW, FIN_LIFT, THRUST)
"""What gz-sim cannot hold of AUVSIM's model, in the order applied."""

SDF_VERSION = "1.10"
"""The first SDFormat version with ``<fluid_added_mass>`` (sdformat ``sdf/1.10/inertial.sdf``)."""

WRITTEN_FOR = (
    "gz-sim 8 (Harmonic) and later with the DART physics engine (<fluid_added_mass>, SDF 1.10); the "
    "hydrodynamics system's tags as read since gazebosim/gz-sim#1784 (2022): <{F}{V}abs{V}> and "
    "<{F}{V}{V}> quadratic terms, Fossen's sign (damping negative)"
)
WRITTEN_FOR_LEGACY = (
    "gz-sim's hydrodynamics system with its plugin added mass (any physics engine): -Ma nu_dot from the "
    "Fossen-signed <{F}Dot{V}> tags, as gazebosim/gz-sim#3456 (2026-04, gz-sim 11) reads them; the plugin's "
    "own Coriolis terms, whose signs that change corrected, are disabled and the whole added-mass Coriolis "
    "couple is in the plain quadratic tags, so the file does not depend on which behaviour is installed"
)
MIN_FIN_MASS_KG = 1e-3
"""Mass given to the fin and propeller links (SDF needs a positive mass; it is not part of M_RB)."""

FINS = (
    # name, pair, FRD unit vector of the lift point's span offset, joint axis (FLU)
    ("upper_rudder", "rudder", (0.0, 0.0, -1.0), (0.0, 0.0, 1.0)),
    ("lower_rudder", "rudder", (0.0, 0.0, 1.0), (0.0, 0.0, 1.0)),
    ("starboard_plane", "stern_plane", (0.0, 1.0, 0.0), (0.0, -1.0, 0.0)),
    ("port_plane", "stern_plane", (0.0, -1.0, 0.0), (0.0, -1.0, 0.0)),
)
"""The C-type cross: each fin, its pair, its span direction from the axis (SNAME FRD) and the axis
of its joint (FLU) along which a positive angle is AUVSIM's positive deflection (rudder: trailing
edge to starboard, rotation about z up; stern plane: trailing edge down, rotation about y right)."""

INCIDENCE_AXIS = {"rudder": 1, "stern_plane": 2}
"""The FRD axis whose flow component gives each pair's incidence (v for the rudders, w for the planes)."""


def _vec(values: Iterable[float]) -> str:
    return " ".join(f"{float(v) + 0.0:.10g}" for v in values)


def _add(parent: ET.Element, tag: str, text: object | None = None, **attrs: str) -> ET.Element:
    el = ET.SubElement(parent, tag, attrs)
    if text is not None:
        el.text = f"{text + 0.0:.10g}" if isinstance(text, float) else str(text)  # + 0.0: no "-0"
    return el


def _inertial(parent: ET.Element, mass: float, pose: str, inertia: np.ndarray) -> ET.Element:
    inertial = _add(parent, "inertial")
    _add(inertial, "pose", pose)
    _add(inertial, "mass", float(mass))
    el = _add(inertial, "inertia")
    for name, (i, j) in {
        "ixx": (0, 0),
        "ixy": (0, 1),
        "ixz": (0, 2),
        "iyy": (1, 1),
        "iyz": (1, 2),
        "izz": (2, 2),
    }.items():
        _add(el, name, float(inertia[i, j]))
    return inertial


def central_inertia_flu(vehicle: ExportVehicle) -> np.ndarray:
    """The rigid body's inertia tensor about its CG, FLU (what SDF's ``<inertia>`` takes).

    AUVSIM's inertia is about the CB with r_g = (x_g, 0, z_g) (``VehicleModel.rigid_body_mass``);
    the parallel-axis theorem gives I_G = I_CB − m (|r_g|² E − r_g r_gᵀ) (Fossen 2011, Eq. 3.37).

    Parameters
    ----------
    vehicle : ExportVehicle
        The exported vehicle.

    Returns
    -------
    (3, 3) float array
        I_G in FLU axes [kg m²].
    """
    k = vehicle.kept
    rg = np.array([k.xg_m, 0.0, k.zg_m])
    i_cb = np.diag(k.inertia_kg_m2)
    i_g = i_cb - k.mass_kg * (rg @ rg * np.eye(3) - np.outer(rg, rg))
    flip = np.diag([1.0, -1.0, -1.0])
    return flip @ i_g @ flip


def write_sdf(vehicle: ExportVehicle, legacy: bool = False) -> str:
    """The SDF model of the vehicle for gz-sim.

    Parameters
    ----------
    vehicle : ExportVehicle
        The design's kept model (:data:`REDUCTIONS`).
    legacy : bool
        Added mass in the hydrodynamics system's ``<{F}Dot{V}>`` tags (for Bullet or MuJoCo)
        instead of ``<fluid_added_mass>``.

    Returns
    -------
    str
        The SDF document, its header an XML comment.
    """
    k = vehicle.kept
    ma = np.asarray(k.added_mass)
    rho = vehicle.design.fluid.density_kg_m3
    name = vehicle.design.name
    sdf = ET.Element("sdf", {"version": SDF_VERSION})
    model = _add(sdf, "model", name=name)
    base = _add(model, "link", name="base_link")
    inertial = _inertial(
        base, k.mass_kg, _vec([k.xg_m, 0.0, -k.zg_m, 0, 0, 0]), central_inertia_flu(vehicle)
    )  # CG from the CB, FRD (x_g, 0, z_g) → FLU (x_g, 0, −z_g)
    ma_flu = to_flu(ma)
    if not legacy:
        fam = _add(inertial, "fluid_added_mass")
        for i, a in enumerate("xyzpqr"):
            for j in range(i, 6):
                _add(fam, a + "xyzpqr"[j], float(ma_flu[i, j]))
    radius = vehicle.design.hull.diameter_m / 2.0
    length = vehicle.volume_m3 / (math.pi * radius**2)  # a cylinder of the hull's volume ∇, centred on the CB
    for tag in ("collision", "visual"):
        el = _add(base, tag, name=f"hull_{tag}")
        _add(el, "pose", _vec([0, 0, 0, 0, math.pi / 2, 0]))  # SDF's cylinder is along z: turned onto x
        cyl = _add(_add(el, "geometry"), "cylinder")
        _add(cyl, "radius", float(radius))
        _add(cyl, "length", float(length))

    pairs = vehicle.fin_pairs()
    fins = vehicle.derivatives.fins
    for fin, pair, span, axis in FINS:
        if pair not in fins:
            continue
        x, arm, _, _ = pairs[pair]
        pos = to_flu(np.concatenate([np.array([x, 0, 0]) + arm * np.array(span), np.zeros(3)]))[:3]
        link = _add(model, "link", name=fin)
        _add(link, "pose", _vec([*pos, 0, 0, 0]))
        small = MIN_FIN_MASS_KG
        _inertial(link, small, _vec([0] * 6), np.eye(3) * small * 1e-4)
        joint = _add(model, "joint", name=f"{fin}_joint", type="revolute")
        _add(joint, "parent", "base_link")
        _add(joint, "child", fin)
        ax = _add(joint, "axis")
        _add(ax, "xyz", _vec(axis))
        lim = _add(ax, "limit")
        _add(lim, "lower", -k.max_deflection_rad)
        _add(lim, "upper", k.max_deflection_rad)
        _add(lim, "velocity", k.max_rate_rad_s)
    prop_x = -(vehicle.design.hull.length_m - vehicle.derivatives.mass_properties.cb_from_nose_m)
    link = _add(model, "link", name="propeller")
    _add(link, "pose", _vec([prop_x, 0, 0, 0, 0, 0]))
    _inertial(link, MIN_FIN_MASS_KG, _vec([0] * 6), np.eye(3) * MIN_FIN_MASS_KG * 1e-4)
    joint = _add(model, "joint", name="propeller_joint", type="revolute")
    _add(joint, "parent", "base_link")
    _add(joint, "child", "propeller")
    _add(_add(joint, "axis"), "xyz", "1 0 0")

    plugin = _add(
        model, "plugin", filename="gz-sim-hydrodynamics-system", name="gz::sim::systems::Hydrodynamics"
    )
    _add(plugin, "link_name", "base_link")
    if legacy:
        for i in range(6):
            for j in range(6):
                if ma_flu[i, j] != 0.0:  # Fossen's sign: X_udot = −M_A[0, 0]
                    _add(plugin, f"{AXES[i]}Dot{VELOCITIES[j]}", float(-ma_flu[i, j]))
        # the plugin's own Coriolis is off (its signs changed with gazebosim/gz-sim#3456): the whole
        # added-mass couple −C(M_c)(ν)ν goes in the plain quadratic tags, the same on either side of it
        coriolis_mass = np.zeros((6, 6))
    else:
        _add(plugin, "disable_added_mass", "true")
        coriolis_mass = ma  # DART's C_A from the whole fluid_added_mass
    _add(plugin, "disable_coriolis", "true")
    lin, qa, q = damping_tensors(k)
    q = q + coupling_correction(k, coriolis_mass)
    q[3, 0, 3] += fin_roll_damping(k)  # the fins' lift points sit on the axis: their roll damping here
    lin, qa, q = to_flu(lin), to_flu(qa, signed_axes=2), to_flu(q)
    scale = np.max(np.abs(q)) if q.any() else 1.0
    for i in range(6):
        for j in range(6):
            if lin[i, j] != 0.0:
                _add(plugin, f"{AXES[i]}{VELOCITIES[j]}", float(lin[i, j]))
            for m in range(6):
                if qa[i, j, m] != 0.0:
                    _add(plugin, f"{AXES[i]}{VELOCITIES[j]}abs{VELOCITIES[m]}", float(qa[i, j, m]))
                if abs(q[i, j, m]) > 1e-6 * scale:  # below: round-off of the derivative set
                    _add(plugin, f"{AXES[i]}{VELOCITIES[j]}{VELOCITIES[m]}", float(q[i, j, m]))

    for fin, pair, _, _ in FINS:
        if pair not in fins:
            continue
        x, _, per_pair, kappa = pairs[pair]
        area = fins[pair].area_m2
        per_fin = per_pair / fins[pair].n_fins
        pos = np.array([x, 0.0, 0.0])  # on the axis at the pair's lift point (the roll damping is kUP)
        normal = np.zeros(6)
        normal[INCIDENCE_AXIS[pair]] = -1.0  # α > 0 for flow along +v (+w): lift along −y (−z), FRD
        ld = _add(model, "plugin", filename="gz-sim-lift-drag-system", name="gz::sim::systems::LiftDrag")
        _add(ld, "link_name", "base_link")
        _add(ld, "air_density", float(rho))
        _add(ld, "area", float(area))
        # ½ρA·cla = −κ·(Yuudr per fin) and ½ρA·k_δ = −(Yuudr per fin): AUVSIM's F = Yuudr u² (δ + κ α)
        _add(ld, "cla", float(-2.0 * kappa * per_fin / (rho * area)))
        _add(ld, "cda", 0.0)
        _add(ld, "cma", 0.0)
        _add(ld, "alpha_stall", math.pi / 2)
        _add(ld, "cla_stall", float(-2.0 * kappa * per_fin / (rho * area)))
        _add(ld, "cda_stall", 0.0)
        _add(ld, "cp", _vec(pos))
        _add(ld, "forward", "1 0 0")
        _add(ld, "upward", _vec(to_flu(normal)[:3]))
        _add(ld, "control_joint_name", f"{fin}_joint")
        _add(ld, "control_joint_rad_to_cl", float(-2.0 * per_fin / (rho * area)))

    prop = k.propulsion
    k0, k1, _ = prop.kt
    net = 1.0 - prop.thrust_deduction
    th = _add(model, "plugin", filename="gz-sim-thruster-system", name="gz::sim::systems::Thruster")
    _add(th, "namespace", name)
    _add(th, "joint_name", "propeller_joint")
    _add(th, "fluid_density", float(rho))
    _add(th, "propeller_diameter", float(prop.diameter_m))
    _add(th, "use_angvel_cmd", "true")
    # K_T = k0 + k1 J with J = u_a/(n D) = 2π u_a/(ω D): T = K_T ρ n² D⁴ = (α₁ + α₂ u_a/(ω D)) ρ D⁴ ω²
    # gives α₁ = k0/(4π²), α₂ = k1/(2π); the net thrust (1 − t) T folded in
    _add(th, "alpha_1", float(net * k0 / (4.0 * math.pi**2)))
    _add(th, "alpha_2", float(net * k1 / (2.0 * math.pi)))
    _add(th, "wake_fraction", float(prop.wake_fraction))

    shares, fin_law = flow_normal_fin_lift_note(vehicle, sweep=True)
    notes = (*_notes(vehicle, legacy), fin_law)
    head = header_lines(
        vehicle,
        "gz-sim-legacy" if legacy else "gz-sim",
        WRITTEN_FOR_LEGACY if legacy else WRITTEN_FOR,
        shares,
        notes,
    )
    ET.indent(sdf)
    comment = "\n".join(line.replace("--", "- -") for line in head)
    return f'<?xml version="1.0"?>\n<!--\n{comment}\n-->\n{ET.tostring(sdf, encoding="unicode")}\n'


def explicit_added_mass_ratio(vehicle: ExportVehicle) -> float:
    """ρ(M_RB⁻¹ M_A): the growth factor per step of an added mass applied from the last acceleration.

    The plugin's −M_A ν̇_{k−1} makes ν̇_k = M_RB⁻¹ (τ − M_A ν̇_{k−1}): the iteration converges only
    when the spectral radius of M_RB⁻¹ M_A is below 1 (gazebosim/gz-sim#1923).

    Parameters
    ----------
    vehicle : ExportVehicle
        The exported vehicle.

    Returns
    -------
    float
        The spectral radius [-].
    """
    k = vehicle.kept
    return float(np.max(np.abs(np.linalg.eigvals(np.linalg.solve(k.rigid_body_mass(), k.added_mass)))))


def _notes(vehicle: ExportVehicle, legacy: bool) -> tuple[str, ...]:
    fluid = vehicle.design.fluid
    notes = [
        "frames: SNAME body axes (x forward, y starboard, z down) converted to the link's FLU (x forward, "
        "y left, z up): a term changes sign with an odd number of the indices y, z, v, w, q, r, Y, Z, M, N",
        "reference point: the link origin is the centre of buoyancy; <inertial><pose> puts the CG there, "
        "the added mass and the hydrodynamics tags are about the link origin",
        "added mass: Fossen-signed <{F}Dot{V}> tags (SNAME's X_udot, ..., negative)"
        if legacy
        else "added mass positive in <fluid_added_mass>; SNAME derivatives (X_udot, ...) are its negatives",
        "hull alone in the hydrodynamics system: the fins' lift (and the parts of Yuv, Nuv, ... it makes) "
        "is in the four LiftDrag systems",
        "added-mass Coriolis: the plain quadratic tags carry "
        + (
            "the whole couple -C_A(nu) nu of AUVSIM's model (the plugin's own is disabled)"
            if legacy
            else "the difference between DART's (from the whole <fluid_added_mass>) and AUVSIM's "
            "(hydro.fin_coupling)"
        ),
        "fins: LiftDrag on base_link at each pair's lift point on the axis (their roll damping, AUVSIM's "
        "strip Kup of the fins, is in the hydrodynamics system's <kUP>); LiftDrag's lift is normal to the "
        "local flow and goes with its speed squared, AUVSIM's is normal to the axis and goes with u^2 "
        "(a difference of the target's law: its share below); command each <fin>_joint with AUVSIM's "
        "deflection (cla carries the hull-fin interference over the deflection's, "
        "control_joint_rad_to_cl the deflection)",
        "buoyancy: add the buoyancy system to the world with <uniform_fluid_density> "
        f"{fluid.density_kg_m3:.6g} and the world <gravity> 0 0 -{fluid.gravity_m_s2:.6g}; the collision "
        f"is a cylinder of the hull's volume {vehicle.volume_m3:.6g} m^3 centred on the CB",
        "propeller: command propeller_joint's thruster with the trim rate above (use_angvel_cmd)",
    ]
    ratio = explicit_added_mass_ratio(vehicle)
    if legacy and ratio >= 0.5:
        notes.append(
            f"WARNING: M_A is not well below M_RB (spectral radius of M_RB^-1 M_A = {ratio:.2f}); "
            "the plugin's explicit added mass can grow without bound (gazebosim/gz-sim#1923): "
            "use the gz-sim export (<fluid_added_mass>, DART) where the engine allows"
        )
    return tuple(notes)
