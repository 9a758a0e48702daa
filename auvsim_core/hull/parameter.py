"""A hull family's parameter, declared once on the family's dataclass field.

The declaration (a :class:`~auvsim_core.validate.Field`, as a design section's fields and a
maneuver's settings are declared) is the one source of the parameter's default, unit, range and
meaning: the design document is read by it (:meth:`Hull.from_document`), the design's JSON Schema is
made from it and the catalog serves it (``hull/catalog.py``).
"""

from __future__ import annotations

from typing import Any

from auvsim_core.validate import Field, declare


def parameter(
    default: float,
    unit: str,
    label: str,
    *,
    gt: float | None = None,
    ge: float | None = None,
    le: float | None = None,
) -> Any:
    """A dataclass field that is a family parameter: a number within its bounds.

    Parameters
    ----------
    default : float
        The value when the document leaves it out [unit].
    unit : str
        Its unit (``m``, ``deg``, ``-``).
    label : str
        What it is, in a few words.
    gt, ge, le : float or None
        Its bounds [unit] (as :class:`~auvsim_core.validate.Field`).

    Returns
    -------
    dataclasses.Field
        ``field(default=default)`` carrying the declaration.
    """
    return declare(Field("", "number", unit, label, default, gt=gt, ge=ge, le=le), default)
