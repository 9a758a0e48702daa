"""Helical descent (paper §6.3): rudder and stern planes stepped together at ``start_s`` and held."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from auvsim_core.control.controllers import Channel
from auvsim_core.design import Design
from auvsim_core.maneuvers.base import Maneuver, fin_angle, start_time, step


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
    rudder_deg: float = 15.0
    stern_plane_deg: float = 10.0
    start_s: float = 5.0

    @classmethod
    def _read(cls, doc: Mapping[str, Any], path: str, design: Design) -> dict[str, Any]:
        return {
            "rudder_deg": fin_angle(doc, "rudder_deg", path, design, default=cls.rudder_deg),
            "stern_plane_deg": fin_angle(doc, "stern_plane_deg", path, design, default=cls.stern_plane_deg),
            "start_s": start_time(doc, path, cls.start_s),
        }

    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        # open loop: the initial depth and heading are not held
        return (
            step(self.start_s, math.radians(self.rudder_deg)),
            step(self.start_s, math.radians(self.stern_plane_deg)),
        )
