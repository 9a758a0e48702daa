"""A user-defined time series of rudder and stern-plane angles (open loop)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from auvsim_core.control.plan import HOLD, LINEAR, SCHEDULE, Channel
from auvsim_core.maneuvers.base import Maneuver
from auvsim_core.maneuvers.setting import TIME_COLUMN, column, setting
from auvsim_core.metrics.straight import STRAIGHT_METRICS, straight_metrics

if TYPE_CHECKING:
    from auvsim_core.metrics.common import MetricSet
    from auvsim_core.simulation.trajectory import Columns

INTERPOLATIONS = {"linear": LINEAR, "hold": HOLD}


@dataclass(frozen=True)
class Schedule(Maneuver):
    """A time series of rudder and stern-plane angles, open loop.

    Parameters
    ----------
    interpolation : str
        ``linear`` between the points, or ``hold`` each point's angles until the next.
    points : tuple[tuple[float, float, float], ...]
        ((t_s [s], rudder_deg [deg], stern_plane_deg [deg]), …), times non-decreasing (required).
    """

    kind: ClassVar[str] = "schedule"
    TITLE: ClassVar[str] = "deflection schedule"
    REFERENCE: ClassVar[str] = "the user's time series of fin angles, open loop"
    DURATION_S: ClassVar[float] = 90.0
    METRICS: ClassVar[tuple[str, ...]] = STRAIGHT_METRICS
    SENSITIVITY_METRICS: ClassVar[tuple[str, ...]] = ("mean_speed_m_s", "depth_drift_m", "heading_drift_deg")
    interpolation: str = setting("choice", "linear", "Interpolation", choices=tuple(INTERPOLATIONS))
    points: tuple[tuple[float, float, float], ...] = setting(
        "table", (), "Deflections", required=True, max_rows=100_000,
        columns=(
            TIME_COLUMN,
            column("rudder_deg", "angle", "Rudder", "deg", default=0.0),
            column("stern_plane_deg", "angle", "Stern planes", "deg", default=0.0),
        ),
        example=[
            {"t_s": 0.0, "rudder_deg": 0.0, "stern_plane_deg": 0.0},
            {"t_s": 5.0, "rudder_deg": 0.0, "stern_plane_deg": 0.0},
            {"t_s": 8.0, "rudder_deg": 10.0, "stern_plane_deg": 0.0},
            {"t_s": 30.0, "rudder_deg": 10.0, "stern_plane_deg": 0.0},
        ],
    )  # fmt: skip

    @property
    def start_s(self) -> float:
        """When the fins first leave their initial angles [s] (a linear ramp starts at the point before)."""
        _, r0, s0 = self.points[0]
        for i, (t, r, s) in enumerate(self.points):
            if r != r0 or s != s0:
                return self.points[i - 1][0] if self.interpolation == "linear" else t
        return self.points[0][0]

    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        # open loop: the initial depth and heading are not held
        times = np.array([p[0] for p in self.points])
        mode = INTERPOLATIONS[self.interpolation]
        rudder = Channel(SCHEDULE, times, np.radians([p[1] for p in self.points]), mode)
        stern = Channel(SCHEDULE, times.copy(), np.radians([p[2] for p in self.points]), mode)
        return rudder, stern

    def measure(self, traj: Columns, length_m: float, out: MetricSet) -> None:
        straight_metrics(traj, out)
