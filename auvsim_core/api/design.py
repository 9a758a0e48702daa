"""The facade's design stage: a design document validated, its hull's geometry, the catalogs."""

from __future__ import annotations

from typing import Any

from auvsim_core.design import Design, parse_design
from auvsim_core.hull import FAMILIES, hull_geometry
from auvsim_core.hull.geometry import UNITS, Geometry, profile_points


def load_design(doc: Any) -> Design:
    """Validate a design document.

    Parameters
    ----------
    doc : dict
        The design document (JSON), e.g. a shipped one from ``library.load("designs", name)``.

    Returns
    -------
    Design
        The validated design, every default filled in.

    Raises
    ------
    DesignError
        A field is missing or out of range (the error names it, its value and the allowed range).

    Examples
    --------
    >>> from auvsim_core import library
    >>> design = load_design(library.load("designs", "fig5-myring"))
    >>> design.name, design.hull.length_m
    ('fig5-myring', 1.6)
    """
    return parse_design(doc)


def geometry(design: Design) -> Geometry:
    """The hull's geometry (volume, areas, CB, coefficients) as its value object.

    Parameters
    ----------
    design : Design
        A validated design (:func:`load_design`).

    Returns
    -------
    Geometry
        Length, diameter, volume, wetted area, centre of buoyancy, form coefficients.

    Examples
    --------
    >>> from auvsim_core import library
    >>> g = geometry(load_design(library.load("designs", "fig5-myring")))
    >>> print(f"{g.volume_m3:.4f} m3, L/D {g.length_to_diameter:.2f}")
    0.0360 m3, L/D 8.51
    """
    return hull_geometry(design.hull)


def geometry_report(design: Design, n_profile_points: int = 201) -> dict[str, Any]:
    """Hull geometry as JSON, with the profile points (x, r) for drawing.

    Parameters
    ----------
    design : Design
        A validated design.
    n_profile_points : int
        How many points of the profile, nose to tail.

    Returns
    -------
    dict
        ``Geometry.to_dict()``, ``units`` (each of its numbers' unit, ``m^3``, ``-``:
        :data:`~auvsim_core.hull.geometry.UNITS`) and ``profile`` (the points x, r [m]).
    """
    report = hull_geometry(design.hull).to_dict()
    report["units"] = dict(UNITS)
    report["profile"] = profile_points(design.hull, n_profile_points)
    return report


def hull_families() -> list[dict[str, object]]:
    """The hull-family catalog: each family with its parameters, units, defaults and ranges.

    Returns
    -------
    list of dict
        One document per family (``myring``, ``suboff``, …).
    """
    return [family.to_dict() for family in FAMILIES.values()]


def fin_sections() -> list[dict[str, object]]:
    """The fin-section catalog (thickness ratio, lift model, stall angle).

    Returns
    -------
    list of dict
        One document per section, with the lift models.
    """
    from auvsim_core.fins.sections import catalog

    return catalog()
