"""Helical descent (paper §6.3): rudder and stern planes stepped together at ``start_s`` and held."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

from auvsim_core.control.plan import Channel
from auvsim_core.maneuvers.base import Maneuver, step
from auvsim_core.maneuvers.setting import MAX_TIME_S, setting
from auvsim_core.metrics.helical import HELICAL_METRICS, helical_metrics

if TYPE_CHECKING:
    from auvsim_core.metrics.common import MetricSet
    from auvsim_core.simulation.trajectory import Columns


@dataclass(frozen=True)
class Helical(Maneuver):
    """Rudder and stern planes stepped together at ``start_s`` and held.

    Parameters
    ----------
    rudder_deg : float
        Rudder angle, > 0 turns to starboard [deg].
    stern_plane_deg : float
        Stern-plane angle, > 0 dives [deg].
    start_s : float
        Time of the steps [s].
    """

    kind: ClassVar[str] = "helical"
    TITLE: ClassVar[str] = "helical descent"
    REFERENCE: ClassVar[str] = "the paper §6.3"
    DURATION_S: ClassVar[float] = 75.0
    METRICS: ClassVar[tuple[str, ...]] = HELICAL_METRICS
    SENSITIVITY_METRICS: ClassVar[tuple[str, ...]] = ("helix_diameter_m", "helix_pitch_m", "descent_rate_m_s")
    rudder_deg: float = setting("angle", 15.0, "Rudder", "deg")
    stern_plane_deg: float = setting("angle", 10.0, "Stern planes", "deg")
    start_s: float = setting("number", 5.0, "Start", "s", ge=0.0, le=MAX_TIME_S)

    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        # open loop: the initial depth and heading are not held
        return (
            step(self.start_s, math.radians(self.rudder_deg)),
            step(self.start_s, math.radians(self.stern_plane_deg)),
        )

    def measure(self, traj: Columns, length_m: float, out: MetricSet) -> None:
        helical_metrics(traj, self.start_s, length_m, out)
