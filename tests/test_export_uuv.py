"""The uuv_simulator / DAVE export read back as ROS reads it and flown through uuv_simulator's own law.

``xacro`` expands the file and ``yourdfpy`` loads the URDF (links, joints, inertials); the plugins'
blocks are read from the expanded URDF. The force law is transcribed from uuvsimulator/
uuv_simulator ``uuv_gazebo_plugins/src/``: ``HydrodynamicModel.cc`` (``HMFossen``: ``ToNED``,
``ComputeDampingMatrix``, ``ComputeAddedCoriolisMatrix``, the force added at the link's centre of
mass, the buoyancy at ``center_of_buoyancy``), ``FinPlugin.cc`` and ``LiftDragModel.cc``
(``LiftDragTwoLines::compute``, in the fin link's turned frame), ``ConversionFunctionBasic``
(rotorConstant ω|ω|); the rigid body is Gazebo's (M_RB from the inertial, its Coriolis from M_RB),
the plugin's explicit added mass taken in its dt → 0 limit. Integrated by scipy with the fin
angles of AUVSIM's run of the kept model (as tests/test_export_gz_sim.py).
"""

from __future__ import annotations

import io
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import xacro
import yourdfpy
from scipy.integrate import solve_ivp
from test_export_gz_sim import (
    FIN_LIMIT_DEG,
    TURN,
    ZIGZAG,
    auvsim_run,
    euler_kinematics,
    header_number,
    less_fin_law,
    overshoots,
    round_trip_design,
    skew,
    tactical_diameter,
)

from auvsim_core.dynamics.rhs import coriolis_matrix, cross_flow_forces, hydrodynamic_forces, reference_rhs
from auvsim_core.export.simulators import uuv
from auvsim_core.export.simulators.vehicle import ExportVehicle, export_vehicle

NED = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])  # HydrodynamicModel::ToNED on (v, ω)


def numbers(el: ET.Element, tag: str) -> np.ndarray:
    text = el.findtext(tag)
    assert text is not None, f"no <{tag}>"
    return np.array([float(x) for x in text.split()])


def axis_rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    a = axis / np.linalg.norm(axis)
    k = skew(a)
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


class UuvVehicle:
    """uuv_simulator's model of the file (FLU link axes, a z-up world)."""

    def __init__(self, path: Path) -> None:
        text = path.read_text()
        self.header = text.split("-->")[0]
        urdf = xacro.process_file(str(path)).toprettyxml(indent="  ")
        robot = yourdfpy.URDF.load(io.StringIO(urdf), build_scene_graph=False, load_meshes=False)
        ns = robot.robot.name
        base = robot.link_map[f"{ns}/base_link"].inertial
        self.mass = float(base.mass)
        self.rg = base.origin[:3, 3]
        ic = base.inertia
        m, rg = self.mass, self.rg
        self.m_rb = np.block([[m * np.eye(3), -m * skew(rg)], [m * skew(rg), ic - m * skew(rg) @ skew(rg)]])
        root = ET.fromstring(urdf)
        hydro = root.find(".//plugin[@filename='libuuv_underwater_object_ros_plugin.so']/link")
        assert hydro is not None
        model = hydro.find("hydrodynamic_model")
        assert model is not None and model.findtext("type") == "fossen"
        self.ma = numbers(model, "added_mass").reshape(6, 6)
        self.d_lin = numbers(model, "linear_damping").reshape(6, 6)
        self.d_fwd = numbers(model, "linear_damping_forward_speed").reshape(6, 6)
        self.d_nl = numbers(model, "quadratic_damping")
        self.volume = float(hydro.findtext("volume") or "")
        self.cob = numbers(hydro, "center_of_buoyancy")
        plugin = root.find(".//plugin[@filename='libuuv_underwater_object_ros_plugin.so']")
        assert plugin is not None
        self.rho = float(plugin.findtext("fluid_density") or "")
        self.g = header_number(self.header, r"gravity ([\d.]+) m/s")
        self.m_total = self.m_rb + NED[:, None] * self.ma * NED[None, :]
        self.fins = []
        for fp in root.findall(".//plugin[@filename='libuuv_fin_ros_plugin.so']"):
            joint = robot.joint_map[fp.findtext("joint_name") or ""]
            ld = fp.find("liftdrag")
            assert ld is not None and ld.findtext("type") == "TwoLines"
            self.fins.append(
                {
                    "origin": joint.origin,
                    "axis": np.asarray(joint.axis, dtype=float),
                    "pair": "rudder" if "rudder" in joint.name else "stern_plane",
                    **{
                        t: float(ld.findtext(t) or "")
                        for t in (
                            "area",
                            "fluid_density",
                            "a0",
                            "alpha_stall",
                            "cla",
                            "cla_stall",
                            "cda",
                            "cda_stall",
                        )
                    },
                }
            )
        thruster = root.find(".//plugin[@filename='libuuv_thruster_ros_plugin.so']")
        assert thruster is not None
        th = thruster.find("conversion")
        assert th is not None and th.findtext("type") == "Basic"
        self.rotor = float(th.findtext("rotorConstant") or "")
        # ThrusterPlugin: the thrust along the joint's axis, at the propeller link (on the hull's axis)
        self.thrust_axis = np.asarray(robot.joint_map[thruster.findtext("jointName") or ""].axis, dtype=float)
        self.omega = header_number(self.header, r"= ([\d.]+) rad/s")

    def hydro_wrench(self, nu: np.ndarray) -> np.ndarray:
        """HMFossen: τ = −D ν − C_A ν in SNAME axes, back to the link's; the force at the CG."""
        v = NED * nu
        d = -(self.d_lin + v[0] * self.d_fwd)
        d[np.diag_indices(6)] += -self.d_nl * np.abs(v)
        ab = self.ma @ v
        sa = -skew(ab[:3])
        ca = np.block([[np.zeros((3, 3)), sa], [sa, -skew(ab[3:])]])
        tau = NED * (-d @ v - ca @ v)
        tau[3:] += np.cross(self.rg, tau[:3])  # AddRelativeForce: at the centre of mass
        return tau

    def fin_wrench(self, nu: np.ndarray, dr: float, ds: float) -> np.ndarray:
        """FinPlugin + LiftDragTwoLines in the fin link's frame, the link turned by its joint."""
        out = np.zeros(6)
        for f in self.fins:
            pos = f["origin"][:3, 3]
            rot = f["origin"][:3, :3] @ axis_rotation(f["axis"], dr if f["pair"] == "rudder" else ds)
            vel = nu[:3] + np.cross(nu[3:], pos)
            normal = rot[:, 2]
            in_plane = np.cross(normal, np.cross(vel, normal))
            vel_l = rot.T @ in_plane
            angle = math.atan2(vel_l[1], vel_l[0])
            if angle > math.pi / 2:
                angle, vel_l = angle - math.pi, -vel_l
            elif angle < -math.pi / 2:
                angle, vel_l = angle + math.pi, -vel_l
            alpha = angle + f["a0"]
            q = 0.5 * f["fluid_density"] * (vel_l @ vel_l)
            assert abs(alpha) <= f["alpha_stall"]
            cl, cd = f["cla"] * alpha, f["cda"] * alpha
            lift_dir = -np.cross([0.0, 0.0, 1.0], vel_l)
            lift_dir /= np.linalg.norm(lift_dir)
            force_l = cl * q * f["area"] * lift_dir - cd * q * f["area"] * vel_l / np.linalg.norm(vel_l)
            force = rot @ force_l
            out[:3] += force
            out[3:] += np.cross(pos, force)
        return out

    def nu_dot(self, nu: np.ndarray, phi: float, theta: float, dr: float, ds: float) -> np.ndarray:
        mv = self.m_rb @ nu
        c = np.zeros((6, 6))  # the rigid body's Coriolis (Fossen 2011, Theorem 3.2)
        c[:3, 3:] = -skew(mv[:3])
        c[3:, :3] = -skew(mv[:3])
        c[3:, 3:] = -skew(mv[3:])
        down = np.array([math.sin(theta), -math.cos(theta) * math.sin(phi), -math.cos(theta) * math.cos(phi)])
        grav = self.mass * self.g * down
        buoy = -self.rho * self.g * self.volume * down
        tau = self.hydro_wrench(nu) + self.fin_wrench(nu, dr, ds) - c @ nu
        tau[:3] += self.rotor * abs(self.omega) * self.omega * self.thrust_axis  # ConversionFunctionBasic
        tau[:3] += grav + buoy
        tau[3:] += np.cross(self.rg, grav) + np.cross(self.cob, buoy)
        return np.linalg.solve(self.m_total, tau)


def fly(
    vehicle: UuvVehicle, t: np.ndarray, rudder: np.ndarray, stern: np.ndarray, speed: float
) -> dict[str, np.ndarray]:
    def rhs(time: float, y: np.ndarray) -> np.ndarray:
        dr, ds = np.interp(time, t, rudder), np.interp(time, t, stern)
        return np.concatenate([vehicle.nu_dot(y[:6], y[9], y[10], dr, ds), euler_kinematics(y[:6], *y[9:])])

    y0 = np.zeros(12)
    y0[0] = speed
    sol = solve_ivp(rhs, (t[0], t[-1]), y0, t_eval=t, rtol=1e-5, atol=1e-7, max_step=0.5)
    assert sol.success
    return {"t": sol.t, "x": sol.y[6], "y": -sol.y[7], "psi_deg": -np.degrees(sol.y[11])}


@pytest.fixture(scope="module")
def fig5(tmp_path_factory: pytest.TempPathFactory) -> tuple[ExportVehicle, Path]:
    design = round_trip_design("fig5-myring")
    vehicle = export_vehicle(design, 1.0, uuv.REDUCTIONS)
    path = tmp_path_factory.mktemp("uuv") / "fig5-myring.xacro"
    path.write_text(uuv.write_xacro(vehicle))
    return vehicle, path


def test_the_xacro_expands_and_loads_as_a_urdf(fig5: tuple[ExportVehicle, Path]) -> None:
    vehicle, path = fig5
    robot = yourdfpy.URDF.load(
        io.StringIO(xacro.process_file(str(path)).toprettyxml()), build_scene_graph=False, load_meshes=False
    )
    assert robot.link_map["fig5-myring/base_link"].inertial.mass == pytest.approx(
        vehicle.kept.mass_kg, rel=1e-9
    )
    joints = [f"fig5-myring/{f[0]}_joint" for f in uuv.FINS] + ["fig5-myring/propeller_joint"]
    assert sorted(robot.joint_map) == sorted(joints)
    upper = robot.joint_map["fig5-myring/upper_rudder_joint"]
    assert upper.limit.upper == pytest.approx(math.radians(FIN_LIMIT_DEG), rel=1e-9)  # the servo's limit


def test_round_trip_turn_and_zigzag(fig5: tuple[ExportVehicle, Path]) -> None:
    vehicle, path = fig5
    sim = UuvVehicle(path)
    turn = auvsim_run(vehicle, TURN, 30.0)
    cols = turn.run.columns
    path_ = fly(sim, cols.kernel("t")[::20], cols.kernel("rudder")[::20], cols.kernel("stern")[::20], 1.0)
    assert tactical_diameter(path_, TURN["start_s"]) == pytest.approx(
        turn.metrics["tactical_diameter_m"], rel=0.05
    )
    zig = auvsim_run(vehicle, ZIGZAG, 20.0)  # the third reversal at 17.5 s closes the second swing
    cols = zig.run.columns
    t = cols.kernel("t")[::20]
    path_ = fly(sim, t, cols.kernel("rudder")[::20], cols.kernel("stern")[::20], 1.0)
    theirs = overshoots(path_, t, cols.kernel("rudder_cmd")[::20], ZIGZAG["switch_deg"], ZIGZAG["start_s"])[
        :2
    ]
    ours = zig.metrics["overshoot_angles_deg"][:2]
    assert len(ours) == 2 and np.abs(np.array(theirs) - ours).max() < 1.0


def test_remus100s_round_trip_is_the_kept_model_plus_the_fin_law_the_header_states(tmp_path: Path) -> None:
    # remus100's 20/20 zigzag: the file's second overshoot is 5.8 deg off AUVSIM's kept model's (the
    # bench's figure); the cause is TwoLines' lift, normal to the local flow with its speed squared,
    # the term the header adds (the plugin's force at the centre of mass moves it by 0.2 deg): with
    # that term taken out of uuv_simulator's law the round trip meets the bounds
    vehicle = export_vehicle(round_trip_design("remus100"), 1.0, uuv.REDUCTIONS)
    path = tmp_path / "remus100.xacro"
    path.write_text(uuv.write_xacro(vehicle))
    sim = less_fin_law(UuvVehicle, vehicle.kept, sweep=False)(path)
    turn = auvsim_run(vehicle, TURN, 30.0)
    cols = turn.run.columns
    flown = fly(sim, cols.kernel("t")[::20], cols.kernel("rudder")[::20], cols.kernel("stern")[::20], 1.0)
    ours_td = turn.metrics["tactical_diameter_m"]
    assert tactical_diameter(flown, TURN["start_s"]) == pytest.approx(ours_td, rel=0.05)
    zig = auvsim_run(vehicle, ZIGZAG, 20.0)
    cols = zig.run.columns
    t = cols.kernel("t")[::20]
    flown = fly(sim, t, cols.kernel("rudder")[::20], cols.kernel("stern")[::20], 1.0)
    command = cols.kernel("rudder_cmd")[::20]
    theirs = overshoots(flown, t, command, ZIGZAG["switch_deg"], ZIGZAG["start_s"])[:2]
    ours = zig.metrics["overshoot_angles_deg"][:2]
    assert len(ours) == 2 and np.abs(np.array(theirs) - ours).max() < 1.0


def sample_states(vehicle: ExportVehicle) -> np.ndarray:
    """States (FRD, with fin angles) where uuv_simulator's law and AUVSIM's kept model agree.

    Set 1: fins at 0, no roll, v = −x_r r and w = x_s q, so that each fin's flow is along the axis
    (TwoLines gives no lift, as AUVSIM); every hull term but Kup is nonzero there. Set 2: a straight
    run with the fins deflected (each fin's flow is the surge: TwoLines gives the deflection's lift
    alone, normal to the axis, as AUVSIM; with rates, the fins off the axis would see u ± q z, u ∓ r y,
    a roll moment AUVSIM's pairs lack). Set 3: small velocities (1e-3) but p, where the incidence's and
    roll's lift are first order and TwoLines' departures (lift normal to the local flow, the fins'
    own flow speeds) are second order; there the roll rate is real (a fin's incidence p y/u, its
    departure (p y/u)² of its lift).
    """
    rng = np.random.default_rng(22)
    n = 6
    rows = rng.uniform(-1, 1, (3 * n, 8)) * np.array([0.0, 0.0, 0.0, 0.0, 0.15, 0.15, 0.1, 0.1])
    rows[:, 0] = rng.uniform(0.8, 1.2, 3 * n)
    rows[:n, 1] = -vehicle.kept.x_rudder_m * rows[:n, 5]
    rows[:n, 2] = vehicle.kept.x_stern_m * rows[:n, 4]
    rows[:n, 6:] = 0.0
    rows[n : 2 * n, 1:6] = 0.0
    rows[2 * n :, 1:6] = rng.uniform(-1e-3, 1e-3, (n, 5))
    rows[2 * n :, 3] = rng.uniform(-0.3, 0.3, n)  # Kpp p|p| is seen only at a real roll rate
    return rows


def gaps(sim: UuvVehicle, vehicle: ExportVehicle, rows: np.ndarray) -> np.ndarray:
    """|ν̇ of the file (uuv_simulator's law) − ν̇ of AUVSIM's kept model| at each state, FRD [SI/s].

    AUVSIM's side carries the one moment uuv_simulator's law adds by design: the plugin's hull force
    (damping and the added-mass couple) applied at the centre of mass, r_g × F (the header states it).
    """
    flu = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])
    k = vehicle.kept
    m_inv = np.linalg.inv(k.rigid_body_mass() + k.added_mass)
    r_g = np.array([k.xg_m, 0.0, k.zg_m])
    out = []
    for row in rows:
        nu = row[:6]
        y = np.concatenate([nu, [0, 0, 5.0, 0.05, -0.04, 0.0]])
        ours, _ = reference_rhs(k, y, row[6], row[7], vehicle.trim_rps, np.zeros((1, 3)))
        hull = (
            hydrodynamic_forces(k, nu)
            + cross_flow_forces(k, nu)
            - coriolis_matrix(k.coupling_mass(), nu) @ nu
        )
        ours_at_cg = ours[:6] + m_inv @ np.concatenate([np.zeros(3), np.cross(r_g, hull[:3])])
        theirs = flu * sim.nu_dot(flu * nu, 0.05, 0.04, row[6], row[7])
        out.append(np.abs(ours_at_cg - theirs))
    return np.array(out)


NOT_SIGNED = {"mass", "ixx", "iyy", "izz", "radius", "length", "width", "height", "volume", "area",
              "fluid_density", "lower", "upper", "velocity", "effort", "alpha_stall", "cla_stall", "fin_id",
              "thrusterID", "debug", "neutrally_buoyant"}  # fmt: skip
"""Magnitudes (a negative one is refused, not a sign convention) and indices; cla_stall acts past
alpha_stall = 90°: never."""


def test_each_exported_term_flipped_breaks_the_round_trip(
    fig5: tuple[ExportVehicle, Path], tmp_path: Path
) -> None:
    vehicle, path = fig5
    rows = sample_states(vehicle)
    base = gaps(UuvVehicle(path), vehicle, rows)
    n = len(rows) // 3
    assert base[: 2 * n].max() < 1e-6  # sets 1 and 2: the same law to round-off
    assert base[2 * n :].max() < 1e-3  # set 3: TwoLines' departures, second order
    text = path.read_text()
    head, body = text.split("-->", 1)
    broken_path = tmp_path / "fig5-myring.xacro"
    flipped = []
    for hit in re.finditer(r"(?<=[\"> ])(-?\d[\d.]*(?:e-?\d+)?)(?=[\"< ])", body):
        value = float(hit[1])
        before = body[: hit.start()]
        element = before.rsplit("<", 1)[1]
        tag = str(re.match(r"[\w:]+", element)[0])  # type: ignore[index]
        attr = tag if ">" in element else element.rsplit('="', 1)[0].split()[-1]
        # the base link's visual and collision poses (buoyancy is the plugin's volume), the propeller
        # joint's origin (its thrust is along the axis: no moment) and the half turns of the fins'
        # frames (a turn of -pi is one of pi) carry nothing a sign could change
        visual = tag == "origin" and before.rfind("<visual>") > before.rfind("</visual>")
        collision = tag == "origin" and before.rfind("<collision>") > before.rfind("</collision>")
        on_axis = tag == "origin" and "propeller_joint" in before[before.rfind("<joint") :]
        half_turn = attr == "rpy" and abs(abs(value) - math.pi) < 1e-9
        if value == 0.0 or {attr, tag} & NOT_SIGNED or visual or collision or on_axis or half_turn:
            continue
        broken_path.write_text(head + "-->" + body[: hit.start(1)] + repr(-value) + body[hit.end(1) :])
        gap = gaps(UuvVehicle(broken_path), vehicle, rows)
        assert np.any(gap > 10.0 * base + 1e-6), f"<{element[:40]}> {value} flipped went unseen"
        flipped.append(attr)
    assert {"added_mass", "linear_damping_forward_speed", "quadratic_damping", "cla", "rotorConstant", "xyz",
            "rpy"} <= set(flipped)  # fmt: skip
