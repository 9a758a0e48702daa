"""The Stonefish export read back against what Stonefish's scenario parser reads, and its laws fed from it.

The tags are transcribed from patrykcieslak/stonefish ``Library/src/core/ScenarioParser.cpp``
(``ParseRobot``, ``ParseSolid`` for the links, ``ParseActuator`` for ``rudder`` and ``thruster``,
``ParseLooks``, ``ParseTransform``) and ``docs/scenario.rst`` (an include file: looks and robots at its
root): each element the file has is one the parser reads there, with the attributes it queries, and
each obligatory one is present. The laws are transcribed from ``SolidEntity.cpp``
(``ComputeHydrodynamicForcesSurface``'s quadratic drag over the mesh, ``CorrectHydrodynamicForces``),
``Cylinder.cpp`` (the mesh: a prism of ``max(ceil(2πr/0.1), 32)`` sides), ``Rudder.cpp``
(``Rudder::Update``, ``setSetpoint``) and ``ActuatorDynamics.h`` (``QuadraticThrust``), fed only from
the parsed file and compared with AUVSIM's kept model.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import replace

import numpy as np
import pytest
from test_export_gz_sim import skew

from auvsim_core.api import library, load_design
from auvsim_core.dynamics.rhs import fin_forces, propeller_thrust
from auvsim_core.export.simulators import stonefish
from auvsim_core.export.simulators.vehicle import ExportVehicle, export_vehicle

# element: (obligatory attributes, optional attributes, children it may have)
ORIGIN = ({"xyz", "rpy"}, set(), set())
PARSER: dict[str, tuple[set[str], set[str], set[str]]] = {
    "scenario": (set(), set(), {"looks", "robot"}),
    "looks": (set(), set(), {"look"}),
    "looks/look": (
        {"name", "roughness"},
        {"rgb", "hsv", "temperature", "gray", "metalness", "reflectivity", "texture", "normal_map"},
        set(),
    ),
    "look": ({"name"}, {"uv_mode", "uv_scale"}, set()),  # a body's or a mesh's
    "robot": (
        {"name", "fixed", "self_collisions"},
        {"algorithm"},
        {"base_link", "link", "joint", "sensor", "actuator", "world_transform"},
    ),
    "base_link": (
        {"name", "type"},
        {"physics", "buoyant", "collisions"},
        {
            "dimensions",
            "origin",
            "material",
            "look",
            "mass",
            "inertia",
            "cg",
            "hydrodynamics",
            "physical",
            "visual",
        },
    ),
    "dimensions": ({"radius", "height"}, {"thickness"}, set()),  # type="cylinder"
    "origin": ORIGIN,
    "cg": ORIGIN,
    "world_transform": ORIGIN,
    "material": ({"name"}, set(), set()),
    "mass": ({"value"}, set(), set()),
    "inertia": ({"xyz"}, set(), set()),
    "hydrodynamics": (set(), {"viscous_drag", "quadratic_drag"}, set()),
    "actuator": (
        {"name", "type"},
        set(),
        {"specs", "visual", "origin", "link", "propeller", "rotor_dynamics", "thrust_model", "watchdog"},
    ),
    "rudder/specs": (
        {"drag_coeff", "lift_coeff", "max_angle", "area"},
        {"inverted", "stall_angle", "max_angular_rate"},
        set(),
    ),
    "thruster/specs": ({"max_setpoint"}, {"inverted_setpoint", "normalized_setpoint"}, set()),
    "visual": (set(), set(), {"mesh", "material", "look", "origin"}),
    "mesh": ({"filename"}, {"scale"}, set()),
    "link": ({"name"}, set(), set()),
    "propeller": ({"diameter", "right"}, set(), {"mesh", "material", "look"}),
    "rotor_dynamics": ({"type"}, set(), set()),  # zero_order: no parameters
    "thrust_model": ({"type"}, set(), {"thrust_coeff"}),  # quadratic: thrust_coeff
    "thrust_coeff": ({"value"}, set(), set()),
}
OBLIGATORY = {
    "base_link": {"dimensions", "origin", "material", "look"},
    "rudder": {"specs", "visual", "origin", "link"},
    "thruster": {"specs", "propeller", "rotor_dynamics", "thrust_model", "origin", "link"},
    "robot": {"base_link", "world_transform"},
    "visual": {"mesh", "material"},
    "propeller": {"mesh", "material"},
}


def check(el: ET.Element, actuator: str = "", parent: str = "") -> None:
    """``el`` and its children are what the parser reads at their place."""
    key = (
        f"{actuator}/{el.tag}" if el.tag == "specs" else f"{parent}/{el.tag}" if parent == "looks" else el.tag
    )
    assert key in PARSER, f"<{el.tag}> is not read by Stonefish's parser here"
    required, optional, children = PARSER[key]
    assert required <= set(el.attrib), f"<{el.tag}> lacks {required - set(el.attrib)}"
    assert set(el.attrib) <= required | optional, f"<{el.tag}>: {set(el.attrib) - required - optional}"
    kind = el.get("type", "") if el.tag == "actuator" else el.tag
    assert OBLIGATORY.get(kind, set()) <= {c.tag for c in el}, f"<{el.tag}> lacks {OBLIGATORY[kind]}"
    for c in el:
        assert c.tag in children, f"<{c.tag}> is not read inside <{el.tag}>"
        check(c, el.get("type", "") if el.tag == "actuator" else actuator, el.tag)


def numbers(text: str | None) -> np.ndarray:
    assert text is not None
    return np.array([float(x) for x in text.split()])


def rotation(rpy: np.ndarray) -> np.ndarray:
    """ParseTransform: Quaternion(yaw, pitch, roll), R = R_z(ψ) R_y(θ) R_x(φ)."""
    (cf, sf), (ct, st), (cp, sp) = ((math.cos(a), math.sin(a)) for a in rpy)
    rx = np.array([[1, 0, 0], [0, cf, -sf], [0, sf, cf]])
    ry = np.array([[ct, 0, st], [0, 1, 0], [-st, 0, ct]])
    rz = np.array([[cp, -sp, 0], [sp, cp, 0], [0, 0, 1]])
    return rz @ ry @ rx


class StonefishVehicle:
    """What Stonefish makes of the file (the robot's frames: x forward, z down)."""

    def __init__(self, text: str) -> None:
        self.header = text.split("-->")[0]
        root = ET.fromstring(text.split("-->", 1)[1])
        check(root)
        robot = root.find("robot")
        assert robot is not None
        base = robot.find("base_link")
        assert base is not None and base.get("type") == "cylinder" and base.get("physics") == "submerged"
        dims = base.find("dimensions")
        assert dims is not None
        self.radius, self.height = float(dims.get("radius", "")), float(dims.get("height", ""))
        self.axis = rotation(numbers(base.find("origin").get("rpy"))) @ [0.0, 0.0, 1.0]  # type: ignore[union-attr]
        self.mass = float(base.find("mass").get("value", ""))  # type: ignore[union-attr]
        cg = base.find("cg")
        assert cg is not None
        self.rg = numbers(cg.get("xyz"))
        turn = rotation(numbers(cg.get("rpy")))
        self.inertia = turn @ np.diag(numbers(base.find("inertia").get("xyz"))) @ turn.T  # type: ignore[union-attr]
        hydro = base.find("hydrodynamics")
        assert hydro is not None
        self.cd = numbers(hydro.get("quadratic_drag"))
        self.cf = numbers(hydro.get("viscous_drag"))
        self.rudders = []
        for act in robot.findall("actuator[@type='rudder']"):
            specs, origin = act.find("specs"), act.find("origin")
            assert specs is not None and origin is not None
            self.rudders.append({
                "name": act.get("name"),
                "pos": numbers(origin.get("xyz")),
                "rot": rotation(numbers(origin.get("rpy"))),
                "inverted": specs.get("inverted") == "true",
                **{k: float(specs.get(k, "")) for k in ("lift_coeff", "area", "max_angle", "stall_angle")},
            })  # fmt: skip
        th = robot.find("actuator[@type='thruster']")
        assert th is not None
        self.kt = float(th.find("thrust_model/thrust_coeff").get("value", ""))  # type: ignore[union-attr]
        self.rho = float(re.findall(r'<water density="([\d.]+)"', self.header)[0])

    def rigid_body_mass(self) -> np.ndarray:
        """M_RB about the body origin from the overridden mass, CG and inertia (Fossen 2011, Eq. 3.44)."""
        m, rg = self.mass, self.rg
        return np.block(
            [[m * np.eye(3), -m * skew(rg)], [m * skew(rg), self.inertia - m * skew(rg) @ skew(rg)]]
        )

    def drag(self, velocity: np.ndarray) -> np.ndarray:
        """The quadratic drag of the cylinder's mesh at a body velocity (no rotation), body axes."""
        n = max(math.ceil(2 * math.pi * self.radius / 0.1), 32)
        # the faces: n side rectangles and the two end caps, outward normals and areas (the prism's
        # axis the cylinder's, turned by the base link's origin)
        side = 2 * self.radius * math.sin(math.pi / n) * self.height
        angles = 2 * math.pi * (np.arange(n) + 0.5) / n
        ex = self.axis
        e1 = np.cross(ex, [0.0, 0.0, 1.0]) if abs(ex[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(ex, e1)
        cap = n * self.radius**2 * math.sin(2 * math.pi / n) / 2
        faces = [(math.cos(a) * e1 + math.sin(a) * e2, side) for a in angles] + [(ex, cap), (-ex, cap)]
        vc = -velocity  # the fluid's velocity relative to the face
        fdq = np.zeros(3)
        for normal, area in faces:
            vn = vc @ normal
            if vn < -1e-12:
                fdq += vc * np.linalg.norm(vc) * -vn * area
        weight = np.abs(fdq / np.linalg.norm(fdq)) @ self.cd  # CorrectHydrodynamicForces
        return 0.5 * self.rho * weight * fdq

    def rudder_wrench(self, u: float, dr: float, ds: float) -> np.ndarray:
        """Rudder::Update in a straight run at u, the moments about the body origin (the CB)."""
        out = np.zeros(6)
        for f in self.rudders:
            setpoint = dr if "rudder" in f["name"] else ds
            theta = float(np.clip(-setpoint if f["inverted"] else setpoint, -f["max_angle"], f["max_angle"]))
            rot = f["rot"] @ rotation(np.array([0.0, 0.0, theta]))
            vel = rot.T @ np.array([u, 0.0, 0.0])  # absVel − fluidVel, in the rudder's frame
            angle = math.atan2(vel[1], vel[0])
            if abs(angle) > math.pi / 2:
                angle = math.atan2(-vel[1], -vel[0])
            lift = angle * (vel @ vel) * 0.5 * f["area"] * self.rho * f["lift_coeff"]
            lift_v = np.cross([0.0, 0.0, -1.0], vel)
            lift_v *= lift / np.linalg.norm(lift_v)
            drag_v = -vel / np.linalg.norm(vel) * angle * lift
            if abs(angle) > f["stall_angle"]:
                lift_v = np.zeros(3)
            force = rot @ (lift_v + drag_v)
            out[:3] += force
            out[3:] += np.cross(f["pos"], force)
        return out


@pytest.fixture(scope="module")
def fig5() -> tuple[ExportVehicle, StonefishVehicle, str]:
    design = load_design(library.load("designs", "fig5-myring"))
    vehicle = export_vehicle(design, 1.0, stonefish.REDUCTIONS)
    text = stonefish.write_scn(vehicle)
    return vehicle, StonefishVehicle(text), text


def test_the_file_is_what_stonefishs_parser_reads(fig5: tuple) -> None:
    vehicle, sim, text = fig5
    root = ET.fromstring(text.split("-->", 1)[1])
    root.find("robot/base_link/mass").set("kg", "37")  # type: ignore[union-attr]  # the check sees a stray one
    with pytest.raises(AssertionError, match="mass"):
        check(root)
    assert sim.mass == pytest.approx(vehicle.kept.mass_kg, rel=1e-12)
    assert math.pi * sim.radius**2 * sim.height == pytest.approx(vehicle.volume_m3, rel=1e-9)  # buoyancy
    assert np.allclose(sim.axis, [1.0, 0.0, 0.0])  # the cylinder along the body's x
    k = vehicle.kept
    assert sim.rigid_body_mass() == pytest.approx(k.rigid_body_mass(), abs=1e-9)  # CB inertia, CG
    assert len(sim.rudders) == 4 and all(
        f["max_angle"] == pytest.approx(k.max_deflection_rad) for f in sim.rudders
    )


def test_the_principal_axes_turn_the_inertia_about_the_cg(fig5: tuple) -> None:
    vehicle, _, _ = fig5
    aft = replace(vehicle, kept=replace(vehicle.kept, xg_m=-0.04))  # a product I_xz = m x_g z_g about the CG
    moments, pitch = stonefish.principal_inertia(aft)
    k = aft.kept
    rg = np.array([k.xg_m, 0.0, k.zg_m])
    i_g = np.diag(k.inertia_kg_m2) - k.mass_kg * (
        rg @ rg * np.eye(3) - np.outer(rg, rg)
    )  # Fossen 2011, Eq. 3.37
    turn = rotation(np.array([0.0, pitch, 0.0]))  # <cg rpy>, as ParseTransform reads it
    assert i_g[0, 2] != 0.0 and turn @ np.diag(moments) @ turn.T == pytest.approx(i_g, abs=1e-12)


def test_the_drag_and_the_rudders_are_the_kept_models(fig5: tuple) -> None:
    vehicle, sim, _ = fig5
    k = vehicle.kept
    c = k.coefficient
    # at the export speed (1 m/s) the drag is AUVSIM's: axially to round-off, across within the mesh's
    # facets (the n-gon's width is 2r within 1 - cos(pi/n) = 0.5 %)
    assert sim.drag(np.array([1.0, 0.0, 0.0]))[0] == pytest.approx(c("Xuu"), rel=1e-8)  # 10 digits
    assert sim.drag(np.array([0.0, 1.0, 0.0]))[1] == pytest.approx(c("Yvv"), rel=5e-3)
    assert sim.drag(np.array([0.0, 0.0, -1.0]))[2] == pytest.approx(-c("Zww"), rel=5e-3)
    # and goes with the speed cubed, as the header says: (u/U0) times AUVSIM's at 1.2 m/s
    assert sim.drag(np.array([1.2, 0.0, 0.0]))[0] == pytest.approx(c("Xuu") * 1.2**3, rel=1e-8)
    assert np.all(sim.cf == 0.0)  # AUVSIM's drag is quadratic (friction in Xuu)
    for dr, ds in ((0.2, 0.0), (0.0, -0.15), (-0.1, 0.12)):
        ours = fin_forces(k, np.array([1.1, 0, 0, 0, 0, 0.0]), dr, ds)
        theirs = sim.rudder_wrench(1.1, dr, ds)
        lift = np.delete(theirs, 0)  # Stonefish's rudder drag (alpha times its lift) is its own
        assert lift == pytest.approx(np.delete(ours, 0), abs=1e-8), (dr, ds)  # 10 digits
        assert theirs[0] < 0.0
    assert sim.kt * (2 * math.pi * vehicle.trim_rps) ** 2 == pytest.approx(
        propeller_thrust(k, vehicle.trim_rps, 1.0), rel=1e-9
    )


def test_each_fin_frame_flipped_breaks_the_rudders(fig5: tuple) -> None:
    vehicle, _, text = fig5
    body = text.split("-->", 1)[1]
    k = vehicle.kept
    ours = fin_forces(k, np.array([1.0, 0, 0, 0, 0, 0.0]), 0.2, 0.1)
    seen = 0
    for hit in re.finditer(r'inverted="(true|false)"|lift_coeff="([\d.]+)"|rpy="(-?1\.57\d*) 0 0"', body):
        group = next(i for i in (1, 2, 3) if hit[i] is not None)
        value = hit[group]
        flipped = {"true": "false", "false": "true"}[value] if group == 1 else repr(-float(value))
        broken = text[: len(text) - len(body)] + body[: hit.start(group)] + flipped + body[hit.end(group) :]
        theirs = StonefishVehicle(broken).rudder_wrench(1.0, 0.2, 0.1)
        assert np.abs(np.delete(theirs - ours, 0)).max() > 1e-3, hit[0]
        seen += 1
    assert seen == 4 + 4 + 2  # each fin's inverted flag and lift slope, the stern planes' half turns
