"""A toy maneuver in one file, as a user adds one: a rudder pulse, registered on import.

``AUVSIM_PLUGINS=toy_maneuver`` (this folder on ``PYTHONPATH``) loads it in every process of the
CLI and the service; tests/test_maneuver_plugin.py sees it in the CLI, the API, the GUI's form
and a sweep.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from auvsim_core.control.plan import HOLD, SCHEDULE, Channel
from auvsim_core.maneuvers.base import Maneuver, constant
from auvsim_core.maneuvers.catalog import register
from auvsim_core.maneuvers.setting import setting
from auvsim_core.metrics.common import MetricSet
from auvsim_core.simulation.trajectory import Columns


@register
@dataclass(frozen=True)
class Pulse(Maneuver):
    """The rudder at ``rudder_deg`` from ``start_s`` for ``pulse_s``, then at 0; the stern planes at 0."""

    kind: ClassVar[str] = "pulse"
    TITLE: ClassVar[str] = "rudder pulse"
    REFERENCE: ClassVar[str] = "a test's toy"
    DURATION_S: ClassVar[float] = 12.0
    METRICS: ClassVar[tuple[str, ...]] = ("heading_change_deg",)
    SENSITIVITY_METRICS: ClassVar[tuple[str, ...]] = ("heading_change_deg",)
    rudder_deg: float = setting("angle", 10.0, "Pulse rudder", "deg")
    start_s: float = setting("number", 2.0, "Pulse start", "s", ge=0.0, le=100.0)
    pulse_s: float = setting("number", 3.0, "Pulse length", "s", gt=0.0, le=100.0)

    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        times = np.array([0.0, self.start_s, self.start_s + self.pulse_s])
        rudder = Channel(SCHEDULE, times, np.array([0.0, math.radians(self.rudder_deg), 0.0]), HOLD)
        return rudder, constant(0.0)

    def measure(self, traj: Columns, length_m: float, out: MetricSet) -> None:
        out.put("heading_change_deg", float(traj["psi_deg"][-1] - traj["psi_deg"][0]))
