"""DRDC standard body (Mackay 2003; paper Table 4): 2D nose, cylinder, 3D tail."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from auvsim_core.errors import DesignError
from auvsim_core.hull.base import FloatArray, Hull
from auvsim_core.validate import join


def _nose_over_d(s: FloatArray | float) -> FloatArray:
    """Published nose R/D at s = x/D (paper Table 4)."""
    s = np.asarray(s, dtype=float)
    return 0.8685 * np.sqrt(s) - 0.3978 * s + 0.006511 * s**2 + 0.005086 * s**3


def _nose_slope(s: float) -> float:
    return 0.8685 / (2.0 * math.sqrt(s)) - 0.3978 + 2 * 0.006511 * s + 3 * 0.005086 * s**2


# The published nose peaks at x/D = 1.749 with R/D = 0.49997 and falls to 0.49937 at x = 2D
# (slope −0.0037 there): it is held at its peak from there to 2D and scaled by 1.00007 to reach
# D/2, so that r and r' are continuous at the join with the cylinder.
def _nose_peak() -> float:
    """The root of ``_nose_slope`` in 1 < s < 2: with t = √s, t · slope is the quintic
    0.015258 t⁵ + 0.013022 t³ − 0.3978 t + 0.43425 (numpy's roots; scipy's solvers cost a third of a
    second to import in every process)."""
    t = np.roots([3 * 0.005086, 0.0, 2 * 0.006511, 0.0, -0.3978, 0.8685 / 2.0])
    (root,) = [r.real for r in t if abs(r.imag) < 1e-12 and 1.0 < r.real**2 < 2.0]
    return float(root**2)


NOSE_PEAK = _nose_peak()
NOSE_SCALE = 0.5 / float(_nose_over_d(NOSE_PEAK))


@dataclass(frozen=True)
class DrdcHull(Hull):
    """DRDC standard body; the cylinder length is L − 5D.

    Parameters
    ----------
    length_m : float
        Overall length L, at least 5 D [m].
    diameter_m : float
        Maximum diameter D [m].
    """

    family: str = field(init=False, default="drdc")

    TITLE: ClassVar[str] = "DRDC standard body"
    REFERENCE: ClassVar[str] = "Mackay (2003), DRDC Atlantic; paper Table 4"
    CONSTRAINTS: ClassVar[tuple[str, ...]] = ("length_m >= 5 diameter_m (2D nose, 3D tail)",)

    def _check(self, path: str) -> None:
        length, diameter = self.length_m, self.diameter_m
        if length < 5.0 * diameter:
            raise DesignError(
                join(path, "length_m"), length, f">= 5 diameter_m = {5 * diameter:g} m for the DRDC body"
            )

    def _radius(self, x: FloatArray) -> FloatArray:
        d, length = self.diameter_m, self.length_m
        nose = d * NOSE_SCALE * _nose_over_d(np.clip(x / d, 0.0, NOSE_PEAK))
        s = np.clip((length - x) / d, 0.0, 3.0)  # from the tail end
        tail = d * (s / 3.0 - s**2 / 18.0)  # R/D = (1/3)(x/D) − (1/18)(x/D)²
        return np.where(x < 2.0 * d, nose, np.where(x <= length - 3.0 * d, 0.5 * d, tail))

    def joins_m(self) -> tuple[float, ...]:
        """The end of the nose and the start of the tail.

        Returns
        -------
        tuple of float
            (2 D, L − 3 D) from the nose tip [m].
        """
        return (2.0 * self.diameter_m, self.length_m - 3.0 * self.diameter_m)

    def parameters(self) -> dict[str, float]:
        """The lengths of the three pieces and the constants of the nose's fit.

        Returns
        -------
        dict of str to float
            Lengths in m, the tail's end half-angle in deg, ``nose_scale`` and
            ``nose_peak_x_over_d`` [-].
        """
        return {
            "nose_length_m": 2.0 * self.diameter_m,
            "midbody_length_m": self.length_m - 5.0 * self.diameter_m,
            "tail_length_m": 3.0 * self.diameter_m,
            "nose_scale": NOSE_SCALE,
            "nose_peak_x_over_d": NOSE_PEAK,
            "tail_half_angle_deg": math.degrees(math.atan(1.0 / 3.0)),
        }
