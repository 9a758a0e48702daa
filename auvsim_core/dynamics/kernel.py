"""The compiled right-hand side and the integrators: classic RK4 and adaptive Dormand–Prince (numba).

Scalar code, no allocation in the hot path. The equations are those of ``dynamics/model.py``
(paper Eq. 15 in Fossen's form); ``dynamics/rhs.py`` is the plain-numpy reference written with
the matrices, and the tests hold the two to 1e-9 (and both integrators to scipy's ``solve_ivp``).

State y (12): u, v, w [m/s], p, q, r [rad/s], x, y, z [m] (NED), φ, θ, ψ [rad].
The model travels as one :class:`ModelArrays` tuple and the control plan as one
``control.plan.PlanArrays``; every index into them comes from one list of names. The loop
runs in chunks so that the caller can report progress and honour a cancel between them.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import NamedTuple

import numpy as np
from numba import njit
from numba.core.dispatcher import Dispatcher
from numpy.typing import NDArray

from auvsim_core.control.controllers import actuate, commands
from auvsim_core.control.plan import M_RUDDER, M_STERN, PlanArrays
from auvsim_core.dynamics.cache import keep_fresh
from auvsim_core.dynamics.current import current_ned
from auvsim_core.dynamics.model import TERMS, VehicleModel

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
Vec3 = tuple[float, float, float]
Vec6 = tuple[float, float, float, float, float, float]

# coefficient vector C[] layout: model.TERMS order, each index looked up by its name (numba reads
# module-level ints as compile-time constants)
XUU = TERMS.index("Xuu")
YV = TERMS.index("Yv")
YVV = TERMS.index("Yvv")
YRR = TERMS.index("Yrr")
ZW = TERMS.index("Zw")
ZWW = TERMS.index("Zww")
ZQQ = TERMS.index("Zqq")
KP = TERMS.index("Kp")
KPP = TERMS.index("Kpp")
MQ = TERMS.index("Mq")
MWW = TERMS.index("Mww")
MQQ = TERMS.index("Mqq")
NR = TERMS.index("Nr")
NVV = TERMS.index("Nvv")
NRR = TERMS.index("Nrr")
XVR = TERMS.index("Xvr")
XWQ = TERMS.index("Xwq")
XRR = TERMS.index("Xrr")
XQQ = TERMS.index("Xqq")
YUV = TERMS.index("Yuv")
YUR = TERMS.index("Yur")
YWP = TERMS.index("Ywp")
YPQ = TERMS.index("Ypq")
ZUW = TERMS.index("Zuw")
ZUQ = TERMS.index("Zuq")
ZVP = TERMS.index("Zvp")
ZRP = TERMS.index("Zrp")
MUW = TERMS.index("Muw")
MUQ = TERMS.index("Muq")
MVP = TERMS.index("Mvp")
MRP = TERMS.index("Mrp")
NUV = TERMS.index("Nuv")
NUR = TERMS.index("Nur")
NWP = TERMS.index("Nwp")
NPQ = TERMS.index("Npq")
YUUDR = TERMS.index("Yuudr")
NUUDR = TERMS.index("Nuudr")
ZUUDS = TERMS.index("Zuuds")
MUUDS = TERMS.index("Muuds")
KUP = TERMS.index("Kup")
# parameter vector P[] layout: the scalars of a model, its propeller, current and solver
PARAMS = (
    "weight", "buoyancy", "xg", "zg", "x_rudder", "x_stern", "prop_diameter", "k0", "k1", "k2", "wake",
    "thrust_deduction", "rho", "n_rps", "propulsion_on", "current_on", "v_max", "w_max", "theta_max",
    "max_deflection", "max_step", "mass", "ixx", "iyy", "izz", "method", "rtol", "atol", "surface",
    "rudder_incidence", "stern_incidence", "rudder_roll_arm", "stern_roll_arm", "qnn", "qnu", "quu",
)  # fmt: skip
P_W = PARAMS.index("weight")
P_B = PARAMS.index("buoyancy")
P_XG = PARAMS.index("xg")
P_ZG = PARAMS.index("zg")
P_XR = PARAMS.index("x_rudder")
P_XS = PARAMS.index("x_stern")
P_DP = PARAMS.index("prop_diameter")
P_K0 = PARAMS.index("k0")
P_K1 = PARAMS.index("k1")
P_K2 = PARAMS.index("k2")
P_WAKE = PARAMS.index("wake")
P_TDED = PARAMS.index("thrust_deduction")
P_RHO = PARAMS.index("rho")
P_NRPS = PARAMS.index("n_rps")
P_PROP = PARAMS.index("propulsion_on")
P_CURRENT = PARAMS.index("current_on")
P_VMAX = PARAMS.index("v_max")
P_WMAX = PARAMS.index("w_max")
P_THMAX = PARAMS.index("theta_max")
P_MAXDEF = PARAMS.index("max_deflection")
P_MAXSTEP = PARAMS.index("max_step")
P_MASS = PARAMS.index("mass")
P_IXX = PARAMS.index("ixx")
P_IYY = PARAMS.index("iyy")
P_IZZ = PARAMS.index("izz")
P_METHOD = PARAMS.index("method")
P_RTOL = PARAMS.index("rtol")
P_ATOL = PARAMS.index("atol")
P_SURFACE = PARAMS.index("surface")
P_KAPPA_R = PARAMS.index("rudder_incidence")
P_KAPPA_S = PARAMS.index("stern_incidence")
P_YR = PARAMS.index("rudder_roll_arm")
P_YS = PARAMS.index("stern_roll_arm")
P_QNN = PARAMS.index("qnn")
P_QNU = PARAMS.index("qnu")
P_QUU = PARAMS.index("quu")
N_PARAMS = len(PARAMS)
RK4, DOPRI5 = 0, 1  # P[P_METHOD]
# aux[] written by the RHS: effective fin angles, thrust, relative velocities
A_RUDDER_EFF, A_STERN_EFF, A_THRUST, A_UR, A_VR, A_WR = range(6)
# raw output row
RAW_COLUMNS = (
    "t", "u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi",
    "rudder_cmd", "rudder", "rudder_eff", "stern_cmd", "stern", "stern_eff", "ur", "vr", "wr", "thrust",
)  # fmt: skip
N_RAW = len(RAW_COLUMNS)
# divergence codes
OK, NOT_FINITE, TOO_FAST, SPINNING, PITCH_LIMIT, STEP_TOO_SMALL, SURFACED = range(7)

# Dormand & Prince (1980) RK5(4)7FM tableau: nodes, stages, 5th-order weights, error weights (b5 − b4)
DP_A = np.array(
    [
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [1 / 5, 0.0, 0.0, 0.0, 0.0, 0.0],
        [3 / 40, 9 / 40, 0.0, 0.0, 0.0, 0.0],
        [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0, 0.0],
        [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0, 0.0],
        [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0.0],
        [35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
    ]
)
RK4_C = np.array([0.0, 0.5, 0.5, 1.0])  # RK4's nodes c_i (Hairer, Nørsett & Wanner 1993, §II.1)
DP_E = np.array([71 / 57600, 0.0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])


class ModelArrays(NamedTuple):
    """A vehicle model, its propeller rate and current, as the kernel's flat arrays.

    Parameters
    ----------
    coefficients : (len(TERMS),) float array
        Residual force-model coefficients, ``model.TERMS`` order [SI].
    params : (N_PARAMS,) float array
        The scalars of :data:`PARAMS`, in that order [SI].
    added_mass, inverse_mass : (6, 6) float arrays
        M_A [kg, kg m, kg m²] and (M_RB + M_A)⁻¹.
    coupling_mass : (6, 6) float array
        The added mass of the C_A couple (``VehicleModel.coupling_mass``) [kg, kg m, kg m²].
    rudder_lift, stern_lift : (2,) float arrays
        (k [1/rad²], α_s [rad]) of each pair's ``model.FinLift``.
    current : (k, 3) float array
        Depth [m], north and east current [m/s] (``Current.table``).
    stations : (n, 3) float array
        Cross-flow stations x [m], k_y, k_z [kg/m] (``VehicleModel.stations``).
    """

    coefficients: FloatArray
    params: FloatArray
    added_mass: FloatArray
    inverse_mass: FloatArray
    rudder_lift: FloatArray
    stern_lift: FloatArray
    current: FloatArray
    stations: FloatArray
    coupling_mass: FloatArray


def pack(
    model: VehicleModel, n_rps: float, current_table: FloatArray, dt_s: float, speed_scale_m_s: float
) -> ModelArrays:
    """Flatten ``model`` for the kernel; switched-off groups become zero coefficients.

    Parameters
    ----------
    model : VehicleModel
        The vehicle.
    n_rps : float
        Propeller rate, held through the run [1/s].
    current_table : (k, 3) float array
        Depth [m], north and east current [m/s] (``Current.table``); all zero: no current.
    dt_s : float
        Control step [s]; with the fin rate limit it sets the largest fin move per step.
    speed_scale_m_s : float
        The run's speed scale [m/s]; a speed above 10× it + 5 m/s counts as divergence.

    Returns
    -------
    ModelArrays
        The flat arrays, integrating with classic RK4 (``params[P_METHOD] = RK4``) to
        rtol 1e-8, atol 1e-10 until the caller sets another method or tolerance.
    """
    c = np.array([model.coefficient(name) for name in TERMS], dtype=np.float64)
    p = np.zeros(N_PARAMS)
    restoring = "restoring" in model.enabled
    p[P_W] = model.weight_n if restoring else 0.0
    p[P_B] = model.buoyancy_n if restoring else 0.0
    p[P_XG], p[P_ZG] = model.xg_m, model.zg_m
    p[P_XR], p[P_XS] = model.x_rudder_m, model.x_stern_m
    prop = model.propulsion
    p[P_DP] = prop.diameter_m
    p[P_K0], p[P_K1], p[P_K2] = prop.kt
    p[P_WAKE], p[P_TDED], p[P_RHO] = prop.wake_fraction, prop.thrust_deduction, prop.density_kg_m3
    p[P_NRPS] = n_rps
    p[P_PROP] = 1.0 if "propulsion" in model.enabled else 0.0
    table = np.ascontiguousarray(current_table, dtype=np.float64)
    p[P_CURRENT] = 1.0 if np.any(table[:, 1:] != 0.0) else 0.0
    p[P_VMAX] = 10.0 * speed_scale_m_s + 5.0  # an absurd speed [m/s]
    p[P_WMAX] = 20.0  # an absurd rate [rad/s]
    p[P_THMAX] = math.radians(85.0)  # the Euler-angle singularity is at 90°
    p[P_MAXDEF] = model.max_deflection_rad
    p[P_MAXSTEP] = model.max_rate_rad_s * dt_s
    p[P_MASS] = model.mass_kg
    p[P_IXX], p[P_IYY], p[P_IZZ] = model.inertia_kg_m2
    p[P_METHOD], p[P_RTOL], p[P_ATOL] = RK4, 1e-8, 1e-10
    p[P_SURFACE] = 0.0  # a run stops when the CB rises above z = 0 (the model has no free surface)
    p[P_KAPPA_R], p[P_KAPPA_S] = model.rudder_incidence, model.stern_incidence
    p[P_YR], p[P_YS] = model.rudder_roll_arm_m, model.stern_roll_arm_m
    torque = prop.torque_coefficients
    p[P_QNN], p[P_QNU], p[P_QUU] = torque["Qnn"], torque["Qnu"], torque["Quu"]
    ma = np.ascontiguousarray(model.added_mass, dtype=np.float64)
    return ModelArrays(
        c,
        p,
        ma,
        np.ascontiguousarray(np.linalg.inv(model.mass_matrix())),
        np.array([model.rudder_lift.cubic_per_rad2, model.rudder_lift.stall_angle_rad]),
        np.array([model.stern_lift.cubic_per_rad2, model.stern_lift.stall_angle_rad]),
        table,
        model.stations(),
        np.ascontiguousarray(model.coupling_mass(), dtype=np.float64),
    )


@njit(cache=True)
def _lift(fin: FloatArray, alpha: float) -> float:
    """Normalised lift c(α) = a + k a³, a = clip(α, ±α_s); ``fin`` = (k, α_s) (model.FinLift)."""
    s = fin[1]
    a = -s if alpha < -s else s if alpha > s else alpha
    return a + fin[0] * a * a * a


@njit(cache=True)
def _coriolis(m: FloatArray, v0: float, v1: float, v2: float, w0: float, w1: float, w2: float) -> Vec6:
    """C(ν)ν of a full 6×6 M: the momenta (a, b) = M ν, then :func:`_momentum_coriolis`."""
    a0 = m[0, 0] * v0 + m[0, 1] * v1 + m[0, 2] * v2 + m[0, 3] * w0 + m[0, 4] * w1 + m[0, 5] * w2
    a1 = m[1, 0] * v0 + m[1, 1] * v1 + m[1, 2] * v2 + m[1, 3] * w0 + m[1, 4] * w1 + m[1, 5] * w2
    a2 = m[2, 0] * v0 + m[2, 1] * v1 + m[2, 2] * v2 + m[2, 3] * w0 + m[2, 4] * w1 + m[2, 5] * w2
    b0 = m[3, 0] * v0 + m[3, 1] * v1 + m[3, 2] * v2 + m[3, 3] * w0 + m[3, 4] * w1 + m[3, 5] * w2
    b1 = m[4, 0] * v0 + m[4, 1] * v1 + m[4, 2] * v2 + m[4, 3] * w0 + m[4, 4] * w1 + m[4, 5] * w2
    b2 = m[5, 0] * v0 + m[5, 1] * v1 + m[5, 2] * v2 + m[5, 3] * w0 + m[5, 4] * w1 + m[5, 5] * w2
    return _momentum_coriolis((v0, v1, v2), (w0, w1, w2), (a0, a1, a2), (b0, b1, b2))


@njit(cache=True, inline="always")
def _momentum_coriolis(v: Vec3, w: Vec3, a: Vec3, b: Vec3) -> Vec6:
    """C(ν)ν = (ω × a, v × a + ω × b) for ν = (v, ω) and its momenta (a, b) = M ν (Fossen 2011, Thm 3.2)."""
    v0, v1, v2 = v
    w0, w1, w2 = w
    a0, a1, a2 = a
    b0, b1, b2 = b
    c0 = w1 * a2 - w2 * a1
    c1 = w2 * a0 - w0 * a2
    c2 = w0 * a1 - w1 * a0
    c3 = v1 * a2 - v2 * a1 + w1 * b2 - w2 * b1
    c4 = v2 * a0 - v0 * a2 + w2 * b0 - w0 * b2
    c5 = v0 * a1 - v1 * a0 + w0 * b1 - w1 * b0
    return c0, c1, c2, c3, c4, c5


# no zero-division branches: |θ| < 85° keeps cos θ > 0; inlined where it is called (passing the
# ModelArrays tuple to a call per stage cost 12 % of the 250 s turn, measured)
@njit(cache=True, error_model="numpy", inline="always")
def rhs(y: FloatArray, dr: float, ds: float, m: ModelArrays, out: FloatArray, aux: FloatArray) -> None:
    """ẏ for fin angles (dr, ds) of model ``m``, in place in ``out``; also fills ``aux``.

    The equations of ``dynamics/model.py`` written out in scalars; ``dynamics/rhs.py`` is the
    same right-hand side with the matrices (the tests hold the two to 1e-9).

    Parameters
    ----------
    y : (12,) float array
        State u, v, w [m/s], p, q, r [rad/s], x, y, z [m] (NED), φ, θ, ψ [rad].
    dr : float
        Rudder angle, after saturation and rate limit [rad].
    ds : float
        Stern-plane angle, after saturation and rate limit [rad].
    m : ModelArrays
        The packed model (:func:`pack`).
    out : (12,) float array
        Receives ẏ, in the units of ``y`` per second [1/s].
    aux : (6,) float array
        Receives the effective rudder and stern-plane angles [rad], the thrust [N] and the
        relative velocities u_r, v_r, w_r [m/s] (``A_*`` layout).

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering 26(12),
    Eq. 13–15 (propeller, equation of motion) and Eq. 28–29 (effective fin angles).

    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley,
    Eq. 2.18 and 2.29 (kinematics), Theorem 3.2 and Eq. 3.44 (C_RB), Eq. 4.6 (restoring forces),
    Eq. 6.43 (C_A).
    """
    # every array of the tuple is read once, here: reading one (m.coupling_mass) at its call site
    # cost 15 % of bench/simulate.py's 250 s turn (measured, the two forms alternated in one process)
    C, P, MA, Minv, CA = m.coefficients, m.params, m.added_mass, m.inverse_mass, m.coupling_mass
    lift_r, lift_s, cur, XF = m.rudder_lift, m.stern_lift, m.current, m.stations
    u, v, w, p, q, r = y[0], y[1], y[2], y[3], y[4], y[5]
    z, phi, theta, psi = y[8], y[9], y[10], y[11]
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    # R_b^n (Fossen 2011, Eq. 2.18)
    r11, r12, r13 = cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st
    r21, r22, r23 = sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf
    r31, r32, r33 = -st, ct * sf, ct * cf
    # kinematics: ṗ = R ν1, Θ̇ = T(Θ) ν2 (Fossen 2011, Eq. 2.18 and 2.29)
    xd = r11 * u + r12 * v + r13 * w
    yd = r21 * u + r22 * v + r23 * w
    zd = r31 * u + r32 * v + r33 * w
    out[6], out[7], out[8] = xd, yd, zd
    out[9] = p + (q * sf + r * cf) * st / ct
    out[10] = q * cf - r * sf
    out[11] = (q * sf + r * cf) / ct
    # current in body axes ν_c = Rᵀ v_c and its body-frame rate ν̇_c = −ω × ν_c + Rᵀ (∂v_c/∂z) ż
    uc = vc = wc = 0.0
    ucd = vcd = wcd = 0.0
    if P[P_CURRENT] != 0.0:
        vn, ve, gn, ge = current_ned(cur, z)
        uc, vc, wc = r11 * vn + r21 * ve, r12 * vn + r22 * ve, r13 * vn + r23 * ve
        ucd = vc * r - wc * q + (r11 * gn + r21 * ge) * zd
        vcd = wc * p - uc * r + (r12 * gn + r22 * ge) * zd
        wcd = uc * q - vc * p + (r13 * gn + r23 * ge) * zd
    ur, vr, wr = u - uc, v - vc, w - wc
    # restoring forces g(η), origin at the CB, r_g = (x_g, 0, z_g) (Fossen 2011, Eq. 4.6)
    W, B, xg, zg = P[P_W], P[P_B], P[P_XG], P[P_ZG]
    g0 = (W - B) * st
    g1 = -(W - B) * ct * sf
    g2 = -(W - B) * ct * cf
    g3 = zg * W * ct * sf
    g4 = zg * W * st + xg * W * ct * cf
    g5 = -xg * W * ct * sf
    # fins at their effective angles (paper Eq. 28–29, contract signs; κ the interference ratio of
    # NACA 1307), each fin of a pair ± its roll angle p y_p/u (model.py module doc)
    er = dr + P[P_KAPPA_R] * math.atan2(vr + P[P_XR] * r, ur)
    es = ds + P[P_KAPPA_S] * math.atan2(wr - P[P_XS] * q, ur)
    uu = ur * ur
    iu = 1.0 / ur if ur != 0.0 else 0.0  # the fins' roll angle p y/u (small angle)
    pr = p * P[P_YR] * iu
    ps = p * P[P_YS] * iu
    r_up, r_down = _lift(lift_r, er + pr), _lift(lift_r, er - pr)
    s_up, s_down = _lift(lift_s, es + ps), _lift(lift_s, es - ps)
    lr = 0.5 * uu * (r_up + r_down)
    ls = 0.5 * uu * (s_up + s_down)
    k_fins = 0.5 * uu * (P[P_YR] * C[YUUDR] * (r_up - r_down) + P[P_YS] * C[ZUUDS] * (s_up - s_down))
    # propeller, K_T(J) at the advance ratio (paper Eq. 13–14), as Propeller.thrust_n:
    # (1 − t) ρ (k0 D⁴ n|n| + k1 D³ |n| u_a + k2 D² u_a|u_a|)
    # and its torque on the vehicle, as Propeller.roll_moment_n_m: Qnn n|n| + Qnu |n| u + Quu u|u|
    thrust = 0.0
    k_prop = 0.0
    if P[P_PROP] != 0.0:
        d, n = P[P_DP], P[P_NRPS]
        ua = (1.0 - P[P_WAKE]) * ur
        an = abs(n)
        thrust = (
            (1.0 - P[P_TDED])
            * P[P_RHO]
            * d
            * d
            * (P[P_K0] * n * an * d * d + P[P_K1] * an * d * ua + P[P_K2] * ua * abs(ua))
        )
        k_prop = P[P_QNN] * n * an + P[P_QNU] * an * ur + P[P_QUU] * ur * abs(ur)
    aux[A_RUDDER_EFF], aux[A_STERN_EFF], aux[A_THRUST] = er, es, thrust
    aux[A_UR], aux[A_VR], aux[A_WR] = ur, vr, wr
    # hydrodynamic force model (model.py module doc), relative velocities
    au, av, aw = abs(ur), abs(vr), abs(wr)
    ap, aq, ar = abs(p), abs(q), abs(r)
    X = C[XUU] * ur * au + C[XVR] * vr * r + C[XWQ] * wr * q + C[XRR] * r * r + C[XQQ] * q * q + thrust
    Y = (C[YV] * vr + C[YVV] * vr * av + C[YRR] * r * ar + C[YUV] * ur * vr + C[YUR] * ur * r
         + C[YWP] * wr * p + C[YPQ] * p * q + C[YUUDR] * lr)  # fmt: skip
    Z = (C[ZW] * wr + C[ZWW] * wr * aw + C[ZQQ] * q * aq + C[ZUW] * ur * wr + C[ZUQ] * ur * q
         + C[ZVP] * vr * p + C[ZRP] * r * p + C[ZUUDS] * ls)  # fmt: skip
    K = C[KP] * p + C[KPP] * p * ap + C[KUP] * ur * p + k_fins + k_prop
    M = (C[MQ] * q + C[MWW] * wr * aw + C[MQQ] * q * aq + C[MUW] * ur * wr + C[MUQ] * ur * q
         + C[MVP] * vr * p + C[MRP] * r * p + C[MUUDS] * ls)  # fmt: skip
    N = (C[NR] * r + C[NVV] * vr * av + C[NRR] * r * ar + C[NUV] * ur * vr + C[NUR] * ur * r
         + C[NWP] * wr * p + C[NPQ] * p * q + C[NUUDR] * lr)  # fmt: skip
    # cross flow integrated along the hull at the local (v + x r, w − x q) (model.py module doc)
    for i in range(XF.shape[0]):
        xi = XF[i, 0]
        vl = vr + xi * r
        wl = wr - xi * q
        fy = -XF[i, 1] * vl * abs(vl)
        fz = -XF[i, 2] * wl * abs(wl)
        Y += fy
        Z += fz
        N += xi * fy
        M -= xi * fz
    # Coriolis C_RB(ν)ν of the momenta (c, d) = M_RB ν = (m (v + ω × r_g), m r_g × v + I ω),
    # r_g = (x_g, 0, z_g) (Fossen 2011, Theorem 3.2 and Eq. 3.44), written out: M_RB is sparse
    mass = P[P_MASS]
    c0 = mass * (u + q * zg)
    c1 = mass * (v + r * xg - p * zg)
    c2 = mass * (w - q * xg)
    d0 = -mass * zg * v + P[P_IXX] * p
    d1 = mass * (zg * u - xg * w) + P[P_IYY] * q
    d2 = mass * xg * v + P[P_IZZ] * r
    b0, b1, b2, b3, b4, b5 = _momentum_coriolis((u, v, w), (p, q, r), (c0, c1, c2), (d0, d1, d2))
    a0, a1, a2, a3, a4, a5 = _coriolis(CA, ur, vr, wr, p, q, r)  # C_A(ν_r)ν_r (Fossen 2011, Eq. 6.43)
    f0 = X - g0 - b0 - a0
    f1 = Y - g1 - b1 - a1
    f2 = Z - g2 - b2 - a2
    f3 = K - g3 - b3 - a3
    f4 = M - g4 - b4 - a4
    f5 = N - g5 - b5 - a5
    if P[P_CURRENT] != 0.0:  # M_A ν̇_r = M_A ν̇ − M_A ν̇_c
        f0 += MA[0, 0] * ucd + MA[0, 1] * vcd + MA[0, 2] * wcd
        f1 += MA[1, 0] * ucd + MA[1, 1] * vcd + MA[1, 2] * wcd
        f2 += MA[2, 0] * ucd + MA[2, 1] * vcd + MA[2, 2] * wcd
        f3 += MA[3, 0] * ucd + MA[3, 1] * vcd + MA[3, 2] * wcd
        f4 += MA[4, 0] * ucd + MA[4, 1] * vcd + MA[4, 2] * wcd
        f5 += MA[5, 0] * ucd + MA[5, 1] * vcd + MA[5, 2] * wcd
    # ν̇ = (M_RB + M_A)⁻¹ f
    for i in range(6):
        out[i] = (Minv[i, 0] * f0 + Minv[i, 1] * f1 + Minv[i, 2] * f2
                  + Minv[i, 3] * f3 + Minv[i, 4] * f4 + Minv[i, 5] * f5)  # fmt: skip


@njit(cache=True)
def check_state(y: FloatArray, P: FloatArray) -> int:
    """OK, or why the state is a diverged one.

    Parameters
    ----------
    y : (12,) float array
        State u, v, w [m/s], p, q, r [rad/s], x, y, z [m], φ, θ, ψ [rad].
    P : (N_PARAMS,) float array
        The model's scalars (``ModelArrays.params``): the limits ``v_max`` [m/s], ``w_max``
        [rad/s], ``theta_max`` [rad] and the surface depth [m].

    Returns
    -------
    int
        ``OK``, or ``NOT_FINITE``, ``TOO_FAST``, ``SPINNING``, ``PITCH_LIMIT`` or ``SURFACED``.
    """
    for i in range(12):
        if not math.isfinite(y[i]):
            return NOT_FINITE
    if y[0] * y[0] + y[1] * y[1] + y[2] * y[2] > P[P_VMAX] * P[P_VMAX]:
        return TOO_FAST
    if max(abs(y[3]), abs(y[4]), abs(y[5])) > P[P_WMAX]:
        return SPINNING
    if abs(y[10]) > P[P_THMAX]:
        return PITCH_LIMIT
    if y[8] < P[P_SURFACE]:
        return SURFACED
    return OK


@njit(cache=True)
def _record(rows: FloatArray, k: int, t: float, y: FloatArray, dr_cmd: float, ds_cmd: float,
            mem: FloatArray, aux: FloatArray) -> None:  # fmt: skip
    row = rows[k]
    row[0] = t
    for i in range(12):
        row[1 + i] = y[i]
    row[13], row[14], row[15] = dr_cmd, mem[M_RUDDER], aux[A_RUDDER_EFF]
    row[16], row[17], row[18] = ds_cmd, mem[M_STERN], aux[A_STERN_EFF]
    row[19], row[20], row[21], row[22] = aux[A_UR], aux[A_VR], aux[A_WR], aux[A_THRUST]


@njit(cache=True)
def _dopri_interval(
    y: FloatArray,
    dt: float,
    dr: float,
    ds: float,
    m: ModelArrays,
    K: FloatArray,
    yt: FloatArray,
    scratch: FloatArray,
    substep: FloatArray,
) -> int:
    """Advance ``y`` over one control interval ``dt`` [s] with adaptive Dormand–Prince 5(4) substeps.

    ``K[0]`` holds f(y) on entry (K is (7, 12)); ``yt`` is the trial state. The error of each
    substep, max |Σ e_i k_i h| / (atol + rtol |y|), is kept ≤ 1 (Hairer, Nørsett & Wanner 1993,
    §II.4); ``substep[0]`` carries the step size on.
    """
    P = m.params
    rtol, atol = P[P_RTOL], P[P_ATOL]
    done = 0.0
    h = min(substep[0], dt)
    while done < dt:
        last = done + h >= dt * (1.0 - 1e-12)
        if last:
            h = dt - done
        for stage in range(1, 7):
            for j in range(12):
                acc = 0.0
                for i in range(stage):
                    acc += DP_A[stage, i] * K[i, j]
                yt[j] = y[j] + h * acc
            rhs(yt, dr, ds, m, K[stage], scratch)
        err = 0.0
        for j in range(12):
            e = 0.0
            for i in range(7):
                e += DP_E[i] * K[i, j]
            sc = atol + rtol * max(abs(y[j]), abs(yt[j]))
            err = max(err, abs(h * e) / sc)
        if err <= 1.0:  # accept: the 7th stage point is the 5th-order solution (FSAL)
            done = dt if last else done + h
            for j in range(12):
                y[j] = yt[j]
                K[0, j] = K[6, j]
            if not last:
                substep[0] = h
        factor = 5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err**-0.2))
        h *= factor
        if not math.isfinite(err) or h < 1e-10 * dt:
            return STEP_TOO_SMALL
    substep[0] = max(substep[0], min(h, dt))
    return OK


@njit(cache=True)
def run_steps(
    y: FloatArray,
    mem: FloatArray,
    i0: int,
    i1: int,
    n_steps: int,
    dt: float,
    out_every: int,
    m: ModelArrays,
    plan: PlanArrays,
    rows: FloatArray,
    substep: FloatArray,
) -> tuple[int, int]:
    """Steps i0 … i1−1 of ``dt``, in place on ``y``, ``mem`` and ``substep``.

    Classic RK4 at ``dt``, or (``params[P_METHOD] == DOPRI5``) adaptive
    Dormand–Prince within each ``dt`` (:func:`_dopri_interval`); either way the controllers and
    actuators act once per ``dt``. Row k of ``rows`` holds the state at step k·out_every; the last
    row (step n_steps) is written when i1 == n_steps.

    Parameters
    ----------
    y : (12,) float array
        State u, v, w [m/s], p, q, r [rad/s], x, y, z [m], φ, θ, ψ [rad], advanced in place.
    mem : (N_MEM,) float array
        Controller and actuator memory (``control.plan.M_*``): fin angles and zigzag
        references [rad], zigzag signs and flags [-]; advanced in place.
    i0 : int
        First step to take.
    i1 : int
        One past the last step to take.
    n_steps : int
        Steps of the whole run.
    dt : float
        Control step [s].
    out_every : int
        Keep every k-th step in ``rows``.
    m : ModelArrays
        The packed model (:func:`pack`).
    plan : PlanArrays
        The packed control plan (``ControlPlan.arrays``).
    rows : (n_steps // out_every + 1, N_RAW) float array
        Receives the raw rows (:data:`RAW_COLUMNS`) [s, m/s, rad/s, m, rad, N]; any layout
        (``integrate_run`` gives a column-major one).
    substep : (1,) float array
        Dormand–Prince's step size [s], carried from one call to the next (unused by RK4).

    Returns
    -------
    status : int
        ``OK``, a divergence code (:func:`check_state`, ``STEP_TOO_SMALL``) or ``SURFACED``.
    done : int
        The step reached: i1 when ``status`` is ``OK``.

    References
    ----------
    Dormand, J. R., Prince, P. J. (1980). A family of embedded Runge–Kutta formulae. J. Comput.
    Appl. Math. 6(1), 19–26.

    Hairer, E., Nørsett, S. P., Wanner, G. (1993). Solving Ordinary Differential Equations I,
    2nd ed. Springer, §II.1 (RK4) and §II.4 (step size control).
    """
    P = m.params
    yt, aux, scratch = np.empty(12), np.empty(6), np.empty(6)
    K = np.empty((7, 12))  # the stages: RK4's four, Dormand–Prince's seven; K[0] = f(y)
    adaptive = P[P_METHOD] == DOPRI5
    n_stages = 1 if adaptive else 4
    # The right-hand side is called from one place in this loop (each inlined copy of it costs
    # seconds of compile): RK4's four stages, or the adaptive method's first, are one loop, and the
    # run's last row (step n_steps) is one more pass that records and stops.
    end = i1 + 1 if i1 == n_steps and n_steps % out_every == 0 else i1
    for i in range(i0, end):
        t = i * dt
        dr_cmd, ds_cmd = commands(t, y, plan, mem)
        actuate(mem, dr_cmd, ds_cmd, P[P_MAXDEF], P[P_MAXSTEP])
        dr, ds = mem[M_RUDDER], mem[M_STERN]
        for stage in range(n_stages):  # classic RK4 (Hairer, Nørsett & Wanner 1993, §II.1)
            c = RK4_C[stage] * dt
            for j in range(12):
                yt[j] = y[j] if stage == 0 else y[j] + c * K[stage - 1, j]
            rhs(yt, dr, ds, m, K[stage], aux if stage == 0 else scratch)
            if stage == 0 and i == i1:
                break
        if i % out_every == 0:  # y is still the state at t: the stages wrote only yt
            _record(rows, i // out_every, t, y, dr_cmd, ds_cmd, mem, aux)
        if i == i1:
            break
        if adaptive:
            status = _dopri_interval(y, dt, dr, ds, m, K, yt, scratch, substep)
            if status != OK:
                return status, i + 1
        else:
            for j in range(12):
                y[j] += dt / 6.0 * (K[0, j] + 2.0 * K[1, j] + 2.0 * K[2, j] + K[3, j])
        status = check_state(y, P)
        if status != OK:
            return status, i + 1
    return OK, i1


@njit(cache=True)
def time_rhs(y: FloatArray, n: int, m: ModelArrays) -> float:
    """``n`` evaluations of :func:`rhs` in a compiled loop, for the benchmark.

    Parameters
    ----------
    y : (12,) float array
        State u, v, w [m/s], p, q, r [rad/s], x, y, z [m], φ, θ, ψ [rad].
    n : int
        Number of evaluations.
    m : ModelArrays
        The packed model (:func:`pack`).

    Returns
    -------
    float
        A checksum (the sum of the ṙ found) [rad/s²], so that the loop is not optimised away.
    """
    out, aux = np.empty(12), np.empty(6)
    s = 0.0
    for i in range(n):
        rhs(y, 0.1 * (i % 3), 0.0, m, out, aux)
        s += out[5]
    return s


# Every module whose compiled functions or constants the functions above are compiled with: numba
# sees only this file's changes, so a change to one of them flushes the cache (dynamics/cache.py).
SOURCES = tuple(
    Path(sys.modules[name].__file__ or "")
    for name in (
        __name__,
        actuate.__module__,
        PlanArrays.__module__,
        current_ned.__module__,
        VehicleModel.__module__,
    )
)
COMPILED = [
    f for f in list(globals().values()) if isinstance(f, Dispatcher) and f.py_func.__module__ == __name__
]
keep_fresh("kernel", COMPILED, SOURCES)


def compiled_in_process() -> bool:
    """Whether numba compiled the run loop in this process instead of loading it from its cache.

    numba counts, per entry point called from Python, the signatures it loaded from the on-disk
    cache and those it compiled (``Dispatcher.stats``); the run loop's machine code holds every
    function it calls, so its count is the kernel's.

    Returns
    -------
    bool
        True once :func:`run_steps` has been compiled here (no cache, or one made from other sources
        or for another CPU); False while nothing ran or it was loaded.
    """
    return sum(run_steps.stats.cache_misses.values()) > 0


CACHE_PATH = str(run_steps.stats.cache_path)
"""The folder of the kernel's on-disk cache (``__pycache__`` beside the file, or ``NUMBA_CACHE_DIR``)."""
