"""Zigzag metrics (Kempf; ITTC): overshoot angles, period, time to the first reversal.

The fin reversals are read from the commanded angle. The n-th overshoot is how far the heading
(horizontal) or the pitch (vertical, nose-down positive) swings past ±switch after the n-th
reversal, before the next one.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from auvsim_core.metrics.common import MetricSet

if TYPE_CHECKING:
    from auvsim_core.simulation.trajectory import Columns

ZIGZAG_METRICS = (
    "first_overshoot_deg", "second_overshoot_deg", "overshoot_angles_deg", "period_s",
    "time_to_first_switch_s",
)  # fmt: skip
"""Every metric :func:`zigzag_metrics` puts."""


def zigzag_metrics(traj: Columns, plane: str, switch_deg: float, start_s: float, out: MetricSet) -> None:
    """Add the zigzag metrics of ``traj``: overshoot angles, period, time to the first reversal.

    Parameters
    ----------
    traj : Columns
        The run's columns (those of ``simulation.trajectory.COLUMNS``): a Trajectory, or a run's
        ``RunColumns``.
    plane : str
        ``horizontal`` (rudder, heading) or ``vertical`` (stern planes, pitch nose down).
    switch_deg : float
        The angle at which the fins are reversed [deg].
    start_s : float
        Time of the first fin step [s].
    out : MetricSet
        Where the metrics are put.
    """
    t = traj["t_s"]
    if plane == "horizontal":
        angle, command = traj["psi_deg"], traj["rudder_cmd_deg"]
    else:
        angle, command = -traj["theta_deg"], traj["stern_cmd_deg"]
    i0 = int(np.searchsorted(t, start_s))
    if i0 >= len(t) - 2:
        for key in ("time_to_first_switch_s", "first_overshoot_deg", "second_overshoot_deg", "period_s"):
            out.put(key, None, "the run ends before the maneuver starts")
        out.values["overshoot_angles_deg"] = []
        return
    sign = np.sign(command[i0:])
    flips = i0 + np.nonzero(np.diff(sign) != 0)[0] + 1
    flips = flips[sign[flips - i0] != 0]
    dev = angle - angle[i0]
    if flips.size == 0:
        out.put("time_to_first_switch_s", None, "the angle never reached the switch angle; run longer")
        out.put("first_overshoot_deg", None, "no reversal")
        out.put("period_s", None, "no reversal")
        out.values["overshoot_angles_deg"] = []
        return
    out.put("time_to_first_switch_s", float(t[flips[0]] - start_s))
    overshoots = []
    for k, i in enumerate(flips):
        end = flips[k + 1] if k + 1 < flips.size else None
        if end is None:
            break  # the last swing is cut by the end of the run
        seg = dev[i:end] * np.sign(dev[i])
        overshoots.append(float(np.max(seg) - switch_deg))
    out.values["overshoot_angles_deg"] = overshoots
    names = ("first_overshoot_deg", "second_overshoot_deg")
    for k, key in enumerate(names):
        out.put(
            key, overshoots[k] if len(overshoots) > k else None, "the run ends before this swing is complete"
        )
    if flips.size >= 3:
        out.put("period_s", float(np.mean(np.diff(t[flips][::2]))))
    else:
        out.put("period_s", None, "fewer than three reversals; run longer")
