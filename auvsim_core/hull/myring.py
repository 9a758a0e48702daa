"""Myring hull (Myring 1976; paper Table 4), with optional blunt nose and tail offsets."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from auvsim_core.errors import DesignError
from auvsim_core.hull.base import FloatArray, Hull
from auvsim_core.hull.parameter import parameter
from auvsim_core.validate import join


@dataclass(frozen=True)
class MyringHull(Hull):
    """Myring profile: elliptic-power nose, cylinder, cubic tail.

    Parameters
    ----------
    length_m : float
        Overall length L, nose tip to tail end (after the offsets) [m].
    diameter_m : float
        Maximum diameter D [m].
    nose_length_m : float
        Nose length a of the virtual (sharp) profile [m].
    tail_length_m : float
        Tail length c of the virtual (sharp) profile [m].
    n : float
        Nose shape exponent [-].
    tail_half_angle_deg : float
        Tail half-angle θ at the virtual tail tip [deg].
    nose_offset_m : float
        Length cut from the virtual nose tip (blunt nose) [m].
    tail_offset_m : float
        Length cut from the virtual tail tip (blunt tail) [m].

    References
    ----------
    Myring, D. F. (1976). A theoretical study of body drag in subcritical axisymmetric flow.
    Aeronautical Quarterly 27(3).

    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering 26(12), Table 4.
    """

    nose_length_m: float = parameter(0.2, "m", "virtual nose length a", gt=0.0, le=1e3)
    tail_length_m: float = parameter(0.5, "m", "virtual tail length c", gt=0.0, le=1e3)
    n: float = parameter(2.0, "-", "nose shape exponent", gt=0.0, le=20.0)
    tail_half_angle_deg: float = parameter(25.0, "deg", "tail half-angle θ", ge=0.0, le=89.0)
    nose_offset_m: float = parameter(0.0, "m", "length cut from the nose tip", ge=0.0, le=1e3)
    tail_offset_m: float = parameter(0.0, "m", "length cut from the tail tip", ge=0.0, le=1e3)
    family: str = field(init=False, default="myring")

    TITLE: ClassVar[str] = "Myring (elliptic-power nose, cylinder, cubic tail)"
    REFERENCE: ClassVar[str] = "Myring (1976); paper Table 4"
    CONSTRAINTS: ClassVar[tuple[str, ...]] = (
        "nose_length_m + tail_length_m <= length_m + nose_offset_m + tail_offset_m",
        "nose_offset_m < nose_length_m, tail_offset_m < tail_length_m",
        "tan(tail_half_angle) <= 1.5 diameter_m / tail_length_m (tail never above D/2)",
    )

    def _check(self, path: str) -> None:
        sub = join(path, self.family)
        a, c = self.nose_length_m, self.tail_length_m
        if self.nose_offset_m >= a:
            raise DesignError(join(sub, "nose_offset_m"), self.nose_offset_m, f"< nose_length_m ({a:g} m)")
        if self.tail_offset_m >= c:
            raise DesignError(join(sub, "tail_offset_m"), self.tail_offset_m, f"< tail_length_m ({c:g} m)")
        room = self.length_m + self.nose_offset_m + self.tail_offset_m - c
        if a > room:
            raise DesignError(
                join(sub, "nose_length_m"),
                a,
                f"<= {room:g} m (length_m + offsets − tail_length_m: the mid-body cannot be negative)",
            )
        if c**3 == 0.0 or not math.isfinite(self.diameter_m / c**3):  # the cubic tail (Table 4) divides by c³
            raise DesignError(join(sub, "tail_length_m"), c, "long enough that its cube is a normal float")
        theta_max = self.max_tail_half_angle_deg(self.diameter_m, c)
        if self.tail_half_angle_deg > theta_max:
            raise DesignError(
                join(sub, "tail_half_angle_deg"),
                self.tail_half_angle_deg,
                f"<= {theta_max:.2f} deg (atan(1.5 D / tail_length); steeper bulges the tail above D/2)",
            )

    @property
    def midbody_length_m(self) -> float:
        """Parallel mid-body length b = L + nose offset + tail offset − a − c [m]."""
        return (
            self.length_m + self.nose_offset_m + self.tail_offset_m - self.nose_length_m - self.tail_length_m
        )

    def _radius(self, x: FloatArray) -> FloatArray:
        a, c, d = self.nose_length_m, self.tail_length_m, self.diameter_m
        xv = x + self.nose_offset_m  # position on the virtual profile
        tail_start = a + self.midbody_length_m
        # Nose, paper Table 4: r = D/2 [1 − ((x − a)/a)²]^(1/n)
        s = np.clip((xv - a) / a, -1.0, 0.0)
        nose = 0.5 * d * np.power(np.clip(1.0 - s * s, 0.0, 1.0), 1.0 / self.n)
        # Tail, paper Table 4: r = D/2 − (3D/(2c²) − tanθ/c) ξ² + (D/c³ − tanθ/c²) ξ³
        xi = np.clip(xv - tail_start, 0.0, c)
        tan_t = math.tan(math.radians(self.tail_half_angle_deg))
        tail = 0.5 * d - (1.5 * d / c**2 - tan_t / c) * xi**2 + (d / c**3 - tan_t / c**2) * xi**3
        return np.where(xv < a, nose, np.where(xv <= tail_start, 0.5 * d, tail))

    def joins_m(self) -> tuple[float, ...]:
        """Where the nose meets the mid-body and the mid-body the tail.

        Returns
        -------
        tuple of float
            (a − nose offset, that + mid-body length), from the nose tip [m].
        """
        x_nose_end = self.nose_length_m - self.nose_offset_m
        return (x_nose_end, x_nose_end + self.midbody_length_m)

    def parameters(self) -> dict[str, float]:
        """The profile's parameters for the geometry report, the derived mid-body length with them.

        Returns
        -------
        dict of str to float
            Name to value, lengths in m, the half-angle in deg, ``n`` [-].
        """
        return {
            "nose_length_m": self.nose_length_m,
            "midbody_length_m": self.midbody_length_m,
            "tail_length_m": self.tail_length_m,
            "n": self.n,
            "tail_half_angle_deg": self.tail_half_angle_deg,
            "nose_offset_m": self.nose_offset_m,
            "tail_offset_m": self.tail_offset_m,
        }

    @staticmethod
    def max_tail_half_angle_deg(diameter_m: float, tail_length_m: float) -> float:
        """Largest tail half-angle for which the cubic tail never rises above D/2.

        The tail slope near its start is −2(3D/(2c²) − tanθ/c)ξ, so tanθ ≤ 3D/(2c).

        Parameters
        ----------
        diameter_m : float
            Maximum diameter D [m].
        tail_length_m : float
            Tail length c of the virtual profile [m].

        Returns
        -------
        float
            atan(1.5 D / c) [deg].
        """
        return math.degrees(math.atan(1.5 * diameter_m / tail_length_m))
