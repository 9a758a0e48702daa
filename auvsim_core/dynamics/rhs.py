"""The plain-numpy reference right-hand side, written with Fossen's matrices (readable, slow).

    (M_RB + M_A) ν̇ = τ_h(ν_r) + τ_cf(ν_r) + τ_fins + τ_prop − C_RB(ν)ν − C_A(ν_r)ν_r − g(η) + M_A ν̇_c

(paper Eq. 15, Fossen 2011 Eq. 10.1). The compiled kernel (``kernel.py``) is the fast path; the
tests hold both to 1e-9 and ``bench/simulate.py`` reports their speed ratio.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from auvsim_core.control.controllers import actuate, commands
from auvsim_core.control.plan import M_RUDDER, M_STERN, PlanArrays
from auvsim_core.dynamics.current import current_ned
from auvsim_core.dynamics.kernel import N_RAW
from auvsim_core.dynamics.kinematics import euler_rate_matrix, rotation_matrix, skew
from auvsim_core.dynamics.model import VehicleModel

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def coriolis_matrix(mass: FloatArray, nu: FloatArray) -> FloatArray:
    """C(ν) of a symmetric inertia matrix, skew-symmetric (Fossen 2011, Theorem 3.2, Eq. 6.43).

    Parameters
    ----------
    mass : (6, 6) float array
        A symmetric inertia matrix, M_RB or M_A [kg, kg m, kg m²].
    nu : (6,) float array
        Velocities u, v, w [m/s] and rates p, q, r [rad/s] (relative to the water for C_A).

    Returns
    -------
    (6, 6) float array
        C(ν) [kg/s, kg m/s, kg m²/s], with C(ν)ν the Coriolis and centripetal forces [N, N m].

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley,
    Theorem 3.2 and Eq. 6.43.
    """
    a = mass[:3, :] @ nu
    b = mass[3:, :] @ nu
    c = np.zeros((6, 6))
    c[:3, 3:] = -skew(a)
    c[3:, :3] = -skew(a)
    c[3:, 3:] = -skew(b)
    return c


def restoring_vector(model: VehicleModel, phi: float, theta: float) -> FloatArray:
    """g(η), origin at the CB, r_g = (x_g, 0, z_g) (Fossen 2011, Eq. 4.6).

    Parameters
    ----------
    model : VehicleModel
        The vehicle (W, B, x_g, z_g).
    phi : float
        Roll angle φ [rad].
    theta : float
        Pitch angle θ [rad].

    Returns
    -------
    (6,) float array
        The restoring forces and moments [N, N m]; zero with ``restoring`` off.

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, Eq. 4.6.
    """
    if "restoring" not in model.enabled:
        return np.zeros(6)
    w, b, xg, zg = model.weight_n, model.buoyancy_n, model.xg_m, model.zg_m
    cf, sf, ct, st = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta)
    return np.array(
        [
            (w - b) * st,
            -(w - b) * ct * sf,
            -(w - b) * ct * cf,
            zg * w * ct * sf,
            zg * w * st + xg * w * ct * cf,
            -xg * w * ct * sf,
        ]
    )


def hydrodynamic_forces(model: VehicleModel, nu_r: FloatArray) -> FloatArray:
    """τ_h = −D(ν_r)ν_r + lift and residual cross terms (the force model of ``model.py``).

    Parameters
    ----------
    model : VehicleModel
        The vehicle (its residual coefficients).
    nu_r : (6,) float array
        Velocities relative to the water u_r, v_r, w_r [m/s] and rates p, q, r [rad/s].

    Returns
    -------
    (6,) float array
        X, Y, Z [N] and K, M, N [N m], without the fins, the propeller and the station sums.
    """
    u, v, w, p, q, r = nu_r
    c = model.coefficient
    return np.array(
        [
            c("Xuu") * u * abs(u) + c("Xvr") * v * r + c("Xwq") * w * q + c("Xrr") * r * r + c("Xqq") * q * q,
            c("Yv") * v + c("Yvv") * v * abs(v) + c("Yrr") * r * abs(r) + c("Yuv") * u * v + c("Yur") * u * r
            + c("Ywp") * w * p + c("Ypq") * p * q,
            c("Zw") * w + c("Zww") * w * abs(w) + c("Zqq") * q * abs(q) + c("Zuw") * u * w + c("Zuq") * u * q
            + c("Zvp") * v * p + c("Zrp") * r * p,
            c("Kp") * p + c("Kpp") * p * abs(p) + c("Kup") * u * p,
            c("Mq") * q + c("Mww") * w * abs(w) + c("Mqq") * q * abs(q) + c("Muw") * u * w + c("Muq") * u * q
            + c("Mvp") * v * p + c("Mrp") * r * p,
            c("Nr") * r + c("Nvv") * v * abs(v) + c("Nrr") * r * abs(r) + c("Nuv") * u * v + c("Nur") * u * r
            + c("Nwp") * w * p + c("Npq") * p * q,
        ]
    )  # fmt: skip


def cross_flow_forces(model: VehicleModel, nu_r: FloatArray) -> FloatArray:
    """Cross-flow drag integrated along the hull at the local (v + x r, w − x q) (``model.py``).

    Parameters
    ----------
    model : VehicleModel
        The vehicle (its stations in force, ``VehicleModel.stations``).
    nu_r : (6,) float array
        Velocities relative to the water u_r, v_r, w_r [m/s] and rates p, q, r [rad/s].

    Returns
    -------
    (6,) float array
        (0, Y, Z) [N] and (0, M, N) [N m] of the station sums.
    """
    st = model.stations()
    x, ky, kz = st[:, 0], st[:, 1], st[:, 2]
    _, v, w, _, q, r = nu_r
    vl, wl = v + x * r, w - x * q
    fy, fz = -ky * vl * np.abs(vl), -kz * wl * np.abs(wl)
    return np.array([0.0, fy.sum(), fz.sum(), 0.0, -(x * fz).sum(), (x * fy).sum()])


def effective_angles(model: VehicleModel, nu_r: FloatArray, dr: float, ds: float) -> tuple[float, float]:
    """Effective rudder and stern-plane angles (paper Eq. 28–29, contract signs).

    Parameters
    ----------
    model : VehicleModel
        The vehicle (the fins' lift points).
    nu_r : (6,) float array
        Velocities relative to the water u_r, v_r, w_r [m/s] and rates p, q, r [rad/s].
    dr : float
        Rudder angle [rad].
    ds : float
        Stern-plane angle [rad].

    Returns
    -------
    rudder_eff, stern_eff : float
        δr + κ_r atan2(v_r + x_r r, u_r) and δs + κ_s atan2(w_r − x_s q, u_r) [rad], κ the pair's
        interference ratio (``VehicleModel.rudder_incidence``).

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering 26(12), Eq. 28–29.
    """
    u, v, w, _, q, r = nu_r
    return (
        dr + model.rudder_incidence * float(np.arctan2(v + model.x_rudder_m * r, u)),
        ds + model.stern_incidence * float(np.arctan2(w - model.x_stern_m * q, u)),
    )


def fin_forces(model: VehicleModel, nu_r: FloatArray, dr: float, ds: float) -> FloatArray:
    """τ_fins: each fin of a pair at its effective angle ± its roll angle (``model.py`` module doc).

    Y = F₊ + F₋, F± = ½ Yuudr u² c(δr_eff ± p y_r/u), N = Nuudr/Yuudr · Y, and Z, M likewise
    with δs_eff; the roll moment K = y_r (F₊ − F₋) + y_s (G₊ − G₋).

    Parameters
    ----------
    model : VehicleModel
        The vehicle (fin coefficients, lift curves and roll arms).
    nu_r : (6,) float array
        Velocities relative to the water u_r, v_r, w_r [m/s] and rates p, q, r [rad/s].
    dr : float
        Rudder angle [rad].
    ds : float
        Stern-plane angle [rad].

    Returns
    -------
    (6,) float array
        (0, Y, Z) [N] and (K, M, N) [N m] of the fins.
    """
    er, es = effective_angles(model, nu_r, dr, ds)
    u, p = nu_r[0], nu_r[3]
    uu = u**2
    iu = 1.0 / u if u != 0.0 else 0.0  # the fins' roll angle p y/u (small angle)
    pr, ps = p * model.rudder_roll_arm_m * iu, p * model.stern_roll_arm_m * iu
    r_up, r_down = float(model.rudder_lift(er + pr)), float(model.rudder_lift(er - pr))
    s_up, s_down = float(model.stern_lift(es + ps)), float(model.stern_lift(es - ps))
    cr, cs = 0.5 * uu * (r_up + r_down), 0.5 * uu * (s_up + s_down)
    c = model.coefficient
    k = (
        0.5
        * uu
        * (
            model.rudder_roll_arm_m * c("Yuudr") * (r_up - r_down)
            + model.stern_roll_arm_m * c("Zuuds") * (s_up - s_down)
        )
    )
    return np.array([0.0, c("Yuudr") * cr, c("Zuuds") * cs, k, c("Muuds") * cs, c("Nuudr") * cr])


def propeller_thrust(model: VehicleModel, n_rps: float, u_r: float) -> float:
    """Net thrust at the advance ratio of the surge speed through the water (paper Eq. 13–14).

    Parameters
    ----------
    model : VehicleModel
        The vehicle (its propeller).
    n_rps : float
        Propeller rate [1/s].
    u_r : float
        Surge speed through the water [m/s].

    Returns
    -------
    float
        The thrust [N]; 0 with ``propulsion`` off.

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering 26(12), Eq. 13–14.
    """
    return model.propulsion.thrust_n(n_rps, u_r) if "propulsion" in model.enabled else 0.0


def propeller_roll_moment(model: VehicleModel, n_rps: float, u_r: float) -> float:
    """The propeller's torque on the vehicle about x at the surge speed through the water.

    Parameters
    ----------
    model : VehicleModel
        The vehicle (its propeller's K_Q(J) and hand).
    n_rps : float
        Propeller rate [1/s].
    u_r : float
        Surge speed through the water [m/s].

    Returns
    -------
    float
        K_prop [N m] (``Propeller.roll_moment_n_m``); 0 with ``propulsion`` off.
    """
    return model.propulsion.roll_moment_n_m(n_rps, u_r) if "propulsion" in model.enabled else 0.0


def reference_rhs(
    model: VehicleModel, y: FloatArray, dr: float, ds: float, n_rps: float, current_table: FloatArray
) -> tuple[FloatArray, dict[str, float]]:
    """ẏ of the 12-state (ν, η) and the auxiliary outputs, for fin angles (dr, ds).

    Parameters
    ----------
    model : VehicleModel
        The vehicle.
    y : (12,) float array
        State u, v, w [m/s], p, q, r [rad/s], x, y, z [m] (NED), φ, θ, ψ [rad].
    dr : float
        Rudder angle, after saturation and rate limit [rad].
    ds : float
        Stern-plane angle, after saturation and rate limit [rad].
    n_rps : float
        Propeller rate [1/s].
    current_table : (k, 3) float array
        Depth [m], north and east current [m/s] (``Current.table``).

    Returns
    -------
    ydot : (12,) float array
        ẏ, in the units of ``y`` per second.
    aux : dict[str, float]
        ``rudder_eff``, ``stern_eff`` [rad], ``thrust`` [N], ``ur``, ``vr``, ``wr`` [m/s].

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering 26(12), Eq. 15.

    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley,
    Eq. 2.18 and 2.29 (kinematics), Eq. 10.1 (the equation of motion in a current).
    """
    nu, eta = np.asarray(y[:6], dtype=float), np.asarray(y[6:], dtype=float)
    phi, theta, psi = eta[3:]
    rot = rotation_matrix(phi, theta, psi)
    pos_dot = rot @ nu[:3]  # Fossen 2011, Eq. 2.18
    ang_dot = euler_rate_matrix(phi, theta) @ nu[3:]  # Fossen 2011, Eq. 2.29
    vn, ve, gn, ge = current_ned.py_func(current_table, eta[2])
    nu_c = np.concatenate([rot.T @ np.array([vn, ve, 0.0]), np.zeros(3)])  # irrotational current
    nu_c_dot = np.concatenate(
        [-np.cross(nu[3:], nu_c[:3]) + rot.T @ np.array([gn, ge, 0.0]) * pos_dot[2], np.zeros(3)]
    )
    nu_r = nu - nu_c
    thrust = propeller_thrust(model, n_rps, nu_r[0])
    tau = (
        hydrodynamic_forces(model, nu_r)
        + cross_flow_forces(model, nu_r)
        + fin_forces(model, nu_r, dr, ds)
        + np.array([thrust, 0, 0, propeller_roll_moment(model, n_rps, nu_r[0]), 0, 0])
    )
    m_rb, m_a = model.rigid_body_mass(), model.added_mass
    rhs = (
        tau
        - coriolis_matrix(m_rb, nu) @ nu
        - coriolis_matrix(model.coupling_mass(), nu_r) @ nu_r
        - restoring_vector(model, phi, theta)
        + m_a @ nu_c_dot
    )
    nu_dot = np.linalg.solve(m_rb + m_a, rhs)
    er, es = effective_angles(model, nu_r, dr, ds)
    aux = {"rudder_eff": er, "stern_eff": es, "thrust": thrust, "ur": nu_r[0], "vr": nu_r[1], "wr": nu_r[2]}
    return np.concatenate([nu_dot, pos_dot, ang_dot]), aux


def reference_run(
    model: VehicleModel,
    plan: PlanArrays,
    y0: FloatArray,
    mem0: FloatArray,
    n_steps: int,
    dt: float,
    out_every: int,
    n_rps: float,
    current_table: FloatArray,
) -> FloatArray:
    """``kernel.run_steps``' classic RK4 run (its ``rk4`` method), in Python with :func:`reference_rhs`.

    No divergence check, no Dormand–Prince: the reference the compiled RK4 path is tested against.

    Parameters
    ----------
    model : VehicleModel
        The vehicle.
    plan : PlanArrays
        The packed control plan (``ControlPlan.arrays``).
    y0 : (12,) float array
        Initial state u, v, w [m/s], p, q, r [rad/s], x, y, z [m], φ, θ, ψ [rad].
    mem0 : (N_MEM,) float array
        Initial controller and actuator memory (``integrate.start_memory``): fin angles [rad],
        zigzag signs and flags [-].
    n_steps : int
        Number of steps of ``dt``.
    dt : float
        Step [s].
    out_every : int
        Keep every k-th step.
    n_rps : float
        Propeller rate, held [1/s].
    current_table : (k, 3) float array
        Depth [m], north and east current [m/s] (``Current.table``).

    Returns
    -------
    (n_steps // out_every + 1, N_RAW) float array
        The raw rows (``kernel.RAW_COLUMNS``, SI and radians).
    """
    y, mem = np.array(y0, dtype=float), np.array(mem0, dtype=float)
    rows = np.zeros((n_steps // out_every + 1, N_RAW))
    max_step = model.max_rate_rad_s * dt

    def control(t: float) -> tuple[float, float]:
        dr_cmd, ds_cmd = commands.py_func(t, y, plan, mem)
        actuate.py_func(mem, dr_cmd, ds_cmd, model.max_deflection_rad, max_step)
        return dr_cmd, ds_cmd

    def record(k: int, t: float, dr_cmd: float, ds_cmd: float, aux: dict[str, float]) -> None:
        rows[k] = [t, *y, dr_cmd, mem[M_RUDDER], aux["rudder_eff"], ds_cmd, mem[M_STERN], aux["stern_eff"],
                   aux["ur"], aux["vr"], aux["wr"], aux["thrust"]]  # fmt: skip

    for i in range(n_steps):
        t = i * dt
        dr_cmd, ds_cmd = control(t)
        dr, ds = mem[M_RUDDER], mem[M_STERN]
        k1, aux = reference_rhs(model, y, dr, ds, n_rps, current_table)
        if i % out_every == 0:
            record(i // out_every, t, dr_cmd, ds_cmd, aux)
        k2 = reference_rhs(model, y + 0.5 * dt * k1, dr, ds, n_rps, current_table)[0]
        k3 = reference_rhs(model, y + 0.5 * dt * k2, dr, ds, n_rps, current_table)[0]
        k4 = reference_rhs(model, y + dt * k3, dr, ds, n_rps, current_table)[0]
        y += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    if n_steps % out_every == 0:
        dr_cmd, ds_cmd = control(n_steps * dt)
        record(n_steps // out_every, n_steps * dt, dr_cmd, ds_cmd,
               reference_rhs(model, y, mem[M_RUDDER], mem[M_STERN], n_rps, current_table)[1])  # fmt: skip
    return rows
