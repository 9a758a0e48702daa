"""Mass properties: mass, weight, buoyancy, centre of gravity and inertia (paper Eq. 30–31)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from auvsim_core.design import Design
from auvsim_core.hull.geometry import Geometry


def rigid_body_matrix(
    mass_kg: float, xg_m: float, zg_m: float, inertia_kg_m2: tuple[float, float, float]
) -> np.ndarray:
    """M_RB (6×6) about the CB with r_g = (x_g, 0, z_g) (Fossen 2011, Eq. 3.44).

    Parameters
    ----------
    mass_kg : float
        Vehicle mass m [kg].
    xg_m, zg_m : float
        Centre of gravity from the CB, x forward, z down [m].
    inertia_kg_m2 : tuple[float, float, float]
        (Ixx, Iyy, Izz), principal moments about the CB axes [kg m²].

    Returns
    -------
    np.ndarray
        M_RB, rows and columns u v w p q r [kg, kg m, kg m²].

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, Eq. 3.44.
    """
    m, xg, zg = mass_kg, xg_m, zg_m
    ixx, iyy, izz = inertia_kg_m2
    return np.array(
        [
            [m, 0.0, 0.0, 0.0, m * zg, 0.0],
            [0.0, m, 0.0, -m * zg, 0.0, m * xg],
            [0.0, 0.0, m, 0.0, -m * xg, 0.0],
            [0.0, -m * zg, 0.0, ixx, 0.0, 0.0],
            [m * zg, 0.0, -m * xg, 0.0, iyy, 0.0],
            [0.0, m * xg, 0.0, 0.0, 0.0, izz],
        ]
    )


@dataclass(frozen=True)
class MassProperties:
    """Rigid-body properties about the body axes at the CB.

    Parameters
    ----------
    mass_kg : float
        Vehicle mass m [kg].
    volume_m3 : float
        Displaced volume ∇ of the hull [m³] (fin volume neglected).
    weight_n : float
        W = m g [N].
    buoyancy_n : float
        B = ρ g ∇ [N].
    xg_m, zg_m : float
        Centre of gravity from the CB, forward and down [m].
    ixx_kg_m2, iyy_kg_m2, izz_kg_m2 : float
        Moments of inertia about the CB axes [kg m²].
    cb_from_nose_m : float
        CB (origin of the body axes) from the nose tip [m].
    mass_given, inertia_given : bool
        False where the value is estimated (m = ρ∇; Eq. 30–31).
    """

    mass_kg: float
    volume_m3: float
    weight_n: float
    buoyancy_n: float
    xg_m: float
    zg_m: float
    ixx_kg_m2: float
    iyy_kg_m2: float
    izz_kg_m2: float
    cb_from_nose_m: float
    mass_given: bool
    inertia_given: bool

    def rigid_body_matrix(self) -> np.ndarray:
        """M_RB (6×6) of these properties (:func:`rigid_body_matrix`).

        Returns
        -------
        np.ndarray
            M_RB about the CB, rows and columns u v w p q r [kg, kg m, kg m²].
        """
        inertia = (self.ixx_kg_m2, self.iyy_kg_m2, self.izz_kg_m2)
        return rigid_body_matrix(self.mass_kg, self.xg_m, self.zg_m, inertia)

    def to_dict(self) -> dict[str, float | bool]:
        """The JSON of the mass properties (``Derivatives.to_dict()["mass_properties"]``).

        Returns
        -------
        dict of str to float or bool
            The fields above by name (units in the names, :data:`UNITS`).
        """
        return {
            "mass_kg": self.mass_kg,
            "volume_m3": self.volume_m3,
            "weight_n": self.weight_n,
            "buoyancy_n": self.buoyancy_n,
            "xg_m": self.xg_m,
            "zg_m": self.zg_m,
            "ixx_kg_m2": self.ixx_kg_m2,
            "iyy_kg_m2": self.iyy_kg_m2,
            "izz_kg_m2": self.izz_kg_m2,
            "cb_from_nose_m": self.cb_from_nose_m,
            "mass_given": self.mass_given,
            "inertia_given": self.inertia_given,
        }


UNITS: dict[str, str] = {
    "mass_kg": "kg",
    "volume_m3": "m^3",
    "weight_n": "N",
    "buoyancy_n": "N",
    "xg_m": "m",
    "zg_m": "m",
    "ixx_kg_m2": "kg m^2",
    "iyy_kg_m2": "kg m^2",
    "izz_kg_m2": "kg m^2",
    "cb_from_nose_m": "m",
}


def mass_properties(design: Design, geometry: Geometry) -> MassProperties:
    """Mass properties of ``design``: given values, else m = ρ∇ (neutral) and the ITTC radii of gyration.

    Eq. 30–31: I_xx = (0.3 D)² m, I_yy = I_zz = (0.25 L)² m.

    Parameters
    ----------
    design : Design
        The design (its ``mass`` and ``fluid``).
    geometry : Geometry
        The bare hull's geometry (∇, L, D, the CB).

    Returns
    -------
    MassProperties
        Mass, weight, buoyancy, CG and inertia about the CB.

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, Eq. 30–31.
    """
    rho, g = design.fluid.density_kg_m3, design.fluid.gravity_m_s2
    volume = geometry.volume_m3
    given_mass = design.mass.mass_kg
    m = rho * volume if given_mass is None else given_mass
    if design.mass.inertia_kg_m2 is None:
        ixx = (0.3 * geometry.diameter_m) ** 2 * m  # Eq. 30–31
        iyy = izz = (0.25 * geometry.length_m) ** 2 * m
    else:
        ixx, iyy, izz = design.mass.inertia_kg_m2
    return MassProperties(
        mass_kg=m,
        volume_m3=volume,
        weight_n=m * g,
        buoyancy_n=rho * g * volume,
        xg_m=design.mass.xg_m,
        zg_m=design.mass.zg_m,
        ixx_kg_m2=ixx,
        iyy_kg_m2=iyy,
        izz_kg_m2=izz,
        cb_from_nose_m=geometry.cb_from_nose_m,
        mass_given=given_mass is not None,
        inertia_given=design.mass.inertia_kg_m2 is not None,
    )
