"""Stonefish: a robot for a scenario file's ``<include>``, its base link, rudders and thruster.

What Stonefish does with each part (patrykcieslak/stonefish, ``Library/src/core/ScenarioParser.cpp``,
``Library/src/entities/SolidEntity.cpp``, ``Library/src/entities/solids/Cylinder.cpp``,
``Library/src/actuators/Rudder.cpp``, ``Library/include/actuators/ActuatorDynamics.h``;
``docs/bodies.rst``, ``docs/actuators.rst``, ``docs/scenario.rst``):

- A dynamic body's mass, volume, inertia, CG and CB come from its geometry and material;
  ``<mass>``, ``<inertia xyz>`` (principal moments, in the ``<cg>`` frame) and ``<cg xyz rpy>``
  override all three (``SetArbitraryPhysicalProperties``); the volume (buoyancy) and the CB stay
  the geometry's. Its added mass comes from an ellipsoid fit of the geometry: no tag sets it.
- Its drag is Stonefish's own surface integral over the body's mesh: the "quadratic" part
  Σ v|v|(−v·n)A over the faces the flow meets (as written at b21eb8e, 2026: the speed cubed),
  times ½ρ and ``quadratic_drag``'s per-axis weights (in the body's origin frame); the viscous
  part Σ v_t A times ρ and ``viscous_drag``'s (``ComputeHydrodynamicForcesSurface``,
  ``CorrectHydrodynamicForces``). A cylinder meets an axial
  flow with its end face (the mesh's n-gon, n = max(⌈2πr/0.1⌉, 32)) and a cross flow with its side
  2rh (the n-gon's width within 1 − cos(π/n)), so Cd_x = −2 Xuu/(ρ A_end U₀) and
  Cd_y = −2 Yvv/(2ρrh U₀) reproduce AUVSIM's axial and cross-flow drag at the export speed U₀;
  its moments (the rotary drag) are the same integral's, weighted alike.
- A rudder (``Rudder::Update``): the flow at its origin in its frame, turned by its angle about its
  z axis, α = atan2(v_y, v_x); lift ½ρA·``lift_coeff``·α|v|² along (0, 0, −1) × v, zero past
  ``stall_angle``; drag α times the lift (``drag_coeff`` is read but not used); the setpoint is
  negated when ``inverted``, limited to ``max_angle`` and reached at ``max_angular_rate``.
- A thruster with ``zero_order`` rotor dynamics and the ``quadratic`` thrust model: thrust
  ``thrust_coeff``·ω|ω| (ω the setpoint, rad/s), no torque.

The world is NED and the robot's frames are x forward, z down: SNAME's axes, so nothing changes
sign. The base link's origin is the CB.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import replace

import numpy as np

from auvsim_core.design import MAX_SPEED_M_S
from auvsim_core.dynamics.model import DAMPING_TERMS, LIFT_TERMS
from auvsim_core.export.simulators.vehicle import (
    CROSS_FLOW,
    FIN_LIFT,
    ExportVehicle,
    Reduction,
    dropped_shares,
    header_lines,
    thrust_at_trim,
    without_terms,
)

KEPT_HULL_TERMS = ("Xuu", "Yvv", "Zww")
"""The hull terms Stonefish takes (as its drag weights); the rest of its body forces are its own."""

REDUCTIONS = (
    CROSS_FLOW,
    FIN_LIFT,
    Reduction(
        "the hull's terms but Xuu, Yvv, Zww (the body's lift Yuv, Zuw, its Munk moment Nuv, Muw, the rotary "
        "damping Yur, Nur, Zuq, Muq, Yrr, Nrr, ..., the roll damping): Stonefish's body forces are its own "
        "surface integral of the cylinder written, weighted by quadratic_drag",
        without_terms(*(t for t in DAMPING_TERMS + LIFT_TERMS if t not in KEPT_HULL_TERMS)),
    ),
    Reduction(
        "the added-mass Coriolis couple -C_A(nu) nu (Stonefish builds its added mass, and its couple, from "
        "its own ellipsoid fit of the geometry: AUVSIM's M_A has no tag)",
        lambda m, u: replace(m, coupling_added_mass=np.zeros((6, 6))),
    ),
    Reduction(
        "the hull-fin interference's incidence over deflection factor kappa: a rudder turns its frame, one "
        "lift slope serves deflection and incidence (the deflection's kept)",
        lambda m, u: replace(m, rudder_incidence=1.0, stern_incidence=1.0),
    ),
    Reduction(
        "K_T(J) held at its trim value (the quadratic thrust model goes with omega|omega| alone) and the "
        "propeller's torque K_Q",
        thrust_at_trim,
    ),
)
"""What Stonefish cannot hold of AUVSIM's model, in the order applied."""

WRITTEN_FOR = (
    "Stonefish 1.6 (patrykcieslak/stonefish b21eb8e, 2026): a scenario file for <include> in a main "
    "scenario, the robot's base link a submerged cylinder with <mass>, <inertia>, <cg> and <hydrodynamics>, "
    "rudder actuators and a thruster (zero_order rotor, quadratic thrust)"
)

FINS = (
    # name, pair, span direction (SNAME FRD) from the axis, the rudder frame's rpy (its z along the
    # span, turned about +z by the angle), inverted (AUVSIM's deflection is a turn about -z)
    ("upper_rudder", "rudder", (0.0, 0.0, -1.0), (math.pi, 0.0, 0.0), False),
    ("lower_rudder", "rudder", (0.0, 0.0, 1.0), (0.0, 0.0, 0.0), True),
    ("starboard_plane", "stern_plane", (0.0, 1.0, 0.0), (-math.pi / 2, 0.0, 0.0), False),
    ("port_plane", "stern_plane", (0.0, -1.0, 0.0), (math.pi / 2, 0.0, 0.0), True),
)
"""Each rudder actuator: a positive AUVSIM deflection (rudder > 0 to starboard, stern plane > 0 dives)
is the same turn as uuv_simulator's fin joints (``uuv.FINS``), written in FRD."""

MATERIAL = "auvsim"
"""The material the base link names: the main scenario defines it (its density is not used: the mass,
inertia and CG are given)."""
LOOK = "auvsim_grey"
"""The look the file defines at its root (an include file may)."""
FIN_MESH = "auvsim_fin.obj"
"""The rudders' visual mesh, which the user supplies (Stonefish needs one; it carries no force)."""
PROPELLER_MESH = "auvsim_propeller.obj"
"""The propeller's visual mesh, which the user supplies."""


def _f(value: float) -> str:
    return f"{float(value) + 0.0:.10g}"


def _vec(values: object) -> str:
    return " ".join(_f(v) for v in np.ravel(np.asarray(values, dtype=float)))


def _add(parent: ET.Element, tag: str, **attrs: str) -> ET.Element:
    return ET.SubElement(parent, tag, attrs)


def principal_inertia(vehicle: ExportVehicle) -> tuple[np.ndarray, float]:
    """The inertia about the CG as principal moments and the pitch of their axes.

    AUVSIM's inertia is diagonal about the CB with r_g = (x_g, 0, z_g); about the CG (parallel axes,
    Fossen 2011, Eq. 3.37) it has one product, I_xz = m x_g z_g, so its principal axes are the body's
    turned about y.

    Parameters
    ----------
    vehicle : ExportVehicle
        The exported vehicle.

    Returns
    -------
    moments : (3,) float array
        Principal moments about the turned x, y, z [kg m²].
    pitch : float
        The turn about y of the principal axes, R_y(θ) [rad].
    """
    k = vehicle.kept
    rg = np.array([k.xg_m, 0.0, k.zg_m])
    i_g = np.diag(k.inertia_kg_m2) - k.mass_kg * (rg @ rg * np.eye(3) - np.outer(rg, rg))
    # R_y(θ)ᵀ I R_y(θ) diagonal: its xz term ½ sin 2θ (I_xx − I_zz) + cos 2θ I_xz = 0
    pitch = 0.5 * math.atan2(2.0 * i_g[0, 2], i_g[2, 2] - i_g[0, 0])
    c, s = math.cos(pitch), math.sin(pitch)
    rot = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    return np.diag(rot.T @ i_g @ rot).copy(), pitch


def write_scn(vehicle: ExportVehicle) -> str:
    """The Stonefish scenario file of the vehicle (a robot, for ``<include>``).

    Parameters
    ----------
    vehicle : ExportVehicle
        The design's kept model (:data:`REDUCTIONS`).

    Returns
    -------
    str
        The XML document, its header an XML comment.
    """
    k = vehicle.kept
    design = vehicle.design
    rho = design.fluid.density_kg_m3
    radius = design.hull.diameter_m / 2.0
    height = vehicle.volume_m3 / (math.pi * radius**2)  # the cylinder displaces the hull's volume
    root = ET.Element("scenario")
    looks = _add(root, "looks")
    _add(looks, "look", name=LOOK, gray="0.5", roughness="0.5")
    robot = _add(root, "robot", name=design.name, fixed="false", self_collisions="false")
    base = _add(robot, "base_link", name="base_link", type="cylinder", physics="submerged", buoyant="true")
    _add(base, "dimensions", radius=_f(radius), height=_f(height))
    _add(base, "origin", xyz="0 0 0", rpy=_vec([0.0, math.pi / 2, 0.0]))  # the cylinder's z along x
    _add(base, "material", name=MATERIAL)
    _add(base, "look", name=LOOK)
    _add(base, "mass", value=_f(k.mass_kg))
    moments, pitch = principal_inertia(vehicle)
    _add(base, "inertia", xyz=_vec(moments))
    _add(base, "cg", xyz=_vec([k.xg_m, 0.0, k.zg_m]), rpy=_vec([0.0, pitch, 0.0]))
    c = k.coefficient
    # Cylinder.cpp's mesh: a prism of n sides, its end face the n-gon's area
    sides = max(math.ceil(2.0 * math.pi * radius / 0.1), 32)
    end_face = sides * radius**2 * math.sin(2.0 * math.pi / sides) / 2.0
    # Stonefish's integrand v|v|(−v·n)A goes with the speed cubed: the weights match AUVSIM's u|u| and
    # v|v| at the export speed U₀ (in a turn the flow's |v| is about U₀)
    u0 = vehicle.speed_m_s
    drag = (
        -2.0 * c("Xuu") / (rho * end_face * u0),  # X = ½ρ Cd_x A_end u|u| U₀ = Xuu u|u| at u = U₀
        -2.0 * c("Yvv") / (rho * 2.0 * radius * height * u0),  # Y = ½ρ Cd_y 2rh v|v| U₀ = Yvv v|v|
        -2.0 * c("Zww") / (rho * 2.0 * radius * height * u0),
    )
    _add(base, "hydrodynamics", viscous_drag="0 0 0", quadratic_drag=_vec(drag))

    fins = vehicle.derivatives.fins
    pairs = vehicle.fin_pairs()
    for fin, pair, span, rpy, inverted in FINS:
        if pair not in fins:
            continue
        x, arm, per_pair, _ = pairs[pair]
        area = fins[pair].area_m2
        act = _add(robot, "actuator", name=fin, type="rudder")
        _add(
            act,
            "specs",
            # ½ρA·lift_coeff = −(Yuudr per fin): the lift along (0, 0, −1) × v in the rudder's frame
            lift_coeff=_f(-2.0 * per_pair / fins[pair].n_fins / (rho * area)),
            drag_coeff="0",
            max_angle=_f(k.max_deflection_rad),
            area=_f(area),
            stall_angle=_f(math.pi / 2),  # the kept model's linear lift: no stall
            max_angular_rate=_f(k.max_rate_rad_s),
            inverted="true" if inverted else "false",
        )
        visual = _add(act, "visual")
        _add(visual, "mesh", filename=FIN_MESH, scale="1")
        _add(visual, "material", name=MATERIAL)
        _add(visual, "look", name=LOOK)
        _add(act, "origin", xyz=_vec(np.array([x, 0.0, 0.0]) + arm * np.array(span)), rpy=_vec(rpy))
        _add(act, "link", name="base_link")

    prop = k.propulsion
    omega = 2.0 * math.pi * vehicle.trim_rps
    act = _add(robot, "actuator", name="thruster", type="thruster")
    # the quadratic model's thrust goes with ω², the hull's drag with u²: ω at the largest speed a
    # design may give is the trim rate scaled by speed
    _add(act, "specs", max_setpoint=_f(omega * MAX_SPEED_M_S / vehicle.speed_m_s), inverted_setpoint="false",
         normalized_setpoint="false")  # fmt: skip
    propeller = _add(act, "propeller", diameter=_f(prop.diameter_m), right="true")
    _add(propeller, "mesh", filename=PROPELLER_MESH, scale="1")
    _add(propeller, "material", name=MATERIAL)
    _add(propeller, "look", name=LOOK)
    _add(act, "rotor_dynamics", type="zero_order")
    model = _add(act, "thrust_model", type="quadratic")
    # T = (1 − t) K_T(J₀) ρ n² D⁴ with n = ω/(2π)
    _add(model, "thrust_coeff", value=_f((1 - prop.thrust_deduction) * prop.kt[0] * rho * prop.diameter_m**4
                                          / (4 * math.pi**2)))  # fmt: skip
    prop_x = -(design.hull.length_m - vehicle.derivatives.mass_properties.cb_from_nose_m)
    _add(act, "origin", xyz=_vec([prop_x, 0.0, 0.0]), rpy="0 0 0")
    _add(act, "link", name="base_link")
    _add(robot, "world_transform", xyz="0 0 5", rpy="0 0 0")

    products = float(np.max(np.abs(k.added_mass - np.diag(np.diag(k.added_mass)))))
    notes = (
        "frames: NED world, the robot's axes x forward, y starboard, z down: SNAME's, no sign changes",
        "reference point: the base link's origin is the centre of buoyancy (the cylinder's centre); <cg> "
        "puts the CG there, <inertia> is the inertia about the CG in its principal axes (<cg>'s pitch)",
        "ignored by Stonefish: AUVSIM's added mass M_A (diagonal "
        f"{_vec(np.diag(k.added_mass))}, largest product {products:.3g}; Stonefish fits an ellipsoid "
        "to the geometry and computes its own), the hull's terms but Xuu, Yvv, Zww (its body forces are "
        "its own surface integral, weighted by quadratic_drag: the rotary drag and roll damping come "
        "from the same integral), the fins' drag (Stonefish's rudder drag is alpha times its lift, "
        "drag_coeff is not used)",
        "drag: Stonefish's surface integral goes with the speed cubed (v|v|(-v.n)A in "
        "SolidEntity::ComputeHydrodynamicForcesSurface, stonefish b21eb8e): quadratic_drag matches "
        f"Xuu u|u|, Yvv v|v|, Zww w|w| at the export speed {u0:.6g} m/s (the flow's speed in a turn), "
        "a drag (u/U0) times AUVSIM's at another speed",
        f"buoyancy: the cylinder of the hull's volume {vehicle.volume_m3:.6g} m^3 (radius {radius:.6g} m, "
        f"height {height:.6g} m) in the main scenario's water; set its <water density="
        f'"{rho:.6g}"/> and gravity {design.fluid.gravity_m_s2:.6g} m/s^2 (the design\'s)',
        f"include it in a main scenario that defines the material '{MATERIAL}' (any density: mass, inertia "
        f"and CG are given); the rudders' and propeller's visual meshes {FIN_MESH} and {PROPELLER_MESH} are "
        "the user's (Stonefish needs a mesh; it carries no force); <world_transform> puts the robot at 5 m",
        "fins: a rudder actuator per fin at the pair's lift point and roll arm, set each to AUVSIM's "
        "deflection (rudder > 0 to starboard, stern plane > 0 dives; 'inverted' on the fins whose frame "
        "turns the other way)",
        "propeller: set the thruster's setpoint to the trim rate above (rad/s)",
    )
    head = header_lines(vehicle, "stonefish", WRITTEN_FOR, dropped_shares(vehicle), notes)
    ET.indent(root)
    comment = "\n".join(line.replace("--", "- -") for line in head)
    return f'<?xml version="1.0"?>\n<!--\n{comment}\n-->\n{ET.tostring(root, encoding="unicode")}\n'
