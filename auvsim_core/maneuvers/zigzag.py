"""Zigzag (Kempf): ±deflection, reversed when the heading (horizontal) or pitch (vertical) passes ±switch.

The other fin pair holds the initial depth (horizontal zigzag) or heading (vertical zigzag).
A vertical zigzag starts nose down (δs > 0).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from auvsim_core.control.plan import HOLD, ZIGZAG, Channel
from auvsim_core.design import Design
from auvsim_core.maneuvers.base import Maneuver, hold_depth, hold_heading
from auvsim_core.maneuvers.setting import MAX_TIME_S, setting
from auvsim_core.metrics.zigzag import ZIGZAG_METRICS, zigzag_metrics
from auvsim_core.validate import Field

if TYPE_CHECKING:
    from auvsim_core.metrics.common import MetricSet
    from auvsim_core.simulation.trajectory import Columns

PLANES = ("horizontal", "vertical")
DEFLECTION_DEG = 20.0  # the default deflection (and so switch), capped at the design's max deflection


@dataclass(frozen=True)
class Zigzag(Maneuver):
    """±deflection on the rudder (horizontal) or stern planes (vertical), reversed at ±switch.

    Parameters
    ----------
    plane : str
        ``horizontal`` (rudder, heading) or ``vertical`` (stern planes, pitch).
    deflection_deg : float
        Fin angle, > 0 [deg]; a document's default is :data:`DEFLECTION_DEG` or the design's
        max deflection, the smaller.
    switch_deg : float
        Heading or pitch change from its value at ``start_s`` that reverses the fins [deg]; a
        document's default is the deflection.
    start_s : float
        Execute time [s].
    """

    kind: ClassVar[str] = "zigzag"
    TITLE: ClassVar[str] = "zigzag"
    REFERENCE: ClassVar[str] = "Kempf's zigzag; ITTC 7.5-04-02-01 (zig-zag test)"
    DURATION_S: ClassVar[float] = 120.0
    METRICS: ClassVar[tuple[str, ...]] = ZIGZAG_METRICS
    SENSITIVITY_METRICS: ClassVar[tuple[str, ...]] = (
        "first_overshoot_deg",
        "second_overshoot_deg",
        "period_s",
    )
    plane: str = setting("choice", "horizontal", "Plane", choices=PLANES)
    deflection_deg: float = setting(
        "angle", DEFLECTION_DEG, "Deflection", "deg", gt=0.0,
        default_rule=f"{DEFLECTION_DEG:g} deg or the design's fins.max_deflection_deg, the smaller",
    )  # fmt: skip
    switch_deg: float = setting(
        "number", DEFLECTION_DEG, "Switch at", "deg", gt=0.0, le=60.0,
        default_rule="the deflection",
    )  # fmt: skip
    start_s: float = setting("number", 5.0, "Start", "s", ge=0.0, le=MAX_TIME_S)

    @classmethod
    def _default(cls, spec: Field, read: Mapping[str, Any], design: Design) -> Any:
        if spec.name == "deflection_deg":
            return min(cls.deflection_deg, design.fins.max_deflection_deg)
        if spec.name == "switch_deg":
            return read["deflection_deg"]
        return super()._default(spec, read, design)

    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        # the zigzag on one fin pair, the autopilot holding the initial depth (horizontal zigzag)
        # or heading (vertical) on the other
        zig = Channel(ZIGZAG, np.zeros(1), np.zeros(1), HOLD)
        if self.plane == "horizontal":
            return zig, hold_depth(initial_depth_m)
        return hold_heading(initial_heading_rad), zig

    def _zigzag(self) -> dict[str, tuple[float, float, float]]:
        law = (math.radians(self.deflection_deg), math.radians(self.switch_deg), self.start_s)
        return {"zigzag_rudder" if self.plane == "horizontal" else "zigzag_stern": law}

    def measure(self, traj: Columns, length_m: float, out: MetricSet) -> None:
        zigzag_metrics(traj, self.plane, self.switch_deg, self.start_s, out)
