"""Turning-circle metrics (ITTC; paper Table 7): advance, transfer, tactical and steady diameter, …

Measured from the execute point (rudder step at ``start_s``) in the frame of the approach heading:
advance along it, transfer towards the turn side, at 90° and 180° (tactical) of heading change.
Steady values are means over the steady part: from the time the yaw rate stays within 5 % of its
final value (the mean over the last 20 % of the run) to the end; the steady turning diameter is a
least-squares circle through that part of the path.

Positions and speeds are those through the water (the current's drift removed, see
``simulation/runner.py``); the same figures over the ground carry the suffix ``_over_ground``.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from auvsim_core.metrics.common import MetricSet, crossing_time, fit_circle, steady_window, value_at

if TYPE_CHECKING:
    from auvsim_core.simulation.trajectory import Columns

FRAMES = {"": ("x_water_m", "y_water_m", "speed_water_m_s"), "_over_ground": ("x_m", "y_m", "speed_m_s")}
"""Frame → (x, y, speed) columns: through the water (no suffix) and over the ground."""

PATH_KEYS = {
    "advance_m": "advance_over_ground_m",
    "transfer_m": "transfer_over_ground_m",
    "tactical_diameter_m": "tactical_diameter_over_ground_m",
    "tactical_diameter_L": "tactical_diameter_over_ground_L",
    "steady_turning_diameter_m": "steady_turning_diameter_over_ground_m",
    "steady_turning_diameter_L": "steady_turning_diameter_over_ground_L",
    "speed_loss_fraction": "speed_loss_over_ground_fraction",
    "steady_speed_m_s": "steady_speed_over_ground_m_s",
}
"""The metrics of the path, through the water → their names over the ground."""

TURNING_METRICS = (
    *PATH_KEYS, *PATH_KEYS.values(), "steady_time_s", "steady_drift_angle_deg", "steady_roll_deg",
    "steady_yaw_rate_deg_s", "time_to_90deg_s", "time_to_180deg_s", "turn_direction",
)  # fmt: skip
"""Every metric :func:`turning_metrics` puts."""


def turning_metrics(traj: Columns, start_s: float, length_m: float, out: MetricSet) -> None:
    """Add the turning metrics of ``traj``, through the water and over the ground.

    Parameters
    ----------
    traj : Columns
        The run's columns (those of ``simulation.trajectory.COLUMNS``): a Trajectory, or a run's
        ``RunColumns``.
    start_s : float
        Time of the rudder step, the execute point [s].
    length_m : float
        The vehicle's length [m], for the diameters in lengths.
    out : MetricSet
        Where the metrics are put.
    """
    _turning(traj, start_s, length_m, out, "")
    if _same_path(traj, FRAMES[""], FRAMES["_over_ground"]):  # no current: the same figures again
        for key in [k for k in out.values if k in PATH_KEYS]:  # in the order they were put
            out.put(PATH_KEYS[key], out.values[key], out.undefined.get(key, ""))
    else:
        _turning(traj, start_s, length_m, out, "_over_ground")


def _same_path(traj: Columns, water: tuple[str, ...], ground: tuple[str, ...]) -> bool:
    return all(np.array_equal(traj[a], traj[b]) for a, b in zip(water, ground, strict=True))


def _turning(traj: Columns, start_s: float, length_m: float, out: MetricSet, suffix: str) -> None:
    t = traj["t_s"]
    x_col, y_col, speed_col = FRAMES[suffix]
    x, y, speed = traj[x_col], traj[y_col], traj[speed_col]
    psi, r = traj["psi_deg"], traj["r_deg_s"]
    i0 = int(np.searchsorted(t, start_s))

    def put(key: str, value: float | None, reason: str = "") -> None:
        """Every metric through the water; over the ground only those of the path (PATH_KEYS)."""
        if not suffix:
            out.put(key, value, reason)
        elif key in PATH_KEYS:
            out.put(PATH_KEYS[key], value, reason)

    if i0 >= len(t) - 2:
        for key in (*PATH_KEYS, "steady_time_s"):
            put(key, None, "the run ends before the maneuver starts")
        return

    turn = 1.0 if np.mean(r[i0:]) >= 0.0 else -1.0  # starboard (ψ increasing) or port
    heading0 = math.radians(psi[i0])
    dx, dy = x - x[i0], y - y[i0]
    along = dx * math.cos(heading0) + dy * math.sin(heading0)
    across = turn * (-dx * math.sin(heading0) + dy * math.cos(heading0))
    change = turn * (psi - psi[i0])
    put("turn_direction", turn)
    t90 = crossing_time(t, change, 90.0, i0)
    t180 = crossing_time(t, change, 180.0, i0)
    never = "the heading change never reached {} deg; run longer".format
    put("advance_m", None if t90 is None else value_at(t, along, t90), never(90))
    put("transfer_m", None if t90 is None else value_at(t, across, t90), never(90))
    tactical = None if t180 is None else value_at(t, across, t180)
    put("tactical_diameter_m", tactical, never(180))
    put("tactical_diameter_L", None if tactical is None else tactical / length_m, never(180))
    put("time_to_90deg_s", None if t90 is None else t90 - start_s, never(90))
    put("time_to_180deg_s", None if t180 is None else t180 - start_s, never(180))

    i_steady, r_final, reason = steady_window(t, r, i0)
    keys = (
        "steady_time_s", "steady_turning_diameter_m", "steady_turning_diameter_L", "speed_loss_fraction",
        "steady_speed_m_s", "steady_drift_angle_deg", "steady_yaw_rate_deg_s", "steady_roll_deg",
    )  # fmt: skip
    if i_steady is None:
        for key in keys:
            put(key, None, reason)
        return
    s = slice(i_steady, None)
    put("steady_time_s", t[i_steady] - start_s)
    arc = abs(psi[-1] - psi[i_steady])
    if arc >= 90.0:
        _, _, radius = fit_circle(x[s], y[s])
        put("steady_turning_diameter_m", 2.0 * radius)
        put("steady_turning_diameter_L", 2.0 * radius / length_m)
    else:
        why = f"the steady part covers {arc:.0f} deg of heading (< 90); run longer"
        put("steady_turning_diameter_m", None, why)
        put("steady_turning_diameter_L", None, why)
    steady_speed = float(np.mean(speed[s]))
    put("steady_speed_m_s", steady_speed)
    put("speed_loss_fraction", 1.0 - steady_speed / float(speed[i0]))
    put("steady_drift_angle_deg", float(np.mean(traj["drift_deg"][s])))
    put("steady_yaw_rate_deg_s", r_final)
    put("steady_roll_deg", float(np.mean(traj["phi_deg"][s])))
