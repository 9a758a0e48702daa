"""Helical-descent metrics (paper §6.3, Table 7): helix diameter and pitch, descent rate, steady time.

Steady part as for the turning circle (yaw rate within 5 % of its final value); the helix diameter
is a least-squares circle through the horizontal projection of that part, the descent rate the
slope of depth against time over it, the pitch the depth gained per turn.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from auvsim_core.metrics.common import MetricSet, fit_circle, steady_window
from auvsim_core.metrics.turning import TURNING_METRICS, turning_metrics

if TYPE_CHECKING:
    from auvsim_core.simulation.trajectory import Columns

HELICAL_METRICS = (
    *TURNING_METRICS, "helix_diameter_m", "helix_diameter_L", "helix_diameter_over_ground_m", "helix_pitch_m",
    "descent_rate_m_s", "depth_change_rate_L_per_10s",
)  # fmt: skip
"""Every metric :func:`helical_metrics` puts (the turning ones too)."""


def helical_metrics(traj: Columns, start_s: float, length_m: float, out: MetricSet) -> None:
    """Add the helix metrics of ``traj``, and the turning ones (tactical diameter, …).

    Parameters
    ----------
    traj : Columns
        The run's columns (those of ``simulation.trajectory.COLUMNS``): a Trajectory, or a run's
        ``RunColumns``.
    start_s : float
        Time of the fin step that starts the helix [s].
    length_m : float
        The vehicle's length [m], for the diameters in lengths.
    out : MetricSet
        Where the metrics are put.
    """
    turning_metrics(traj, start_s, length_m, out)
    t, z = traj["t_s"], traj["z_m"]
    i0 = int(np.searchsorted(t, start_s))
    keys = ("helix_diameter_m", "helix_diameter_L", "helix_diameter_over_ground_m", "descent_rate_m_s",
            "helix_pitch_m", "depth_change_rate_L_per_10s")  # fmt: skip
    if i0 >= len(t) - 2:
        for key in keys:
            out.put(key, None, "the run ends before the maneuver starts")
        return
    i_steady, r_final, reason = steady_window(t, traj["r_deg_s"], i0)
    if i_steady is None:
        for key in keys:
            out.put(key, None, reason)
        return
    s = slice(i_steady, None)
    if abs(traj["psi_deg"][-1] - traj["psi_deg"][i_steady]) >= 90.0:
        _, _, radius = fit_circle(traj["x_water_m"][s], traj["y_water_m"][s])
        out.put("helix_diameter_m", 2.0 * radius)
        out.put("helix_diameter_L", 2.0 * radius / length_m)
        _, _, ground = fit_circle(traj["x_m"][s], traj["y_m"][s])
        out.put("helix_diameter_over_ground_m", 2.0 * ground)
    else:
        for key in ("helix_diameter_m", "helix_diameter_L", "helix_diameter_over_ground_m"):
            out.put(key, None, "the steady part covers less than 90 deg of heading; run longer")
    rate = float(np.polyfit(t[s], z[s], 1)[0])
    out.put("descent_rate_m_s", rate)
    out.put("helix_pitch_m", rate * 360.0 / abs(r_final))
    out.put("depth_change_rate_L_per_10s", rate * 10.0 / length_m)
