"""Zigzag (Kempf): ±deflection, reversed when the heading (horizontal) or pitch (vertical) passes ±switch.

The other fin pair holds the initial depth (horizontal zigzag) or heading (vertical zigzag).
A vertical zigzag starts nose down (δs > 0).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from auvsim_core.control.controllers import HOLD, ZIGZAG, Channel
from auvsim_core.design import Design
from auvsim_core.errors import DesignError
from auvsim_core.maneuvers.base import Maneuver, fin_angle, hold_depth, hold_heading, start_time
from auvsim_core.validate import choice, number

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
    plane: str = "horizontal"
    deflection_deg: float = DEFLECTION_DEG
    switch_deg: float = DEFLECTION_DEG
    start_s: float = 5.0

    @classmethod
    def _read(cls, doc: Mapping[str, Any], path: str, design: Design) -> dict[str, Any]:
        deflection = fin_angle(
            doc,
            "deflection_deg",
            path,
            design,
            default=min(cls.deflection_deg, design.fins.max_deflection_deg),
        )
        if deflection <= 0.0:
            raise DesignError(f"{path}.deflection_deg", deflection, "> 0")
        return {
            "plane": choice(doc, "plane", PLANES, path, default=cls.plane),
            "deflection_deg": deflection,
            "switch_deg": float(number(doc, "switch_deg", path, default=deflection, gt=0.0, le=60.0)),
            "start_s": start_time(doc, path, cls.start_s),
        }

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
