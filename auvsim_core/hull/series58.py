"""Series 58 (Gertler 1950, DTMB report 806): (r/D)² as a sixth-degree polynomial in x = X/L.

The paper prints R(x) as the polynomial itself; it is (r/D)² that is (Gertler 1950; docs/errata.md).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from auvsim_core.errors import DesignError
from auvsim_core.hull.base import FloatArray, Hull
from auvsim_core.hull.parameter import parameter
from auvsim_core.validate import join

_POWERS = np.arange(1, 7)


def series58_coefficients(m: float, r0: float, r1: float, cp: float) -> FloatArray:
    """a1…a6 of (r/D)² = Σ a_k x^k from Gertler's six conditions (Gertler 1950; docs/errata.md).

    Parameters
    ----------
    m : float
        Position of maximum section, as a fraction of L [-].
    r0 : float
        Nose radius of curvature parameter, a1 = 2 r0 [-].
    r1 : float
        Tail radius of curvature parameter, slope −2 r1 at x = 1 [-].
    cp : float
        Prismatic coefficient, ∫₀¹ (r/D)² dx = Cp/4 [-].

    Returns
    -------
    FloatArray
        (a1, …, a6) [-].

    References
    ----------
    Gertler, M. (1950). Resistance experiments on a systematic series of streamlined bodies of
    revolution, for application to the design of high-speed submarines. DTMB report 806.
    """
    k = _POWERS.astype(float)
    rows = [
        np.eye(6)[0],  # a1 = 2 r0
        np.ones(6),  # f(1) = 0
        m**k,  # f(m) = 1/4
        k * m ** (k - 1),  # f'(m) = 0
        k,  # f'(1) = −2 r1
        1.0 / (k + 1.0),  # ∫ f = Cp/4
    ]
    rhs = np.array([2.0 * r0, 0.0, 0.25, 0.0, -2.0 * r1, cp / 4.0])
    return np.asarray(np.linalg.solve(np.array(rows), rhs), dtype=float)


def series58_square_radius(coefficients: FloatArray, x: FloatArray) -> FloatArray:
    """(r/D)² = Σ a_k x^k at x = X/L.

    Parameters
    ----------
    coefficients : FloatArray
        (a1, …, a6) of :func:`series58_coefficients` [-].
    x : FloatArray
        Axial positions as fractions of the length, X/L [-].

    Returns
    -------
    FloatArray
        (r/D)² at each x [-].
    """
    x = np.asarray(x, dtype=float)
    return np.asarray(np.polynomial.polynomial.polyval(x, np.concatenate(([0.0], coefficients))))


def series58_cp_range(m: float, r0: float, r1: float, n: int = 4001) -> tuple[float, float]:
    """The interval of Cp for which 0 <= (r/D)² <= 1/4 on [0, 1] (empty if lo > hi).

    (r/D)² is linear in Cp, f = f₀ + Cp·g, so each station bounds Cp on one side.

    Parameters
    ----------
    m : float
        Position of maximum section, as a fraction of L [-].
    r0 : float
        Nose radius parameter [-].
    r1 : float
        Tail radius parameter [-].
    n : int
        Stations on [0, 1] at which the bounds are taken [-].

    Returns
    -------
    tuple of float
        (lo, hi) of Cp [-]; lo > hi when no Cp gives a valid profile.
    """
    x = np.linspace(0.0, 1.0, n)[1:-1]
    f0 = series58_square_radius(series58_coefficients(m, r0, r1, 0.0), x)
    g = series58_square_radius(series58_coefficients(m, r0, r1, 1.0), x) - f0
    lo, hi = -np.inf, np.inf
    eps = 1e-9  # at x = m, f = 1/4 for every Cp: a tolerance keeps 0/0 out of the bounds
    for bound in (0.0, 0.25):  # f >= 0 and f <= 1/4
        with np.errstate(divide="ignore", invalid="ignore"):
            c = (bound + (eps if bound else -eps) - f0) / g
        want_above = (g > 0) if bound == 0.0 else (g < 0)
        small = np.abs(g) > 1e-14
        if np.any(want_above & small):
            lo = max(lo, float(np.max(c[want_above & small])))
        if np.any(~want_above & small):
            hi = min(hi, float(np.min(c[~want_above & small])))
    return lo, hi


@dataclass(frozen=True)
class Series58Hull(Hull):
    """Series 58 body of revolution.

    Parameters
    ----------
    length_m : float
        Overall length L [m].
    diameter_m : float
        Maximum diameter D [m].
    m, r0, r1, cp : float
        Gertler's parameters (see :func:`series58_coefficients`) [-].
    """

    m: float = parameter(
        0.4,
        "-",
        "position of maximum section, fraction of L",
        gt=0.0,
        le=1.0,
    )
    r0: float = parameter(0.5, "-", "nose radius parameter", ge=0.0, le=10.0)
    r1: float = parameter(0.1, "-", "tail radius parameter", ge=0.0, le=10.0)
    cp: float = parameter(0.65, "-", "prismatic coefficient", gt=0.0, le=1.0)
    family: str = field(init=False, default="series58")

    TITLE: ClassVar[str] = "Series 58 body of revolution"
    REFERENCE: ClassVar[str] = "Gertler (1950), DTMB report 806"
    CONSTRAINTS: ClassVar[tuple[str, ...]] = (
        "0 <= (r/D)² <= 1/4 over the length: cp within the range that m, r0, r1 allow",
    )

    def _check(self, path: str) -> None:
        m, r0, r1, cp = self.m, self.r0, self.r1, self.cp
        lo, hi = series58_cp_range(m, r0, r1)
        if not lo <= cp <= hi:
            allowed = (
                f"within [{lo:.4f}, {hi:.4f}] for m={m:g}, r0={r0:g}, r1={r1:g} (else (r/D)² leaves [0, 1/4])"
                if lo <= hi
                else f"none: no cp gives a valid profile for m={m:g}, r0={r0:g}, r1={r1:g}"
            )
            raise DesignError(join(path, "series58.cp"), cp, allowed)

    @property
    def coefficients(self) -> FloatArray:
        """(a1, …, a6) of this body's (r/D)² [-] (:func:`series58_coefficients`)."""
        return series58_coefficients(self.m, self.r0, self.r1, self.cp)

    def _radius(self, x: FloatArray) -> FloatArray:
        f = series58_square_radius(self.coefficients, x / self.length_m)
        return self.diameter_m * np.sqrt(np.clip(f, 0.0, None))

    def parameters(self) -> dict[str, float]:
        """Gertler's parameters and the polynomial's coefficients, for the geometry report.

        Returns
        -------
        dict of str to float
            ``m``, ``r0``, ``r1``, ``cp`` and ``a1`` … ``a6`` [-].
        """
        out = {"m": self.m, "r0": self.r0, "r1": self.r1, "cp": self.cp}
        out.update({f"a{i}": float(a) for i, a in enumerate(self.coefficients, start=1)})
        return out
