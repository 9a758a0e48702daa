"""Python Vehicle Simulator: a vehicle module in the shape of PVS's ``vehicles/remus100.py``.

What PVS reads of a vehicle (cybergalactic/PythonVehicleSimulator, ``lib/mainLoop.py``):
``simulate`` takes ``nu``, ``u_actual``, ``dimU`` and ``controlMode`` and calls, each step of
``sampleTime``, the control method the mode names (``stepInput(t)`` here) and
``[nu, u_actual] = dynamics(eta, nu, u_actual, u_control, sampleTime)`` (forward Euler on ν and the
actuators), then ``attitudeEuler`` on η; ``printVehicleinfo`` reads ``name``, ``L`` and
``controlDescription``, the plots ``controls``. The module written here has one such class, with
the kept model's dimensional coefficients (SNAME, SI, origin at the CB) and its force law
(``dynamics/model.py``), and its own helpers (``m2c``, ``gvect`` of PVS's ``lib/gnc.py``, Fossen
2021, Theorem 3.2 and Eq. 4.6): it imports numpy and math only.
"""

from __future__ import annotations

import numpy as np

from auvsim_core.dynamics.model import FIN_TERMS, TERMS
from auvsim_core.export.simulators.mss import function_name, term_expression
from auvsim_core.export.simulators.vehicle import (
    CROSS_FLOW,
    FIN_LIFT,
    THRUST,
    ExportVehicle,
    dropped_shares,
    header_lines,
)

REDUCTIONS = (CROSS_FLOW, FIN_LIFT, THRUST)
"""What the PVS module cannot hold of AUVSIM's model, in the order applied (its force law is written
out in the module, so only the polynomial form's limits are dropped)."""

WRITTEN_FOR = (
    "Python Vehicle Simulator (cybergalactic/PythonVehicleSimulator, 2024 and later): a vehicle class "
    "in the shape of vehicles/remus100.py for lib/mainLoop.py's simulate(N, sampleTime, vehicle)"
)

VARIABLES = {"u": "u", "v": "v", "w": "w", "p": "p", "q": "q", "r": "r"}


def _f(value: float) -> str:
    return repr(float(value) + 0.0)


def write_py(vehicle: ExportVehicle) -> str:
    """The PVS vehicle module of the kept model.

    Parameters
    ----------
    vehicle : ExportVehicle
        The design's kept model (:data:`REDUCTIONS`).

    Returns
    -------
    str
        The Python module: a class named as the design (an identifier), its header the docstring.
    """
    k = vehicle.kept
    design = vehicle.design
    name = function_name(design.name)
    c = k.coefficient
    prop = k.propulsion
    hull = [t for t in TERMS if t not in FIN_TERMS and c(t) != 0.0]
    force: dict[str, list[str]] = {a: [] for a in "XYZKMN"}
    for t in hull:
        force[t[0]].append(f"self.{t} * {term_expression(t, VARIABLES)}")

    def rows(matrix: np.ndarray) -> str:
        return ",\n".join("            [" + ", ".join(_f(x) for x in row) + "]" for row in matrix)

    notes = (
        "frames: SNAME body axes (x forward, y starboard, z down), origin at the centre of buoyancy; NED "
        "eta, zyx Euler angles, as PVS",
        "u_control = u_actual = [delta_r, delta_s, n] (rad, rad, rpm); dynamics saturates the fins at "
        "deltaMax, limits their rate to deltaRate (AUVSIM's servo) and holds n at its command (no "
        "propeller lag); no ocean current",
        "stepInput(t): the paper's turn, rudder r_rudder deg from t = r_start s at the trim rpm",
    )
    head = header_lines(vehicle, "pvs", WRITTEN_FOR, dropped_shares(vehicle), notes)
    coeff_lines = "\n".join(f"        self.{t} = {_f(c(t))}" for t in [*hull, *FIN_TERMS])
    kt0, kt1, _ = prop.kt
    n_trim = 60.0 * vehicle.trim_rps
    docs = "\n".join(line.replace("\\", "/") for line in head)
    return f'''"""{docs}

Use: put this file in python_vehicle_simulator/vehicles/ (or on the path) and run
    simulate(N, sampleTime, {name}("stepInput"))
with PVS's lib/mainLoop.py.
"""

import math

import numpy as np


def skew(a):
    """The cross-product matrix (PVS's Smtrx)."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def m2c(M, nu):
    """C(nu) of a symmetric inertia matrix (Fossen 2021, Theorem 3.2; PVS's m2c)."""
    M = 0.5 * (M + M.T)
    a = M[0:3, :] @ nu
    b = M[3:6, :] @ nu
    C = np.zeros((6, 6))
    C[0:3, 3:6] = -skew(a)
    C[3:6, 0:3] = -skew(a)
    C[3:6, 3:6] = -skew(b)
    return C


def gvect(W, B, theta, phi, r_bg, r_bb):
    """Restoring forces and moments (Fossen 2021, Eq. 4.6; PVS's gvect)."""
    sth, cth, sphi, cphi = math.sin(theta), math.cos(theta), math.sin(phi), math.cos(phi)
    return np.array([
        (W - B) * sth,
        -(W - B) * cth * sphi,
        -(W - B) * cth * cphi,
        -(r_bg[1] * W - r_bb[1] * B) * cth * cphi + (r_bg[2] * W - r_bb[2] * B) * cth * sphi,
        (r_bg[2] * W - r_bb[2] * B) * sth + (r_bg[0] * W - r_bb[0] * B) * cth * cphi,
        -(r_bg[0] * W - r_bb[0] * B) * cth * sphi - (r_bg[1] * W - r_bb[1] * B) * sth,
    ])


class {name}:
    """The AUV '{design.name}' (AUVSIM's model, dimensional SNAME coefficients)."""

    def __init__(self, controlSystem="stepInput", r_rudder=15.0, r_start=2.0):
        # controlSystem: PVS's constructor argument; the one control method written is stepInput
        self.D2R = math.pi / 180
        self.controlMode = "stepInput"
        self.controlDescription = (
            f"Step input: rudder {{r_rudder}} deg from t = {{r_start}} s at {{{_f(n_trim)}:.6g}} rpm"
        )
        self.ref_rudder = r_rudder * self.D2R
        self.ref_start = r_start
        self.name = "{design.name} (AUVSIM export)"
        self.L = {_f(design.hull.length_m)}
        self.U0 = {_f(vehicle.speed_m_s)}  # the export speed (m/s)
        self.n_trim = {_f(n_trim)}  # rpm of the straight run at U0
        self.nu = np.array([self.U0, 0, 0, 0, 0, 0], float)
        self.u_actual = np.array([0, 0, self.n_trim], float)
        self.controls = ["Tail rudder (deg)", "Stern plane (deg)", "Propeller revolution (rpm)"]
        self.dimU = len(self.controls)
        self.deltaMax = {_f(k.max_deflection_rad)}  # rad
        self.deltaRate = {_f(k.max_rate_rad_s)}  # rad/s

        self.rho = {_f(design.fluid.density_kg_m3)}
        self.W = {_f(k.weight_n)}
        self.B = {_f(k.buoyancy_n)}
        self.r_bg = np.array([{_f(k.xg_m)}, 0.0, {_f(k.zg_m)}])
        self.r_bb = np.array([0.0, 0.0, 0.0])
        self.MRB = np.array([
{rows(k.rigid_body_mass())},
        ])
        self.MA = np.array([
{rows(k.added_mass)},
        ])
        # the added mass the Coriolis couple is built from (M_A less the fins' with fin_coupling = lift)
        self.MA_coupling = np.array([
{rows(k.coupling_mass())},
        ])
        self.M = self.MRB + self.MA
        self.Minv = np.linalg.inv(self.M)

        # hull residual coefficients and the fins' lift per u^2 and effective angle (SI)
{coeff_lines}
        # fins: lift points from the CB (m), roll arms (m), incidence over deflection ratios
        self.x_r = {_f(k.x_rudder_m)}
        self.y_r = {_f(k.rudder_roll_arm_m)}
        self.kappa_r = {_f(k.rudder_incidence)}
        self.x_s = {_f(k.x_stern_m)}
        self.y_s = {_f(k.stern_roll_arm_m)}
        self.kappa_s = {_f(k.stern_incidence)}
        # propeller: T = (1 - t) rho D^4 (KT0 n|n| + KT1 |n| (1 - w) u / D), n in rev/s
        self.D_prop = {_f(prop.diameter_m)}
        self.t_prop = {_f(prop.thrust_deduction)}
        self.w_prop = {_f(prop.wake_fraction)}
        self.KT0 = {_f(kt0)}
        self.KT1 = {_f(kt1)}

    def forces(self, eta, nu, delta_r, delta_s, n_rpm):
        """Every force and moment but the rigid body's inertia (N, N m)."""
        u, v, w, p, q, r = nu
        X = {" + ".join(force["X"]) or "0.0"}
        Y = {" + ".join(force["Y"]) or "0.0"}
        Z = {" + ".join(force["Z"]) or "0.0"}
        K = {" + ".join(force["K"]) or "0.0"}
        M = {" + ".join(force["M"]) or "0.0"}
        N = {" + ".join(force["N"]) or "0.0"}
        # fins at their effective angles (Hasanvand and Seif 2026, Eq. 28-29), lift linear in the angle
        er = delta_r + self.kappa_r * math.atan2(v + self.x_r * r, u)
        es = delta_s + self.kappa_s * math.atan2(w - self.x_s * q, u)
        Y += self.Yuudr * u**2 * er
        N += self.Nuudr * u**2 * er
        Z += self.Zuuds * u**2 * es
        M += self.Muuds * u**2 * es
        K += (self.Yuudr * self.y_r**2 + self.Zuuds * self.y_s**2) * u * p
        n = n_rpm / 60
        X += (1 - self.t_prop) * self.rho * self.D_prop**4 * (
            self.KT0 * n * abs(n) + self.KT1 * abs(n) * (1 - self.w_prop) * u / self.D_prop
        )
        tau = np.array([X, Y, Z, K, M, N], float)
        C = m2c(self.MRB, nu) + m2c(self.MA_coupling, nu)
        return tau - C @ nu - gvect(self.W, self.B, eta[4], eta[3], self.r_bg, self.r_bb)

    def nu_dot(self, eta, nu, delta_r, delta_s, n_rpm):
        """The acceleration (m/s^2, rad/s^2) at given fin angles (rad) and propeller rate (rpm)."""
        return self.Minv @ self.forces(eta, nu, delta_r, delta_s, n_rpm)

    def dynamics(self, eta, nu, u_actual, u_control, sampleTime):
        """[nu, u_actual] at the next step: forward Euler, as PVS's vehicles."""
        delta_r, delta_s, n = u_actual
        nu_dot = self.nu_dot(eta, nu, delta_r, delta_s, n)
        step = self.deltaRate * sampleTime
        cmd = np.clip(u_control[0:2], -self.deltaMax, self.deltaMax)
        fins = np.array([delta_r, delta_s]) + np.clip(cmd - np.array([delta_r, delta_s]), -step, step)
        nu = nu + sampleTime * nu_dot
        return nu, np.array([fins[0], fins[1], u_control[2]], float)

    def stepInput(self, t):
        """u_control = [delta_r (rad), delta_s (rad), n (rpm)]: the turn."""
        delta_r = self.ref_rudder if t >= self.ref_start else 0.0
        return np.array([delta_r, 0.0, self.n_trim], float)
'''
