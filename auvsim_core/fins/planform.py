"""Trapezoidal fin planform: area, span, taper and sweep → chords and aspect ratio."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class FinPlanform:
    """One fin of a pair (rudder or stern plane), exposed part outside the hull.

    Parameters
    ----------
    area_m2 : float
        Planform area S of one fin [m²].
    span_m : float
        Exposed span b of one fin, root (on the hull) to tip [m].
    taper_ratio : float
        Tip chord / root chord λ [-].
    sweep_deg : float
        Quarter-chord sweep angle Ω [deg].
    position_from_nose_m : float
        Axial position of the middle of the root chord from the nose tip [m] (the fin's lift point
        under ``hydro.fin_lift_point: fin_position``).
    """

    area_m2: float
    span_m: float
    taper_ratio: float
    sweep_deg: float
    position_from_nose_m: float

    @property
    def root_chord_m(self) -> float:
        """c_r = 2S / (b (1 + λ)) [m] (trapezoid)."""
        return 2.0 * self.area_m2 / (self.span_m * (1.0 + self.taper_ratio))

    @property
    def tip_chord_m(self) -> float:
        """c_t = λ c_r [m]."""
        return self.taper_ratio * self.root_chord_m

    @property
    def mean_chord_m(self) -> float:
        """Geometric mean chord S / b [m]."""
        return self.area_m2 / self.span_m

    @property
    def mean_aerodynamic_chord_m(self) -> float:
        """MAC = (2/3) c_r (1 + λ + λ²) / (1 + λ) [m]."""
        lam = self.taper_ratio
        return 2.0 / 3.0 * self.root_chord_m * (1.0 + lam + lam * lam) / (1.0 + lam)

    @property
    def aspect_ratio(self) -> float:
        """AR = b² / S of one exposed fin [-]."""
        return self.span_m**2 / self.area_m2

    @property
    def sweep_rad(self) -> float:
        """Quarter-chord sweep angle Ω [rad]."""
        return math.radians(self.sweep_deg)

    def to_dict(self) -> dict[str, float]:
        """The JSON of one fin: the given planform and the chords and aspect ratio derived from it.

        Returns
        -------
        dict of str to float
            The fields above and ``root_chord_m``, ``tip_chord_m``, ``mean_chord_m``,
            ``mean_aerodynamic_chord_m`` [m] and ``aspect_ratio`` [-].
        """
        return {
            "area_m2": self.area_m2,
            "span_m": self.span_m,
            "taper_ratio": self.taper_ratio,
            "sweep_deg": self.sweep_deg,
            "position_from_nose_m": self.position_from_nose_m,
            "root_chord_m": self.root_chord_m,
            "tip_chord_m": self.tip_chord_m,
            "mean_chord_m": self.mean_chord_m,
            "mean_aerodynamic_chord_m": self.mean_aerodynamic_chord_m,
            "aspect_ratio": self.aspect_ratio,
        }
