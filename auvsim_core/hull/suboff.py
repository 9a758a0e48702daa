"""DARPA SUBOFF bare hull (Groves, Huang & Chang 1989, DTRC/SHD-1298-01), scaled to L and D.

The published equations are in feet at model scale (L = 14.291667 ft = 4.356 m,
R_max = 0.8333333 ft); the paper's printed nose equation is garbled: this is the published one
(docs/errata.md).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from auvsim_core.hull.base import FloatArray, Hull

FT = 0.3048
L_MODEL_FT = 14.291667
R_MAX_FT = 0.8333333
X_FORE_END_FT = 3.333333
X_AFT_START_FT = 10.645833
X_CAP_START_FT = 13.979167
L_MODEL_M = L_MODEL_FT * FT  # 4.356 m
D_MODEL_M = 2.0 * R_MAX_FT * FT  # 0.508 m


def suboff_radius_ft(x: FloatArray) -> FloatArray:
    """Model-scale SUBOFF radius: forebody, parallel middle body, afterbody and cap.

    Parameters
    ----------
    x : FloatArray
        Axial positions from the nose at model scale [ft].

    Returns
    -------
    FloatArray
        Radius at model scale [ft] (Groves et al. 1989, Eq. 1–4).

    References
    ----------
    Groves, N. C., Huang, T. T., Chang, M. S. (1989). Geometric characteristics of DARPA SUBOFF
    models. DTRC/SHD-1298-01.
    """
    rh, k0, k1 = 0.1175, 10.0, 44.6244
    # Forebody, 0 <= x <= 3.333333 ft
    a = 0.3 * x - 1.0
    fore_arg = 1.126395101 * x * a**4 + 0.442874707 * x**2 * a**3 + 1.0 - a**4 * (1.2 * x + 1.0)
    fore = R_MAX_FT * np.power(np.clip(fore_arg, 0.0, None), 1.0 / 2.1)
    # Afterbody, 10.645833 <= x <= 13.979167 ft
    xi = (X_CAP_START_FT - x) / 3.333333
    aft_arg = (
        rh**2
        + rh * k0 * xi**2
        + (20 - 20 * rh**2 - 4 * rh * k0 - k1 / 3) * xi**3
        + (-45 + 45 * rh**2 + 6 * rh * k0 + k1) * xi**4
        + (36 - 36 * rh**2 - 4 * rh * k0 - k1) * xi**5
        + (-10 + 10 * rh**2 + rh * k0 + k1 / 3) * xi**6
    )
    aft = R_MAX_FT * np.sqrt(np.clip(aft_arg, 0.0, None))
    # Cap, 13.979167 <= x <= 14.291667 ft
    cap = rh * R_MAX_FT * np.sqrt(np.clip(1.0 - (3.2 * x - 44.733333) ** 2, 0.0, None))
    return np.where(
        x <= X_FORE_END_FT,
        fore,
        np.where(x <= X_AFT_START_FT, R_MAX_FT, np.where(x <= X_CAP_START_FT, aft, cap)),
    )


@dataclass(frozen=True)
class SuboffHull(Hull):
    """The SUBOFF bare hull scaled axially to ``length_m`` and radially to ``diameter_m``.

    Parameters
    ----------
    length_m : float
        Overall length L [m]; the model's is 4.356 m.
    diameter_m : float
        Maximum diameter D [m]; the model's is 0.508 m.
    """

    family: str = field(init=False, default="suboff")

    TITLE: ClassVar[str] = "DARPA SUBOFF bare hull, scaled"
    REFERENCE: ClassVar[str] = "Groves, Huang & Chang (1989), DTRC/SHD-1298-01"
    CONSTRAINTS: ClassVar[tuple[str, ...]] = (
        "length_m / diameter_m is free: the model (8.575) is scaled axially and radially",
    )

    @property
    def _sx(self) -> float:
        return L_MODEL_FT / self.length_m  # ft of model per m of this hull

    def _radius(self, x: FloatArray) -> FloatArray:
        r_ft = suboff_radius_ft(x * self._sx)
        return r_ft * (self.diameter_m / (2.0 * R_MAX_FT))

    def joins_m(self) -> tuple[float, ...]:
        """The ends of the forebody and of the parallel middle body and the start of the cap.

        Returns
        -------
        tuple of float
            Three positions from the nose tip [m], the model's scaled to ``length_m``.
        """
        return tuple(x / self._sx for x in (X_FORE_END_FT, X_AFT_START_FT, X_CAP_START_FT))

    def parameters(self) -> dict[str, float]:
        """The scale factors of this hull against the model.

        Returns
        -------
        dict of str to float
            ``scale_axial`` L / 4.356 m and ``scale_radial`` D / 0.508 m [-].
        """
        return {
            "scale_axial": self.length_m / L_MODEL_M,
            "scale_radial": self.diameter_m / D_MODEL_M,
        }
