"""A hull's geometry as a plain-text table (its JSON is ``Geometry.to_dict()``)."""

from __future__ import annotations

from auvsim_core.hull.geometry import UNITS, Geometry


def geometry_to_text(geometry: Geometry) -> str:
    """A two-column table, one property a line with its unit.

    Parameters
    ----------
    geometry : Geometry
        The hull's properties (``hull.geometry.hull_geometry``).

    Returns
    -------
    str
        The table, the family's parameters after the properties, ending in a newline.
    """
    lines = [f"# geometry of a {geometry.family} hull", f"# {'property':<24} {'value':>14}  unit"]
    for key, unit in UNITS.items():
        lines.append(f"{key:<26} {getattr(geometry, key):>14.6g}  {unit}")
    for key, value in geometry.parameters.items():
        lines.append(f"{key:<26} {value:>14.6g}  (family parameter)")
    return "\n".join(lines) + "\n"
