"""Derived geometry of a hull of revolution: volume, wetted area, centre of buoyancy, coefficients."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from auvsim_core.hull.base import Hull

N_STATIONS = 8001  # cosine-clustered; the frustum sums below converge as 1/N²


UNITS: dict[str, str] = {
    "length_m": "m",
    "diameter_m": "m",
    "volume_m3": "m^3",
    "wetted_area_m2": "m^2",
    "cb_from_nose_m": "m",
    "frontal_area_m2": "m^2",
    "projected_area_m2": "m^2",
    "prismatic_coefficient": "-",
    "block_coefficient": "-",
    "length_to_diameter": "-",
}


@dataclass(frozen=True)
class Geometry:
    """Geometric properties of the bare hull (no fins).

    Parameters
    ----------
    family : str
        The hull's family (``myring``, ``suboff``, …).
    length_m : float
        Overall length L [m].
    diameter_m : float
        Maximum diameter D [m].
    volume_m3 : float
        Displaced volume ∇ [m³].
    wetted_area_m2 : float
        Wetted surface of the hull [m²].
    cb_from_nose_m : float
        Centre of buoyancy (volume centroid) from the nose tip [m].
    frontal_area_m2 : float
        Maximum cross-section π D²/4 [m²].
    projected_area_m2 : float
        Side-view (profile) area ∫ 2r dx [m²].
    prismatic_coefficient : float
        ∇ / (frontal area · L) [-].
    block_coefficient : float
        ∇ / (L · D · D) [-].
    length_to_diameter : float
        L/D [-].
    parameters : dict[str, float]
        The family's parameters (:meth:`Hull.parameters`), the name carrying the unit.
    """

    family: str
    length_m: float
    diameter_m: float
    volume_m3: float
    wetted_area_m2: float
    cb_from_nose_m: float
    frontal_area_m2: float
    projected_area_m2: float
    prismatic_coefficient: float
    block_coefficient: float
    length_to_diameter: float
    parameters: dict[str, float] = field(default_factory=dict)

    def to_dict(self) -> dict[str, object]:
        """The JSON of ``auvsim geometry --format json``.

        Returns
        -------
        dict of str to object
            Every field above by its name (SI units, in the names).
        """
        return {
            "family": self.family,
            "length_m": self.length_m,
            "diameter_m": self.diameter_m,
            "volume_m3": self.volume_m3,
            "wetted_area_m2": self.wetted_area_m2,
            "cb_from_nose_m": self.cb_from_nose_m,
            "frontal_area_m2": self.frontal_area_m2,
            "projected_area_m2": self.projected_area_m2,
            "prismatic_coefficient": self.prismatic_coefficient,
            "block_coefficient": self.block_coefficient,
            "length_to_diameter": self.length_to_diameter,
            "parameters": dict(self.parameters),
        }


def hull_geometry(hull: Hull, n: int = N_STATIONS) -> Geometry:
    """Integrate the hull's profile: frustum sums on cosine-clustered stations.

    Parameters
    ----------
    hull : Hull
        The hull of revolution.
    n : int
        Stations along the length (:meth:`Hull.stations`); the sums converge as 1/n² [-].

    Returns
    -------
    Geometry
        Volume, wetted area, centre of buoyancy, areas and coefficients of the bare hull.
    """
    x = hull.stations(n)
    r = hull.radius(x)
    dx = np.diff(x)
    dr = np.diff(r)
    r_mid2 = (r[:-1] ** 2 + r[:-1] * r[1:] + r[1:] ** 2) / 3.0  # exact mean r² of a frustum
    vol_seg = math.pi * r_mid2 * dx
    volume = float(np.sum(vol_seg))
    # Frustum lateral area π (r₁ + r₂) √(Δx² + Δr²): exact for the polyline, finite at blunt ends.
    area = float(np.sum(math.pi * (r[:-1] + r[1:]) * np.hypot(dx, dr)))
    x_mid = 0.5 * (x[:-1] + x[1:])
    cb = float(np.sum(vol_seg * x_mid) / volume)
    projected = float(np.sum((r[:-1] + r[1:]) * dx))
    length, diameter = hull.length_m, hull.diameter_m
    frontal = math.pi * diameter**2 / 4.0
    return Geometry(
        family=hull.family,
        length_m=length,
        diameter_m=diameter,
        volume_m3=volume,
        wetted_area_m2=area,
        cb_from_nose_m=cb,
        frontal_area_m2=frontal,
        projected_area_m2=projected,
        prismatic_coefficient=volume / (frontal * length),
        block_coefficient=volume / (length * diameter**2),
        length_to_diameter=length / diameter,
        parameters=hull.parameters(),
    )


def profile_points(hull: Hull, n: int = 201) -> dict[str, list[float]]:
    """Points (x, r) of the profile for drawing: cosine-clustered, ends included.

    Parameters
    ----------
    hull : Hull
        The hull of revolution.
    n : int
        Number of points [-].

    Returns
    -------
    dict of str to list of float
        ``x_m`` from the nose tip [m] and ``r_m`` the radius there [m].
    """
    x = hull.stations(n)
    return {"x_m": [float(v) for v in x], "r_m": [float(v) for v in hull.radius(x)]}
