"""Depth change (paper §6.2): a depth schedule followed by the PD depth autopilot on the stern planes.

The default schedule is the paper's: 1 m, 3 m from 5 s, back to 1 m at 80 s (depths positive
down, README, Conventions). The rudder holds the initial heading.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from auvsim_core.control.plan import DEPTH_PD, HOLD, Channel
from auvsim_core.maneuvers.base import Maneuver, constant, hold_heading
from auvsim_core.maneuvers.setting import TIME_COLUMN, column, setting
from auvsim_core.metrics.depth import DEPTH_METRICS, depth_metrics

if TYPE_CHECKING:
    from auvsim_core.metrics.common import MetricSet
    from auvsim_core.simulation.trajectory import Columns

PAPER_SCHEDULE = ((0.0, 1.0), (5.0, 3.0), (80.0, 1.0))


@dataclass(frozen=True)
class DepthChange(Maneuver):
    """A depth schedule followed by the depth autopilot on the stern planes.

    Parameters
    ----------
    schedule : tuple[tuple[float, float], ...]
        ((t_s [s], depth_m [m]), …): each depth held from its time on.
    hold_heading : bool
        The heading autopilot holds the initial heading on the rudder (else the rudder is at 0).
    """

    kind: ClassVar[str] = "depth_change"
    TITLE: ClassVar[str] = "depth change"
    REFERENCE: ClassVar[str] = "the paper §6.2 (1 m → 3 m at 5 s, back at 80 s)"
    DURATION_S: ClassVar[float] = 150.0
    METRICS: ClassVar[tuple[str, ...]] = DEPTH_METRICS
    SENSITIVITY_METRICS: ClassVar[tuple[str, ...]] = (
        "rise_time_s",
        "overshoot_m",
        "settling_time_s",
        "max_pitch_deg",
    )
    schedule: tuple[tuple[float, float], ...] = setting(
        "table", PAPER_SCHEDULE, "Depth schedule, each depth held from its time on",
        columns=(TIME_COLUMN, column("depth_m", "number", "Depth", "m", ge=0.0, le=1e4)),
        max_rows=10_000,
    )  # fmt: skip
    hold_heading: bool = setting("flag", True, "Hold heading")

    @property
    def start_s(self) -> float:
        """The first change of the reference depth [s]."""
        depths = [d for _, d in self.schedule]
        for (t, d), d0 in zip(self.schedule[1:], depths, strict=False):
            if d != d0:
                return t
        return self.schedule[0][0]

    def default_initial_depth_m(self) -> float:
        """The schedule's first depth [m]: the run starts where it begins."""
        return self.schedule[0][1]

    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        # the schedule sets the depths (the initial one is not held); the initial heading is held
        # when hold_heading
        stern = Channel(
            DEPTH_PD, np.array([t for t, _ in self.schedule]), np.array([d for _, d in self.schedule]), HOLD
        )
        rudder = hold_heading(initial_heading_rad) if self.hold_heading else constant(0.0)
        return rudder, stern

    def measure(self, traj: Columns, length_m: float, out: MetricSet) -> None:
        depth_metrics(traj, self.schedule, length_m, out)
