"""Straight run: fins held at fixed angles (0 by default), or depth and heading held by the autopilot."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from auvsim_core.control.controllers import Channel
from auvsim_core.design import Design
from auvsim_core.maneuvers.base import Maneuver, constant, fin_angle, flag, hold_depth, hold_heading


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
    rudder_deg: float = 0.0
    stern_plane_deg: float = 0.0
    hold_depth: bool = False
    hold_heading: bool = False

    @property
    def start_s(self) -> float:
        """t = 0 [s]: a straight run has no execute time."""
        return 0.0

    @classmethod
    def _read(cls, doc: Mapping[str, Any], path: str, design: Design) -> dict[str, Any]:
        return {
            "rudder_deg": fin_angle(doc, "rudder_deg", path, design, default=cls.rudder_deg),
            "stern_plane_deg": fin_angle(doc, "stern_plane_deg", path, design, default=cls.stern_plane_deg),
            "hold_depth": flag(doc, "hold_depth", path, cls.hold_depth),
            "hold_heading": flag(doc, "hold_heading", path, cls.hold_heading),
        }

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
