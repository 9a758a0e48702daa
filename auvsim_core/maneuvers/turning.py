"""Turning circle (paper §6.1): rudder stepped to ``rudder_deg`` at ``start_s``, propeller rate held."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from auvsim_core.control.controllers import Channel
from auvsim_core.design import Design
from auvsim_core.maneuvers.base import Maneuver, constant, fin_angle, flag, hold_depth, start_time, step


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
    rudder_deg: float = 15.0
    start_s: float = 5.0
    stern_plane_deg: float = 0.0
    hold_depth: bool = False

    @classmethod
    def _read(cls, doc: Mapping[str, Any], path: str, design: Design) -> dict[str, Any]:
        return {
            "rudder_deg": fin_angle(doc, "rudder_deg", path, design, default=cls.rudder_deg),
            "start_s": start_time(doc, path, cls.start_s),
            "stern_plane_deg": fin_angle(doc, "stern_plane_deg", path, design, default=cls.stern_plane_deg),
            "hold_depth": flag(doc, "hold_depth", path, cls.hold_depth),
        }

    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        # the initial depth is held when hold_depth; the heading is not held
        stern = (
            hold_depth(initial_depth_m) if self.hold_depth else constant(math.radians(self.stern_plane_deg))
        )
        return step(self.start_s, math.radians(self.rudder_deg)), stern
