"""The MSS export evaluated by GNU Octave and flown through MSS's equations of motion, written here.

Octave (Debian's ``octave``: ``make octave`` installs it) runs the exported function at sample
states and prints its ν̇ and its variables back as JSON. The equations are transcribed here from
the layout the file follows, MSS's ``VESSELS/models/npsauv.m`` (cybergalactic/MSS): the primes
scaled with ½ρL^k (Fossen 2021, Appendix D.2), ``MA = r3 * Tinv * MA' * Tinv``, M ν̇ = τ with the
Coriolis terms of MSS's ``m2c`` (Fossen 2021, Theorem 3.2), the restoring forces of ``gvect``
(Eq. 4.6), Euler-angle kinematics (``eulerang``, Eq. 2.18 and 2.29); fed only from the numbers
Octave read, integrated by scipy with the fin angles of AUVSIM's run of the kept model (as
tests/test_export_gz_sim.py).
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from test_export_gz_sim import (
    FIN_LIMIT_DEG,
    TURN,
    ZIGZAG,
    auvsim_run,
    euler_kinematics,
    overshoots,
    round_trip_design,
    skew,
    tactical_diameter,
)

from auvsim_core.dynamics.model import DAMPING_TERMS, FIN_TERMS, TERMS
from auvsim_core.dynamics.rhs import reference_rhs
from auvsim_core.export.simulators import mss
from auvsim_core.export.simulators.vehicle import ExportVehicle, export_vehicle

AXES, VELS = "XYZKMN", "uvwpqr"
FINS = {"Ydr": (1, 2, "r"), "Zds": (2, 2, "s"), "Mds": (4, 3, "s"), "Ndr": (5, 3, "r")}
"""npsauv's fin primes: the axis, the power of L, the pair."""


def coriolis(m: np.ndarray, nu: np.ndarray) -> np.ndarray:
    a, b = m[:3] @ nu, m[3:] @ nu
    return np.block([[np.zeros((3, 3)), -skew(a)], [-skew(a), -skew(b)]])


class MssVehicle:
    """The file's vehicle from the variables Octave printed (SI, SNAME, origin at the CB)."""

    def __init__(self, p: dict[str, float]) -> None:
        self.p = p
        half = 0.5 * p["rho"]
        length = p["L"]
        self.r_bg = np.array([p["xG"], p["yG"], p["zG"]])
        self.r_bb = np.array([p["xB"], p["yB"], p["zB"]])
        i_o = np.array(
            [
                [p["Ix"], -p["Ixy"], -p["Ixz"]],
                [-p["Ixy"], p["Iy"], -p["Iyz"]],
                [-p["Ixz"], -p["Iyz"], p["Iz"]],
            ]
        )
        m = p["mass"]
        self.m_rb = np.block([[m * np.eye(3), -m * skew(self.r_bg)], [m * skew(self.r_bg), i_o]])
        self.m_a, self.m_fin = np.zeros((6, 6)), np.zeros((6, 6))
        for i, j in np.ndindex(6, 6):
            scale = half * length ** (3 + (i >= 3) + (j >= 3))  # r3 * Tinv * MA' * Tinv
            self.m_a[i, j] = -scale * p.get(f"{AXES[i]}{VELS[j]}dot", 0.0)
            self.m_fin[i, j] = -scale * p.get(f"{AXES[i]}{VELS[j]}dot_fin", 0.0)
        self.m_total = self.m_rb + self.m_a
        self.terms = []  # (axis, dimensional coefficient, velocity indices, |.| on the last)
        for name in TERMS:
            if name in FIN_TERMS or name not in p:
                continue
            vel = [VELS.index(f) for f in name[1:]]
            power = 2 + (name[0] in "KMN") + sum(f in "pqr" for f in name[1:])
            by_speed = p["U0"] if len(vel) == 1 else 1.0
            self.terms.append((AXES.index(name[0]), half * length**power * by_speed * p[name], vel,
                               name in DAMPING_TERMS))  # fmt: skip
        self.fins = {k: (axis, half * length**power * p[k], pair) for k, (axis, power, pair) in FINS.items()}

    def nu_dot(
        self, nu: np.ndarray, phi: float, theta: float, dr: float, ds: float, n_rpm: float
    ) -> np.ndarray:
        p = self.p
        tau = np.zeros(6)
        for axis, coeff, vel, damping in self.terms:
            values = [nu[i] for i in vel]
            if damping:
                values[-1] = abs(values[-1])
            tau[axis] += coeff * math.prod(values)
        u, v, w, roll, q, r = nu
        delta = {
            "r": np.clip(dr, -p["delta_max"], p["delta_max"])
            + p["kappa_r"] * math.atan2(v + p["x_r"] * r, u),
            "s": np.clip(ds, -p["delta_max"], p["delta_max"])
            + p["kappa_s"] * math.atan2(w - p["x_s"] * q, u),
        }
        for axis, coeff, pair in self.fins.values():
            tau[axis] += coeff * u**2 * delta[pair]
        tau[3] += (self.fins["Ydr"][1] * p["y_r"] ** 2 + self.fins["Zds"][1] * p["y_s"] ** 2) * u * roll
        n = n_rpm / 60
        d = p["D_prop"]
        tau[0] += (
            (1 - p["t_prop"])
            * p["rho"]
            * d**4
            * (p["KT0"] * n * abs(n) + p["KT1"] * abs(n) * (1 - p["w_prop"]) * u / d)
        )
        tau -= coriolis(self.m_rb, nu) @ nu + coriolis(self.m_a - self.m_fin, nu) @ nu
        w_, b_ = p["W"], p["B"]
        gw, bb = w_ * self.r_bg, b_ * self.r_bb
        st, ct, sf, cf = math.sin(theta), math.cos(theta), math.sin(phi), math.cos(phi)
        tau -= np.array(
            [
                (w_ - b_) * st,
                -(w_ - b_) * ct * sf,
                -(w_ - b_) * ct * cf,
                -(gw[1] - bb[1]) * ct * cf + (gw[2] - bb[2]) * ct * sf,
                (gw[2] - bb[2]) * st + (gw[0] - bb[0]) * ct * cf,
                -(gw[0] - bb[0]) * ct * sf - (gw[1] - bb[1]) * st,
            ]
        )
        return np.linalg.solve(self.m_total, tau)

    def xdot(self, x: np.ndarray, dr: float, ds: float, n_rpm: float) -> np.ndarray:
        return np.concatenate(
            [self.nu_dot(x[:6], x[9], x[10], dr, ds, n_rpm), euler_kinematics(x[:6], *x[9:])]
        )


def octave(folder: Path, function: str, states: np.ndarray, inputs: np.ndarray) -> dict:
    """Octave calls the file at each state and prints ν̇, η̇ and the function's variables as JSON."""
    if shutil.which("octave") is None:
        pytest.fail("GNU Octave is missing: make octave (Debian's octave)")

    def matrix(a: np.ndarray) -> str:
        return "[" + "; ".join(" ".join(repr(float(v)) for v in row) for row in a) + "]"

    script = (
        f"addpath('{folder}'); X = {matrix(states)}; UI = {matrix(inputs)};"
        f"XD = zeros(size(X)); for i = 1:rows(X), [xd, ~, ~, P] = {function}(X(i, :)', UI(i, :)');"
        " XD(i, :) = xd'; end; disp(jsonencode(struct('xdot', XD, 'P', P)));"
    )
    out = subprocess.run(
        ["octave", "--no-gui", "--no-window-system", "--quiet", "--norc", "--eval", script],
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def sample_states(vehicle: ExportVehicle) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(22)
    n = 8
    x = np.zeros((n, 12))
    x[:, 0] = rng.uniform(0.8, 1.2, n)
    x[:, 1:6] = rng.uniform(-1, 1, (n, 5)) * np.array([0.1, 0.1, 0.3, 0.15, 0.15])
    x[:, 8] = 5.0
    x[:, 9:11] = rng.uniform(-0.1, 0.1, (n, 2))
    ui = np.column_stack([rng.uniform(-0.2, 0.2, (n, 2)), np.full(n, 60.0 * vehicle.trim_rps)])
    return x, ui


@pytest.fixture(scope="module")
def fig5(tmp_path_factory: pytest.TempPathFactory) -> tuple[ExportVehicle, dict, np.ndarray, np.ndarray]:
    design = round_trip_design("fig5-myring")
    vehicle = export_vehicle(design, 1.0, mss.REDUCTIONS)
    folder = tmp_path_factory.mktemp("mss")
    name = mss.function_name(design.name)
    (folder / f"{name}.m").write_text(mss.write_m(vehicle))
    x, ui = sample_states(vehicle)
    return vehicle, octave(folder, name, x, ui), x, ui


def gaps(sim: MssVehicle, vehicle: ExportVehicle, x: np.ndarray, ui: np.ndarray) -> np.ndarray:
    """|ẋ of the transcription − ẋ of AUVSIM's kept model| at each state [SI/s]."""
    out = []
    for state, (dr, ds, n_rpm) in zip(x, ui, strict=True):
        ours, _ = reference_rhs(vehicle.kept, state, dr, ds, n_rpm / 60, np.zeros((1, 3)))
        out.append(np.abs(ours - sim.xdot(state, dr, ds, n_rpm)))
    return np.array(out)


def test_octave_evaluates_the_file_and_the_transcription_is_its_law(fig5: tuple) -> None:
    vehicle, read, x, ui = fig5
    p = read["P"]
    assert p["mass"] == pytest.approx(vehicle.kept.mass_kg, rel=1e-12)
    assert p["delta_max"] == pytest.approx(math.radians(FIN_LIMIT_DEG), rel=1e-9)  # the servo's limit
    assert np.array(p["M"]) == pytest.approx(
        vehicle.kept.rigid_body_mass() + vehicle.kept.added_mass, rel=1e-9
    )
    sim = MssVehicle(p)
    theirs = np.array([sim.xdot(s, *u) for s, u in zip(x, ui, strict=True)])
    assert np.abs(theirs - np.array(read["xdot"])).max() < 1e-9  # the transcription is the file's law
    assert gaps(sim, vehicle, x, ui).max() < 1e-9  # and the file's law is the kept model's


def fly(sim: MssVehicle, t: np.ndarray, rudder: np.ndarray, stern: np.ndarray) -> dict[str, np.ndarray]:
    """The file's vehicle from a level straight run at U0 and 5 m, at the trim rpm, AUVSIM's fin angles."""
    n_rpm = sim.p["n_trim"]

    def rhs(time: float, y: np.ndarray) -> np.ndarray:
        return sim.xdot(y, np.interp(time, t, rudder), np.interp(time, t, stern), n_rpm)

    y0 = np.zeros(12)
    y0[0], y0[8] = sim.p["U0"], 5.0
    sol = solve_ivp(rhs, (t[0], t[-1]), y0, t_eval=t, rtol=1e-5, atol=1e-7, max_step=0.5)
    assert sol.success
    return {"t": sol.t, "x": sol.y[6], "y": sol.y[7], "psi_deg": np.degrees(sol.y[11])}


def test_round_trip_turn_and_zigzag(fig5: tuple) -> None:
    vehicle, read, _, _ = fig5
    sim = MssVehicle(read["P"])
    turn = auvsim_run(vehicle, TURN, 30.0)
    cols = turn.run.columns
    path = fly(sim, cols.kernel("t")[::20], cols.kernel("rudder")[::20], cols.kernel("stern")[::20])
    assert tactical_diameter(path, TURN["start_s"]) == pytest.approx(
        turn.metrics["tactical_diameter_m"], rel=0.05
    )
    zig = auvsim_run(vehicle, ZIGZAG, 20.0)  # the third reversal at 17.5 s closes the second swing
    cols = zig.run.columns
    t = cols.kernel("t")[::20]
    path = fly(sim, t, cols.kernel("rudder")[::20], cols.kernel("stern")[::20])
    theirs = overshoots(path, t, cols.kernel("rudder_cmd")[::20], ZIGZAG["switch_deg"], ZIGZAG["start_s"])[:2]
    ours = zig.metrics["overshoot_angles_deg"][:2]
    assert len(ours) == 2 and np.abs(np.array(theirs) - ours).max() < 1.0  # the bound: 1°


MAGNITUDES = {"L", "rho", "g", "U0", "mass", "W", "B", "Ix", "Iy", "Iz", "y_r", "y_s", "D_prop", "t_prop",
              "w_prop", "delta_max", "n_trim"}  # fmt: skip
"""Scalars that are sizes, not signed terms (y_r, y_s enter squared)."""


def test_each_exported_term_flipped_breaks_the_round_trip(fig5: tuple) -> None:
    vehicle, read, x, ui = fig5
    p = read["P"]
    base = gaps(MssVehicle(p), vehicle, x, ui)
    read_by_law = {n for n in p if n in TERMS or n in FINS or n.endswith(("dot", "dot_fin"))}
    read_by_law |= {"xG", "zG", "x_r", "x_s", "kappa_r", "kappa_s", "KT0", "KT1", "Ixy", "Iyz", "Ixz"}
    flipped = []
    for name in sorted(read_by_law - MAGNITUDES):
        if not isinstance(p[name], (int, float)) or p[name] == 0.0:
            continue
        gap = gaps(MssVehicle({**p, name: -p[name]}), vehicle, x, ui)
        assert np.any(gap > 10.0 * base + 1e-6), f"{name} = {p[name]} flipped went unseen"
        flipped.append(name)
    assert {"Yuv", "Nur", "Ydr", "Mds", "Yvdot", "Yrdot_fin", "zG", "KT0", "KT1", "x_r", "kappa_s"} <= set(
        flipped
    )
