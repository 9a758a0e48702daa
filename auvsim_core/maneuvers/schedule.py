"""A user-defined time series of rudder and stern-plane angles (open loop)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from auvsim_core.control.controllers import HOLD, LINEAR, SCHEDULE, Channel, ControlPlan
from auvsim_core.design import Design
from auvsim_core.maneuvers.base import Gains, fin_angle, timed_points
from auvsim_core.validate import choice, join

INTERPOLATIONS = {"linear": LINEAR, "hold": HOLD}


@dataclass(frozen=True)
class Schedule:
    """A time series of rudder and stern-plane angles, open loop.

    Parameters
    ----------
    points : tuple[tuple[float, float, float], ...]
        ((t_s [s], rudder_deg [deg], stern_plane_deg [deg]), …), times non-decreasing.
    interpolation : str
        ``linear`` between the points, or ``hold`` each point's angles until the next.
    """

    kind: ClassVar[str] = "schedule"
    points: tuple[tuple[float, float, float], ...]
    interpolation: str = "linear"

    @property
    def start_s(self) -> float:
        """When the fins first leave their initial angles [s] (a linear ramp starts at the point before)."""
        _, r0, s0 = self.points[0]
        for i, (t, r, s) in enumerate(self.points):
            if r != r0 or s != s0:
                return self.points[i - 1][0] if self.interpolation == "linear" else t
        return self.points[0][0]

    @classmethod
    def from_document(cls, doc: Mapping[str, Any], path: str, design: Design) -> Schedule:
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
        Schedule
            The validated maneuver.

        Raises
        ------
        DesignError
            A value out of its range, naming the field.
        """
        keys = '"t_s", "rudder_deg", "stern_plane_deg"'
        points = [
            (
                t,
                fin_angle(point, "rudder_deg", p, design, 0.0),
                fin_angle(point, "stern_plane_deg", p, design, 0.0),
            )
            for t, point, p in timed_points(doc.get("points"), join(path, "points"), keys, 100_000)
        ]
        interpolation = choice(doc, "interpolation", list(INTERPOLATIONS), path, default=cls.interpolation)
        return cls(points=tuple(points), interpolation=interpolation)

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
            The two schedules, in radians.
        """
        times = np.array([p[0] for p in self.points])
        mode = INTERPOLATIONS[self.interpolation]
        rudder = Channel(SCHEDULE, times, np.radians([p[1] for p in self.points]), mode)
        stern = Channel(SCHEDULE, times.copy(), np.radians([p[2] for p in self.points]), mode)
        return gains.apply(rudder, stern)

    def to_dict(self) -> dict[str, Any]:
        """The maneuver as the scenario document writes it, defaults filled in.

        Returns
        -------
        dict
            ``type`` and ``interpolation``, ``points`` [{``t_s``, ``rudder_deg``, ``stern_plane_deg``}].
        """
        return {
            "type": self.kind,
            "interpolation": self.interpolation,
            "points": [{"t_s": t, "rudder_deg": r, "stern_plane_deg": s} for t, r, s in self.points],
        }
