"""Fin commands per time step: open-loop schedules, PD depth (stern planes), PD heading (rudder), zigzag.

Signs (docs/architecture.md): δr > 0 turns to starboard (ψ increasing), δs > 0 pitches the nose
down (dive). The controllers run once per integration step on the state at the start of the step
and the fin angle is held over the step (zero-order hold), as a digital autopilot does.

- Heading PD:  δr = K_ψ wrap(ψ_ref − ψ) − K_r r.
- Depth PD with pitch damping (paper §6.2): an outer loop turns the depth error into a pitch
  reference θ_ref = −sat(K_z (z_ref − z) − K_ż ż, θ_max), an inner PD on the stern planes holds it:
  δs = K_θ (θ − θ_ref) + K_q q.
- Zigzag (Kempf): ±δ about the heading (horizontal, rudder) or the pitch (vertical, stern planes)
  at the execute time, reversed each time the angle passes ±switch from its value at execute.
- Actuators: saturation at max deflection, then a rate limit of max_rate per step.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from auvsim_core.control.plan import (
    DEPTH_PD,
    G_DEPTH_KD,
    G_DEPTH_KP,
    G_HEADING_KD,
    G_HEADING_KP,
    G_MAX_PITCH,
    G_PITCH_KD,
    G_PITCH_KP,
    G_ZIG_R_AMP,
    G_ZIG_R_START,
    G_ZIG_R_SWITCH,
    G_ZIG_S_AMP,
    G_ZIG_S_START,
    G_ZIG_S_SWITCH,
    HEADING_PD,
    HOLD,
    M_RUDDER,
    M_STERN,
    M_ZIG_R_ON,
    M_ZIG_R_REF,
    M_ZIG_R_SIGN,
    M_ZIG_S_ON,
    M_ZIG_S_REF,
    M_ZIG_S_SIGN,
    ZIGZAG,
    FloatArray,
    PlanArrays,
)


@njit(cache=True)
def schedule_value(times: FloatArray, values: FloatArray, t: float, interpolation: int) -> float:
    """The scheduled value at ``t``: linear between points, or held from the last point passed.

    Before the first point the first value holds, after the last the last.

    Parameters
    ----------
    times : float array
        Schedule times, non-decreasing [s].
    values : float array
        The values at those times, in their own unit (fin angle [rad], heading [rad], depth [m]).
    t : float
        Time [s].
    interpolation : int
        ``LINEAR`` or ``HOLD``.

    Returns
    -------
    float
        The value at ``t``, in the unit of ``values``.
    """
    n = times.shape[0]
    i = np.searchsorted(times, t, side="right") - 1  # last point with times[i] <= t
    if i < 0:
        return values[0]
    if i >= n - 1 or interpolation == HOLD:
        return values[i]
    span = times[i + 1] - times[i]
    if span <= 0.0:
        return values[i + 1]
    return values[i] + (values[i + 1] - values[i]) * (t - times[i]) / span


@njit(cache=True)
def _clip(x: float, lo: float, hi: float) -> float:
    return lo if x < lo else hi if x > hi else x


@njit(cache=True)
def _zigzag(
    t: float,
    angle: float,
    sense: float,
    amp: float,
    switch: float,
    start: float,
    mem: FloatArray,
    m_sign: int,
    m_ref: int,
    m_on: int,
) -> float:
    """One fin pair's zigzag (Kempf): 0 before ``start`` [s], then ±``amp`` [rad], reversed each time
    ``sense`` × (``angle`` − its value at ``start``) passes ±``switch`` [rad]; ``sense`` is +1 where
    the fin's positive angle raises ``angle`` (rudder, heading), −1 where it lowers it (stern planes,
    pitch). Its state is ``mem[m_sign]``, ``mem[m_ref]``, ``mem[m_on]`` (the ``M_*`` layout)."""
    if t < start:
        return 0.0
    if mem[m_on] == 0.0:
        mem[m_on] = 1.0
        mem[m_ref] = angle
    dev = sense * (angle - mem[m_ref])
    if mem[m_sign] > 0.0 and dev >= switch:
        mem[m_sign] = -1.0
    elif mem[m_sign] < 0.0 and dev <= -switch:
        mem[m_sign] = 1.0
    return mem[m_sign] * amp


@njit(cache=True)
def commands(t: float, y: FloatArray, plan: PlanArrays, mem: FloatArray) -> tuple[float, float]:
    """Commanded rudder and stern-plane angles at time ``t`` for state ``y`` (module doc's laws).

    Parameters
    ----------
    t : float
        Time [s].
    y : (12,) float array
        State u, v, w [m/s], p, q, r [rad/s], x, y, z [m], φ, θ, ψ [rad].
    plan : PlanArrays
        The packed plan (:meth:`ControlPlan.arrays`).
    mem : (N_MEM,) float array
        Controller memory, ``M_*`` layout [rad, -]; a zigzag's state is updated in place.

    Returns
    -------
    rudder, stern : float
        The commanded angles, before saturation and rate limit [rad].

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering 26(12), §6.2
    (the depth autopilot).

    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, Eq. 2.18
    (the heave rate ż).
    """
    modes, gains = plan.modes, plan.gains
    r_times, r_values, s_times, s_values = (
        plan.rudder_times,
        plan.rudder_values,
        plan.stern_times,
        plan.stern_values,
    )
    q, r = y[4], y[5]
    phi, theta, psi = y[9], y[10], y[11]
    # --- rudder
    mode = modes[0]
    if mode == HEADING_PD:
        ref = schedule_value(r_times, r_values, t, modes[2])
        err = (ref - psi + math.pi) % (2.0 * math.pi) - math.pi
        dr = gains[G_HEADING_KP] * err - gains[G_HEADING_KD] * r
    elif mode == ZIGZAG:
        amp, switch, start = gains[G_ZIG_R_AMP], gains[G_ZIG_R_SWITCH], gains[G_ZIG_R_START]
        dr = _zigzag(t, psi, 1.0, amp, switch, start, mem, M_ZIG_R_SIGN, M_ZIG_R_REF, M_ZIG_R_ON)
    else:
        dr = schedule_value(r_times, r_values, t, modes[2])
    # --- stern planes
    mode = modes[1]
    if mode == DEPTH_PD:
        ref = schedule_value(s_times, s_values, t, modes[3])
        # NED heave rate ż (Fossen 2011, Eq. 2.18, third row of R)
        zdot = -math.sin(theta) * y[0] + math.cos(theta) * (math.sin(phi) * y[1] + math.cos(phi) * y[2])
        lim = gains[G_MAX_PITCH]
        theta_ref = -_clip(gains[G_DEPTH_KP] * (ref - y[8]) - gains[G_DEPTH_KD] * zdot, -lim, lim)
        ds = gains[G_PITCH_KP] * (theta - theta_ref) + gains[G_PITCH_KD] * q
    elif mode == ZIGZAG:
        # δs > 0 pitches the nose down: reverse when the pitch has fallen by `switch`
        amp, switch, start = gains[G_ZIG_S_AMP], gains[G_ZIG_S_SWITCH], gains[G_ZIG_S_START]
        ds = _zigzag(t, theta, -1.0, amp, switch, start, mem, M_ZIG_S_SIGN, M_ZIG_S_REF, M_ZIG_S_ON)
    else:
        ds = schedule_value(s_times, s_values, t, modes[3])
    return dr, ds


@njit(cache=True)
def actuate(mem: FloatArray, dr_cmd: float, ds_cmd: float, max_rad: float, max_step_rad: float) -> None:
    """Move the fins towards the saturated commands by at most ``max_step_rad`` (rate × dt), in place.

    Parameters
    ----------
    mem : (N_MEM,) float array
        Controller and actuator memory, ``M_*`` layout [rad, -]; its fin angles move.
    dr_cmd : float
        Commanded rudder angle [rad].
    ds_cmd : float
        Commanded stern-plane angle [rad].
    max_rad : float
        Fin saturation [rad].
    max_step_rad : float
        The largest fin move in this step [rad] (``math.inf``: none).
    """
    dr = _clip(dr_cmd, -max_rad, max_rad)
    ds = _clip(ds_cmd, -max_rad, max_rad)
    mem[M_RUDDER] += _clip(dr - mem[M_RUDDER], -max_step_rad, max_step_rad)
    mem[M_STERN] += _clip(ds - mem[M_STERN], -max_step_rad, max_step_rad)
