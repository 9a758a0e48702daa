"""Turning circle (paper §6.1): rudder stepped to ``rudder_deg`` at ``start_s``, propeller rate held."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

from auvsim_core.control.plan import Channel
from auvsim_core.maneuvers.base import Maneuver, constant, hold_depth, step
from auvsim_core.maneuvers.setting import MAX_TIME_S, setting
from auvsim_core.metrics.turning import TURNING_METRICS, turning_metrics

if TYPE_CHECKING:
    from auvsim_core.metrics.common import MetricSet
    from auvsim_core.simulation.trajectory import Columns


@dataclass(frozen=True)
class Turning(Maneuver):
    """The rudder stepped at ``start_s`` and held; the stern planes fixed or holding depth.

    Parameters
    ----------
    rudder_deg : float
        Rudder angle, > 0 turns to starboard [deg].
    start_s : float
        Time of the rudder step [s].
    stern_plane_deg : float
        Stern-plane angle, held from t = 0 [deg] (unless ``hold_depth``).
    hold_depth : bool
        The depth autopilot holds the initial depth on the stern planes.
    """

    kind: ClassVar[str] = "turning"
    TITLE: ClassVar[str] = "turning circle"
    REFERENCE: ClassVar[str] = "the paper §6.1; ITTC 7.5-04-02-01 (turning circle)"
    DURATION_S: ClassVar[float] = 250.0
    METRICS: ClassVar[tuple[str, ...]] = TURNING_METRICS
    SENSITIVITY_METRICS: ClassVar[tuple[str, ...]] = (
        "tactical_diameter_m", "advance_m", "transfer_m", "steady_turning_diameter_m", "speed_loss_fraction",
    )  # fmt: skip
    rudder_deg: float = setting("angle", 15.0, "Rudder", "deg")
    start_s: float = setting("number", 5.0, "Start", "s", ge=0.0, le=MAX_TIME_S)
    stern_plane_deg: float = setting("angle", 0.0, "Stern planes", "deg")
    hold_depth: bool = setting("flag", False, "Hold depth (stern-plane autopilot)")

    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        # the initial depth is held when hold_depth; the heading is not held
        stern = (
            hold_depth(initial_depth_m) if self.hold_depth else constant(math.radians(self.stern_plane_deg))
        )
        return step(self.start_s, math.radians(self.rudder_deg)), stern

    def measure(self, traj: Columns, length_m: float, out: MetricSet) -> None:
        turning_metrics(traj, self.start_s, length_m, out)
