"""Straight run: fins held at fixed angles (0 by default), or depth and heading held by the autopilot."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

from auvsim_core.control.plan import Channel
from auvsim_core.maneuvers.base import Maneuver, constant, hold_depth, hold_heading
from auvsim_core.maneuvers.setting import setting
from auvsim_core.metrics.straight import STRAIGHT_METRICS, straight_metrics

if TYPE_CHECKING:
    from auvsim_core.metrics.common import MetricSet
    from auvsim_core.simulation.trajectory import Columns


@dataclass(frozen=True)
class Straight(Maneuver):
    """Fins held at fixed angles from t = 0, or the autopilot holding the initial depth and heading.

    Parameters
    ----------
    rudder_deg : float
        Rudder angle [deg] (unless ``hold_heading``).
    stern_plane_deg : float
        Stern-plane angle [deg] (unless ``hold_depth``).
    hold_depth : bool
        The depth autopilot holds the initial depth on the stern planes.
    hold_heading : bool
        The heading autopilot holds the initial heading on the rudder.
    """

    kind: ClassVar[str] = "straight"
    TITLE: ClassVar[str] = "straight run"
    REFERENCE: ClassVar[str] = "a trim run: the fins fixed, or the depth and heading held"
    DURATION_S: ClassVar[float] = 60.0
    METRICS: ClassVar[tuple[str, ...]] = STRAIGHT_METRICS
    SENSITIVITY_METRICS: ClassVar[tuple[str, ...]] = ("mean_speed_m_s", "depth_drift_m", "heading_drift_deg")
    rudder_deg: float = setting("angle", 0.0, "Rudder", "deg")
    stern_plane_deg: float = setting("angle", 0.0, "Stern planes", "deg")
    hold_depth: bool = setting("flag", False, "Hold depth")
    hold_heading: bool = setting("flag", False, "Hold heading")

    @property
    def start_s(self) -> float:
        """t = 0 [s]: a straight run has no execute time."""
        return 0.0

    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        # the initial depth and heading are held when hold_depth and hold_heading
        rudder = (
            hold_heading(initial_heading_rad)
            if self.hold_heading
            else constant(math.radians(self.rudder_deg))
        )
        stern = (
            hold_depth(initial_depth_m) if self.hold_depth else constant(math.radians(self.stern_plane_deg))
        )
        return rudder, stern

    def measure(self, traj: Columns, length_m: float, out: MetricSet) -> None:
        straight_metrics(traj, out)
