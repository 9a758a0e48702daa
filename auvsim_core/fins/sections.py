"""Fin sections: thickness ratio and stall angle of the profiles a design may choose.

Abbott & von Doenhoff (1959), Theory of Wing Sections.

The lift model itself (lift slope, cubic term, hold past stall) lives in ``hydro/lift.py``; a
section only brings what depends on the profile: its thickness ratio t/c (paper Eq. 27) and the
angle past which its lift stops growing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from auvsim_core.errors import DesignError


@dataclass(frozen=True)
class Section:
    """One fin section profile.

    Parameters
    ----------
    name : str
        NACA0009, NACA0012, NACA0015 or ELLIPSE.
    thickness_ratio : float
        Maximum thickness over chord t/c [-].
    stall_angle_deg : float
        Angle of attack past which the lift no longer grows [deg].
    source : str
        Where the numbers come from.
    """

    name: str
    thickness_ratio: float
    stall_angle_deg: float
    source: str

    @property
    def stall_angle_rad(self) -> float:
        """Stall angle [rad]."""
        return math.radians(self.stall_angle_deg)

    def to_dict(self) -> dict[str, float | str]:
        """The JSON of the section.

        Returns
        -------
        dict of str to float or str
            The fields above by name.
        """
        return {
            "name": self.name,
            "thickness_ratio": self.thickness_ratio,
            "stall_angle_deg": self.stall_angle_deg,
            "source": self.source,
        }


_ABBOTT = (
    "Abbott & von Doenhoff (1959), Theory of Wing Sections, appendix IV (smooth, Re ≈ 3e6): angle of c_l,max"
)

SECTIONS: dict[str, Section] = {
    s.name: s
    for s in (
        # t/c is the profile's name (NACA four-digit symmetric: 00tt); stall angles rounded down.
        Section("NACA0009", 0.09, 13.0, _ABBOTT),
        Section("NACA0012", 0.12, 16.0, _ABBOTT),
        Section("NACA0015", 0.15, 16.0, _ABBOTT),
        # An elliptic section has a round trailing edge: the flow separates early. t/c = 0.12 and a
        # 10° stall are this project's assumption (no published section data are used).
        Section(
            "ELLIPSE", 0.12, 10.0, "assumed: elliptic section t/c = 0.12, stall at 10° (round trailing edge)"
        ),
    )
}


def fin_section(name: str) -> Section:
    """The :class:`Section` called ``name``.

    Parameters
    ----------
    name : str
        One of :data:`SECTIONS` (``fins.section`` of the design).

    Returns
    -------
    Section
        Its thickness ratio, stall angle and source.

    Raises
    ------
    DesignError
        An unknown name (``fins.section``).
    """
    try:
        return SECTIONS[name]
    except KeyError:
        raise DesignError("fins.section", name, f"one of {', '.join(SECTIONS)}") from None


LIFT_MODELS = {
    "seed": "paper Eq. 27: C_L = 2π AR [1 − 3 (t/c)²] / (2.6 + cos Ω √(2 + AR²/cos² Ω)) δ + 2.1 δ³, "
    "held flat past the stall angle",
    "prestero": "Hoerner: C_Lα = [1/(2π a) + 1/(π AR_e)]⁻¹, AR_e = 2 AR, a = 0.9, linear, "
    "held flat past stall",
}


def catalog() -> list[dict[str, object]]:
    """Every section with its thickness ratio, stall angle, source and the lift model of each method.

    Returns
    -------
    list of dict
        One per section (``GET /catalog/fin-sections``): :meth:`Section.to_dict` and
        ``lift_models``, the lift model of each method in words.
    """
    return [{**section.to_dict(), "lift_models": dict(LIFT_MODELS)} for section in SECTIONS.values()]
