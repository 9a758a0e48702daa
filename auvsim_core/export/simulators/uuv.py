"""uuv_simulator / DAVE: a xacro robot with the ``fossen`` hydrodynamic model, fin and thruster plugins.

What the plugins do with each part (uuvsimulator/uuv_simulator, ``uuv_gazebo_plugins/src/``):

- ``HydrodynamicModel.cc`` (``HMFossen``): the link's velocity relative to the flow, turned into
  SNAME's axes (``ToNED``: y and z negated), gives τ = −D(ν)ν − M_A ν̇ − C_A(ν)ν with
  D = −(D_lin + u D_fwd) − diag(D_nl,ii |ν_i|): ``linear_damping`` and ``linear_damping_forward_speed``
  (36 values each, SNAME-signed, damping negative), ``quadratic_damping`` (its diagonal only),
  ``added_mass`` (36, positive), C_A from the whole M_A (Fossen 2011, Eq. 6.43); ν̇ is the filtered
  difference of the last steps (explicit). The force goes back to the link's axes and is added with
  ``AddRelativeForce`` (at the link's centre of mass), the torque with ``AddRelativeTorque``;
  buoyancy ρ g ``volume`` at ``center_of_buoyancy``.
- ``FinPlugin.cc`` and ``LiftDragModel.cc`` (``TwoLines``): the fin link's velocity in its own axes,
  in the plane normal to its z (span) axis; α = atan2(v_y, v_x); lift ½ρV²A·cla·α along −z × v, drag
  along −v; the joint's angle turns the fin link, so a deflection enters α with the flow's angle
  (one lift slope for both).
- ``ThrusterPlugin.cc`` with ``ConversionFunctionBasic``: thrust = rotorConstant·ω|ω| along the
  joint axis.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import replace

import numpy as np

from auvsim_core.export.simulators.vehicle import (
    CROSS_FLOW,
    FIN_LIFT,
    ExportVehicle,
    Reduction,
    flow_normal_fin_lift_note,
    header_lines,
    thrust_at_trim,
    without_terms,
)

OFF_DIAGONAL_QUADRATIC = ("Yrr", "Nvv", "Zqq", "Mww")
"""Quadratic terms off the diagonal: ``quadratic_damping``'s off-diagonal values are not used."""
TWO_VELOCITY_PRODUCTS = (
    "Xvr", "Xwq", "Xrr", "Xqq", "Ywp", "Ypq", "Zvp", "Zrp", "Mvp", "Mrp", "Nwp", "Npq",
)  # fmt: skip
"""Products of two velocities other than u: ``linear_damping_forward_speed`` multiplies by u alone."""


REDUCTIONS = (
    CROSS_FLOW,
    FIN_LIFT,
    Reduction(
        "off-diagonal quadratic damping Yrr r|r|, Nvv v|v|, Zqq q|q|, Mww w|w| (the plugin reads the "
        "diagonal)",
        without_terms(*OFF_DIAGONAL_QUADRATIC),
    ),
    Reduction(
        "products of two velocities other than u (Xvr, Xwq, Xrr, Xqq, Ywp, Ypq, Zvp, Zrp, Mvp, Mrp, Nwp, Npq "
        "less the added-mass couple's parts)",
        without_terms(*TWO_VELOCITY_PRODUCTS),
    ),
    Reduction(
        "the added-mass Coriolis couple built from M_A less the fins' (hydro.fin_coupling = lift): the "
        "plugin builds it from the whole added_mass",
        lambda m, u: replace(m, coupling_added_mass=None),
    ),
    Reduction(
        "the hull-fin interference's incidence over deflection factor kappa: a fin link turns with its "
        "joint, one lift slope serves deflection and incidence (the deflection's kept)",
        lambda m, u: replace(m, rudder_incidence=1.0, stern_incidence=1.0),
    ),
    Reduction(
        "K_T(J) held at its trim value (the Basic conversion's thrust goes with omega|omega| alone) and the "
        "propeller's torque K_Q",
        thrust_at_trim,
    ),
)
"""What uuv_simulator cannot hold of AUVSIM's model, in the order applied."""

WRITTEN_FOR = (
    "uuv_simulator 0.6 (ROS Melodic, Gazebo 9; archived 2023) and DAVE on it: "
    "libuuv_underwater_object_ros_plugin.so (fossen model), libuuv_fin_ros_plugin.so (TwoLines), "
    "libuuv_thruster_ros_plugin.so (Basic conversion)"
)

FINS = (
    # name, pair, span direction (SNAME FRD) of the fin from the axis, the fin link's rpy (FLU), joint axis
    ("upper_rudder", "rudder", (0.0, 0.0, -1.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    ("lower_rudder", "rudder", (0.0, 0.0, 1.0), (math.pi, 0.0, 0.0), (0.0, 0.0, -1.0)),
    ("starboard_plane", "stern_plane", (0.0, 1.0, 0.0), (math.pi / 2, 0.0, 0.0), (0.0, 0.0, 1.0)),
    ("port_plane", "stern_plane", (0.0, -1.0, 0.0), (-math.pi / 2, 0.0, 0.0), (0.0, 0.0, -1.0)),
)
"""Each fin link: its z axis along its span, its x forward; a joint angle equal to AUVSIM's deflection
(rudder > 0 to starboard, stern plane > 0 dives) about the given axis of the fin's frame."""


def _f(value: float) -> str:
    return f"{float(value) + 0.0:.10g}"


def _vec(values: object) -> str:
    return " ".join(_f(v) for v in np.ravel(np.asarray(values, dtype=float)))


def _add(parent: ET.Element, tag: str, text: str | None = None, **attrs: str) -> ET.Element:
    el = ET.SubElement(parent, tag, attrs)
    if text is not None:
        el.text = text
    return el


def _inertial(link: ET.Element, mass: float, xyz: object, inertia: np.ndarray) -> None:
    inertial = _add(link, "inertial")
    _add(inertial, "origin", xyz=_vec(xyz), rpy="0 0 0")
    _add(inertial, "mass", value=_f(mass))
    names = {"ixx": (0, 0), "ixy": (0, 1), "ixz": (0, 2), "iyy": (1, 1), "iyz": (1, 2), "izz": (2, 2)}
    _add(inertial, "inertia", **{k: _f(inertia[i, j]) for k, (i, j) in names.items()})


def write_xacro(vehicle: ExportVehicle) -> str:
    """The xacro robot of the vehicle for uuv_simulator / DAVE.

    Parameters
    ----------
    vehicle : ExportVehicle
        The design's kept model (:data:`REDUCTIONS`).

    Returns
    -------
    str
        The xacro document (its ``namespace`` argument defaults to the design's name), its header an
        XML comment.
    """
    from auvsim_core.export.simulators.gz_sim import MIN_FIN_MASS_KG, central_inertia_flu

    k = vehicle.kept
    design = vehicle.design
    rho, name = design.fluid.density_kg_m3, design.name
    robot = ET.Element("robot", {"xmlns:xacro": "http://www.ros.org/wiki/xacro", "name": name})
    _add(robot, "xacro:arg", name="namespace", default=name)
    _add(robot, "xacro:property", name="ns", value="$(arg namespace)")
    base = _add(robot, "link", name="${ns}/base_link")
    _inertial(base, k.mass_kg, [k.xg_m, 0.0, -k.zg_m], central_inertia_flu(vehicle))
    radius = design.hull.diameter_m / 2.0
    length = vehicle.volume_m3 / (math.pi * radius**2)
    for tag in ("visual", "collision"):
        el = _add(base, tag)
        _add(el, "origin", xyz="0 0 0", rpy=_vec([0, math.pi / 2, 0]))
        _add(_add(el, "geometry"), "cylinder", radius=_f(radius), length=_f(length))

    fins = vehicle.derivatives.fins
    pairs = vehicle.fin_pairs()
    small = np.eye(3) * MIN_FIN_MASS_KG * 1e-4
    gazebo = _add(robot, "gazebo")
    plugin = _add(
        gazebo, "plugin", name="${ns}_uuv_plugin", filename="libuuv_underwater_object_ros_plugin.so"
    )
    _add(plugin, "fluid_density", _f(rho))
    _add(plugin, "flow_velocity_topic", "hydrodynamics/current_velocity")
    _add(plugin, "debug", "0")
    link = _add(plugin, "link", name="${ns}/base_link")
    _add(link, "neutrally_buoyant", "0")
    _add(link, "volume", _f(vehicle.volume_m3))
    box = _add(link, "box")
    _add(box, "width", _f(design.hull.diameter_m))
    _add(box, "length", _f(design.hull.length_m))
    _add(box, "height", _f(design.hull.diameter_m))
    _add(link, "center_of_buoyancy", "0 0 0")  # the link origin is the CB
    model = _add(link, "hydrodynamic_model")
    _add(model, "type", "fossen")
    c = k.coefficient
    lin, fwd, quad = np.zeros((6, 6)), np.zeros((6, 6)), np.zeros(6)
    for i, n in ((1, "Yv"), (2, "Zw"), (3, "Kp"), (4, "Mq"), (5, "Nr")):
        lin[i, i] = c(n)
    # u ν_j terms (Fossen 2011, Eq. 8.136's D(ν)): Y = Yuv u v + Yur u r, …; SNAME-signed, as the
    # plugin reads them
    for (i, j), n in {(1, 1): "Yuv", (1, 5): "Yur", (2, 2): "Zuw", (2, 4): "Zuq", (3, 3): "Kup",
                      (4, 2): "Muw", (4, 4): "Muq", (5, 1): "Nuv", (5, 5): "Nur"}.items():  # fmt: skip
        fwd[i, j] = c(n)
    for i, n in enumerate(("Xuu", "Yvv", "Zww", "Kpp", "Mqq", "Nrr")):
        quad[i] = c(n)
    _add(model, "added_mass", _vec(k.added_mass))
    _add(model, "linear_damping", _vec(lin))
    _add(model, "linear_damping_forward_speed", _vec(fwd))
    _add(model, "quadratic_damping", _vec(quad))

    for fin, pair, span, rpy, axis in FINS:
        if pair not in fins:
            continue
        x, arm, per_pair, _ = pairs[pair]
        pos = np.array([x, 0.0, 0.0]) + arm * np.array(span)
        flu = pos * np.array([1.0, -1.0, -1.0])
        link = _add(robot, "link", name=f"${{ns}}/{fin}")
        _inertial(link, MIN_FIN_MASS_KG, [0, 0, 0], small)
        joint = _add(robot, "joint", name=f"${{ns}}/{fin}_joint", type="revolute")
        _add(joint, "origin", xyz=_vec(flu), rpy=_vec(rpy))
        _add(joint, "parent", link="${ns}/base_link")
        _add(joint, "child", link=f"${{ns}}/{fin}")
        _add(joint, "axis", xyz=_vec(axis))
        _add(joint, "limit", lower=_f(-k.max_deflection_rad), upper=_f(k.max_deflection_rad), effort="0",
             velocity=_f(k.max_rate_rad_s))  # fmt: skip
        area = fins[pair].area_m2
        per_fin = per_pair / fins[pair].n_fins
        g = _add(robot, "gazebo")
        fp = _add(g, "plugin", name=f"${{ns}}_{fin}_plugin", filename="libuuv_fin_ros_plugin.so")
        _add(fp, "fin_id", str([f[0] for f in FINS].index(fin)))
        _add(fp, "current_velocity_topic", "hydrodynamics/current_velocity")
        _add(fp, "link_name", f"${{ns}}/{fin}")
        _add(fp, "joint_name", f"${{ns}}/{fin}_joint")
        _add(_add(fp, "dynamics"), "type", "ZeroOrder")
        ld = _add(fp, "liftdrag")
        _add(ld, "type", "TwoLines")
        _add(ld, "area", _f(area))
        _add(ld, "fluid_density", _f(rho))
        _add(ld, "a0", "0")
        _add(ld, "alpha_stall", _f(math.pi / 2))  # linear lift (the kept model's): no stall
        cla = (
            -2.0 * per_fin / (rho * area)
        )  # ½ρA·cla = −(Yuudr per fin): lift along −z × v, α from the fin's frame
        _add(ld, "cla", _f(cla))
        _add(ld, "cla_stall", _f(cla))
        _add(ld, "cda", "0")
        _add(ld, "cda_stall", "0")

    prop_x = -(design.hull.length_m - vehicle.derivatives.mass_properties.cb_from_nose_m)
    link = _add(robot, "link", name="${ns}/propeller")
    _inertial(link, MIN_FIN_MASS_KG, [0, 0, 0], small)
    joint = _add(robot, "joint", name="${ns}/propeller_joint", type="continuous")
    _add(joint, "origin", xyz=_vec([prop_x, 0, 0]), rpy="0 0 0")
    _add(joint, "parent", link="${ns}/base_link")
    _add(joint, "child", link="${ns}/propeller")
    _add(joint, "axis", xyz="1 0 0")
    prop = k.propulsion
    g = _add(robot, "gazebo")
    th = _add(g, "plugin", name="${ns}_thruster_plugin", filename="libuuv_thruster_ros_plugin.so")
    _add(th, "linkName", "${ns}/propeller")
    _add(th, "jointName", "${ns}/propeller_joint")
    _add(th, "thrusterID", "0")
    _add(_add(th, "dynamics"), "type", "ZeroOrder")
    conv = _add(th, "conversion")
    _add(conv, "type", "Basic")
    # T = (1 − t) K_T(J₀) ρ n² D⁴ with n = ω/(2π): rotorConstant = (1 − t) K_T(J₀) ρ D⁴ / (4π²)
    _add(
        conv,
        "rotorConstant",
        _f((1 - prop.thrust_deduction) * prop.kt[0] * rho * prop.diameter_m**4 / (4 * math.pi**2)),
    )

    notes = (
        "frames: the links are FLU (x forward, y left, z up); the plugin turns the velocities into SNAME's "
        "axes itself (ToNED), so the coefficients are SNAME-signed as AUVSIM's",
        "reference point: the link origin is the centre of buoyancy (center_of_buoyancy 0 0 0); the "
        "plugin adds its force at the link's centre of mass (AddRelativeForce), which moves the force's "
        "moment by r_g x F",
        "added mass positive (36 values, SNAME axes); the plugin applies it from the filtered "
        "acceleration of the last steps (explicit)",
        "fins: a link per fin at the pair's lift point and roll arm, its z along the span; command each "
        "<fin>_joint with AUVSIM's deflection (rudder > 0 to starboard, stern plane > 0 dives)",
        "propeller: command the thruster with the trim rate above (rad/s)",
        f"buoyancy: the plugin's fluid_density x volume x the world's gravity; set the world's gravity "
        f"{design.fluid.gravity_m_s2:.6g} m/s^2 (the design's; Gazebo's default is 9.8)",
    )
    shares, fin_law = flow_normal_fin_lift_note(vehicle)
    head = header_lines(vehicle, "uuv", WRITTEN_FOR, shares, (*notes, fin_law))
    ET.indent(robot)
    comment = "\n".join(line.replace("--", "- -") for line in head)
    return f'<?xml version="1.0"?>\n<!--\n{comment}\n-->\n{ET.tostring(robot, encoding="unicode")}\n'
