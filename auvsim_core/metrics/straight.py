"""The metrics of a run without an execute point (a straight run, a user's schedule): its mean speed
through the water and how far its heading drifted."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from auvsim_core.metrics.common import MetricSet

if TYPE_CHECKING:
    from auvsim_core.simulation.trajectory import Columns

STRAIGHT_METRICS = ("mean_speed_m_s", "heading_drift_deg")
"""Every metric :func:`straight_metrics` puts."""


def straight_metrics(traj: Columns, out: MetricSet) -> None:
    """Add the mean speed through the water and the heading drift of ``traj``.

    Parameters
    ----------
    traj : Columns
        The run's columns.
    out : MetricSet
        Where the metrics are put.
    """
    out.put("mean_speed_m_s", float(np.mean(traj["speed_water_m_s"])))
    out.put("heading_drift_deg", float(traj["psi_deg"][-1] - traj["psi_deg"][0]))
