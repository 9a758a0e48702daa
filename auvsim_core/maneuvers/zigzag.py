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

from auvsim_core.control.controllers import HOLD, ZIGZAG, Channel, ControlPlan
from auvsim_core.design import Design
from auvsim_core.errors import DesignError
from auvsim_core.maneuvers.base import Gains, fin_angle, hold_depth, hold_heading, start_time
from auvsim_core.validate import choice, number

PLANES = ("horizontal", "vertical")
DEFLECTION_DEG = 20.0  # the default deflection (and so switch), capped at the design's max deflection


@dataclass(frozen=True)
class Zigzag:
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
    def from_document(cls, doc: Mapping[str, Any], path: str, design: Design) -> Zigzag:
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
        Zigzag
            The validated maneuver.

        Raises
        ------
        DesignError
            A value out of its range, naming the field.
        """
        deflection = fin_angle(
            doc,
            "deflection_deg",
            path,
            design,
            default=min(cls.deflection_deg, design.fins.max_deflection_deg),
        )
        if deflection <= 0.0:
            raise DesignError(f"{path}.deflection_deg", deflection, "> 0")
        return cls(
            plane=choice(doc, "plane", PLANES, path, default=cls.plane),
            deflection_deg=deflection,
            switch_deg=float(number(doc, "switch_deg", path, default=deflection, gt=0.0, le=60.0)),
            start_s=start_time(doc, path, cls.start_s),
        )

    def plan(self, gains: Gains, initial_depth_m: float, initial_heading_rad: float) -> ControlPlan:
        """The fin laws from a start condition.

        Parameters
        ----------
        gains : Gains
            Autopilot gains, for the closed-loop channels.
        initial_depth_m : float
            Depth at t = 0 [m], held in a horizontal zigzag.
        initial_heading_rad : float
            Heading at t = 0 [rad], held in a vertical zigzag.

        Returns
        -------
        ControlPlan
            The zigzag law on one fin pair and the autopilot on the other, in radians.
        """
        zig = Channel(ZIGZAG, np.zeros(1), np.zeros(1), HOLD)
        law = (math.radians(self.deflection_deg), math.radians(self.switch_deg), self.start_s)
        if self.plane == "horizontal":
            return gains.apply(zig, hold_depth(initial_depth_m), zigzag_rudder=law)
        return gains.apply(hold_heading(initial_heading_rad), zig, zigzag_stern=law)

    def to_dict(self) -> dict[str, Any]:
        """The maneuver as the scenario document writes it, defaults filled in.

        Returns
        -------
        dict
            ``type`` and ``plane``, ``deflection_deg``, ``switch_deg``, ``start_s``.
        """
        return {"type": self.kind, "plane": self.plane, "deflection_deg": self.deflection_deg,
                "switch_deg": self.switch_deg, "start_s": self.start_s}  # fmt: skip
