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
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import xacro
import yourdfpy
from scipy.integrate import solve_ivp
from test_export_gz_sim import (
    TURN,
    ZIGZAG,
    auvsim_run,
    euler_kinematics,
    header_number,
    overshoots,
    skew,
    tactical_diameter,
)

from auvsim_core.api import library, load_design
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
        th = root.find(".//plugin[@filename='libuuv_thruster_ros_plugin.so']/conversion")
        assert th is not None and th.findtext("type") == "Basic"
        self.rotor = float(th.findtext("rotorConstant") or "")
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
        tau[0] += self.rotor * abs(self.omega) * self.omega  # ConversionFunctionBasic, on the axis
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
    design = load_design(library.load("designs", "fig5-myring"))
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
    assert upper.limit.upper == pytest.approx(math.radians(15.0), rel=1e-9)  # the design's max deflection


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
