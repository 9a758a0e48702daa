"""Turning circle (paper §6.1): rudder stepped to ``rudder_deg`` at ``start_s``, propeller rate held."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from auvsim_core.control.controllers import ControlPlan
from auvsim_core.design import Design
from auvsim_core.maneuvers.base import Gains, constant, fin_angle, flag, hold_depth, start_time, step


@dataclass(frozen=True)
class Turning:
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
    def from_document(cls, doc: Mapping[str, Any], path: str, design: Design) -> Turning:
        """The maneuver of a scenario's ``maneuver`` object, each absent key at its field default.

        Parameters
        ----------
        doc : mapping
            The ``maneuver`` object.
        path : str
            Its dotted path, for messages.
        design : Design
            The vehicle (its fins' ``max_deflection_deg`` bounds the angles).

        Returns
        -------
        Turning
            The validated maneuver.

        Raises
        ------
        DesignError
            A value out of its range, naming the field.
        """
        return cls(
            rudder_deg=fin_angle(doc, "rudder_deg", path, design, default=cls.rudder_deg),
            start_s=start_time(doc, path, cls.start_s),
            stern_plane_deg=fin_angle(doc, "stern_plane_deg", path, design, default=cls.stern_plane_deg),
            hold_depth=flag(doc, "hold_depth", path, cls.hold_depth),
        )

    def plan(self, gains: Gains, initial_depth_m: float, initial_heading_rad: float) -> ControlPlan:
        """The fin laws from a start condition.

        Parameters
        ----------
        gains : Gains
            Autopilot gains, for the closed-loop channels.
        initial_depth_m : float
            Depth at t = 0 [m], held when ``hold_depth``.
        initial_heading_rad : float
            Heading at t = 0 [rad], unused.

        Returns
        -------
        ControlPlan
            The rudder step and the stern planes' law, in radians.
        """
        stern = (
            hold_depth(initial_depth_m) if self.hold_depth else constant(math.radians(self.stern_plane_deg))
        )
        return gains.apply(step(self.start_s, math.radians(self.rudder_deg)), stern)

    def to_dict(self) -> dict[str, Any]:
        """The maneuver as the scenario document writes it, defaults filled in.

        Returns
        -------
        dict
            ``type`` and ``rudder_deg``, ``start_s``, ``stern_plane_deg``, ``hold_depth``.
        """
        return {"type": self.kind, "rudder_deg": self.rudder_deg, "start_s": self.start_s,
                "stern_plane_deg": self.stern_plane_deg, "hold_depth": self.hold_depth}  # fmt: skip
