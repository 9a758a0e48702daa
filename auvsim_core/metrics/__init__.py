"""Maneuver metrics (paper Table 7 and the ITTC's usual ones): snake-case keys with their unit.

An undefined metric is null, with the reason."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from auvsim_core.metrics.common import Metrics, MetricSet

if TYPE_CHECKING:
    from auvsim_core.simulation.runner import Run

__all__ = ["RUN_METRICS", "MetricSet", "Metrics", "compute_metrics"]

RUN_METRICS = (
    "trim_rpm", "trim_thrust_n", "initial_speed_m_s", "min_speed_m_s", "max_roll_deg", "max_pitch_deg",
    "depth_drift_m", "length_m",
)  # fmt: skip
"""The metrics of every run, whatever its maneuver (:func:`compute_metrics`)."""
STOP_METRICS = ("stop_reason", "stop_time_s")
"""The metrics of a run that ended before its duration."""


def compute_metrics(run: Run) -> Metrics:
    """The metrics of a run for its scenario's maneuver, plus the general ones of every run.

    Speeds and paths are those through the water (the current's drift removed), with the path
    metrics repeated over the ground under ``…_over_ground…`` names; a run that ended early adds
    its ``stop_reason`` and ``stop_time_s``.

    Parameters
    ----------
    run : Run
        A finished run (``simulation.runner.run``): its scenario, columns and model.

    Returns
    -------
    Metrics
        ``maneuver``, every metric (snake case with its unit; None when undefined) and
        ``undefined`` (the reason of each None).

    References
    ----------
    ITTC (2002). Recommended Procedures and Guidelines 7.5-04-02-01, Full Scale Manoeuvring
    Trials.
    """
    traj, length_m, m = run.columns, run.length_m, run.scenario.maneuver  # only the columns read
    out = MetricSet(m.kind)
    z, speed = traj["z_m"], traj["speed_water_m_s"]
    out.put("trim_rpm", float(traj["propeller_rpm"][0]))
    out.put("trim_thrust_n", float(traj["thrust_n"][0]))
    out.put("initial_speed_m_s", float(speed[0]))  # through the water, as every speed here
    out.put("min_speed_m_s", float(np.min(speed)))
    out.put("max_roll_deg", float(np.max(np.abs(traj["phi_deg"]))))
    out.put("max_pitch_deg", float(np.max(np.abs(traj["theta_deg"]))))
    out.put("depth_drift_m", float(z[-1] - z[0]))
    out.put("length_m", length_m)
    m.measure(traj, length_m, out)  # the maneuver's own (maneuvers/catalog.py)
    metrics = out.to_dict()
    if run.stop_reason is not None:
        metrics.update(zip(STOP_METRICS, (run.stop_reason, run.stop_time_s), strict=True))
    return metrics
