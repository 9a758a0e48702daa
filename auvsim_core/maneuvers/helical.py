"""Helical descent (paper §6.3): rudder and stern planes stepped together at ``start_s`` and held."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from auvsim_core.control.controllers import ControlPlan
from auvsim_core.design import Design
from auvsim_core.maneuvers.base import Gains, fin_angle, start_time, step


@dataclass(frozen=True)
class Helical:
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
    def from_document(cls, doc: Mapping[str, Any], path: str, design: Design) -> Helical:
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
        Helical
            The validated maneuver.

        Raises
        ------
        DesignError
            A value out of its range, naming the field.
        """
        return cls(
            rudder_deg=fin_angle(doc, "rudder_deg", path, design, default=cls.rudder_deg),
            stern_plane_deg=fin_angle(doc, "stern_plane_deg", path, design, default=cls.stern_plane_deg),
            start_s=start_time(doc, path, cls.start_s),
        )

    def plan(self, gains: Gains, initial_depth_m: float, initial_heading_rad: float) -> ControlPlan:
        """The fin laws from a start condition.

        Parameters
        ----------
        gains : Gains
            Autopilot gains, for the closed-loop channels.
        initial_depth_m : float
            Depth at t = 0 [m], unused.
        initial_heading_rad : float
            Heading at t = 0 [rad], unused.

        Returns
        -------
        ControlPlan
            The two steps, in radians.
        """
        return gains.apply(
            step(self.start_s, math.radians(self.rudder_deg)),
            step(self.start_s, math.radians(self.stern_plane_deg)),
        )

    def to_dict(self) -> dict[str, Any]:
        """The maneuver as the scenario document writes it, defaults filled in.

        Returns
        -------
        dict
            ``type`` and ``rudder_deg``, ``stern_plane_deg``, ``start_s``.
        """
        return {"type": self.kind, "rudder_deg": self.rudder_deg, "stern_plane_deg": self.stern_plane_deg,
                "start_s": self.start_s}  # fmt: skip
