"""Depth-change metrics (paper §6.2, Table 7) for each step of the depth schedule.

For the first change (and the return, prefixed ``return_``): rise time 10 → 90 % of the step,
settling time into a band of 5 % of the step, overshoot past the target, the mean depth-change
rate over the rise in hull lengths per 10 s, and the largest pitch of the whole run.
"""

from __future__ import annotations

import itertools
from typing import TYPE_CHECKING

import numpy as np

from auvsim_core.metrics.common import FloatArray, MetricSet, crossing_time, settle_index

if TYPE_CHECKING:
    from auvsim_core.simulation.trajectory import Columns

BAND = 0.05
STEP_METRICS = (
    "rise_time_s",
    "depth_change_rate_L_per_10s",
    "settling_time_s",
    "overshoot_m",
    "depth_error_m",
)
DEPTH_METRICS = (*STEP_METRICS, *("return_" + name for name in STEP_METRICS), "max_depth_m")
"""Every metric :func:`depth_metrics` puts: those of the first step, of the return, the deepest."""


def depth_metrics(
    traj: Columns, schedule: tuple[tuple[float, float], ...], length_m: float, out: MetricSet
) -> None:
    """Add the depth-step metrics of ``traj``: the first change of the schedule and its return.

    Parameters
    ----------
    traj : Columns
        The run's columns (those of ``simulation.trajectory.COLUMNS``): a Trajectory, or a run's
        ``RunColumns``.
    schedule : tuple of (float, float)
        The depth reference, (time [s], depth [m]) pairs; a change is a pair whose depth differs
        from the one before.
    length_m : float
        The vehicle's length [m], for the depth-change rate in lengths per 10 s.
    out : MetricSet
        Where the metrics are put.
    """
    t, z = traj["t_s"], traj["z_m"]
    out.put("max_pitch_deg", float(np.max(np.abs(traj["theta_deg"]))))
    out.put("max_depth_m", float(np.max(z)))
    steps = [(t1, d0, d1) for (_, d0), (t1, d1) in itertools.pairwise(schedule) if d1 != d0]
    if not steps:
        out.put("rise_time_s", None, "the depth schedule has no change")
        return
    for k, (t1, d0, d1) in enumerate(steps[:2]):
        prefix = "" if k == 0 else "return_"
        t_end = steps[k + 1][0] if k + 1 < len(steps) else float(t[-1])
        _step_metrics(t, z, t1, t_end, d0, d1, length_m, prefix, out)


def _step_metrics(
    t: FloatArray,
    z: FloatArray,
    t1: float,
    t_end: float,
    d0: float,
    d1: float,
    length_m: float,
    prefix: str,
    out: MetricSet,
) -> None:
    i1, i2 = int(np.searchsorted(t, t1)), int(np.searchsorted(t, t_end, side="right"))
    keys = ("rise_time_s", "settling_time_s", "overshoot_m", "depth_change_rate_L_per_10s", "depth_error_m")
    if i2 - i1 < 3:
        for key in keys:
            out.put(prefix + key, None, "the run ends before this depth change")
        return
    delta = d1 - d0
    sign = 1.0 if delta > 0.0 else -1.0
    progress = sign * (z[i1:i2] - d0) / abs(delta)  # 0 at the old depth, 1 at the new
    tt = t[i1:i2]
    t10 = crossing_time(tt, progress, 0.1)
    t90 = crossing_time(tt, progress, 0.9)
    if t10 is None or t90 is None or t90 <= t10:
        why = "the depth did not pass from 10 % to 90 % of the change before the next change or the end"
        for key in ("rise_time_s", "depth_change_rate_L_per_10s"):
            out.put(prefix + key, None, why)
    else:
        out.put(prefix + "rise_time_s", t90 - t10)
        out.put(prefix + "depth_change_rate_L_per_10s", 0.8 * abs(delta) / (t90 - t10) * 10.0 / length_m)
    j = settle_index(progress, 1.0, BAND)
    out.put(prefix + "settling_time_s", None if j is None else float(tt[j] - t1),
            "not within 5 % of the step before the next change or the end")  # fmt: skip
    out.put(prefix + "overshoot_m", max(0.0, float(np.max(progress)) - 1.0) * abs(delta))
    out.put(prefix + "depth_error_m", float(z[i2 - 1] - d1))
