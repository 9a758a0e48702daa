"""What each hull family takes, as the design document reads it and the catalog serves it.

The families' own classes declare it (``hull/base.py``): this registry names them and builds each
catalog entry from the class.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from auvsim_core.hull.base import Hull
from auvsim_core.hull.drdc import DrdcHull
from auvsim_core.hull.myring import MyringHull
from auvsim_core.hull.offsets import OffsetsHull
from auvsim_core.hull.parameter import Parameter, family_parameters
from auvsim_core.hull.series58 import Series58Hull
from auvsim_core.hull.suboff import SuboffHull

HULL_TYPES: dict[str, type[Hull]] = {
    cls.family: cls for cls in (MyringHull, SuboffHull, DrdcHull, Series58Hull, OffsetsHull)
}
"""Each design family's class by its ``hull.family`` name, in the catalog's order."""


@dataclass(frozen=True)
class Family:
    """One hull family as the catalog serves it.

    Parameters
    ----------
    name : str
        ``hull.family`` in the design document.
    title : str
        The family in a few words.
    reference : str
        Where the profile is published.
    parameters : tuple of Parameter
        What the family's sub-object may give, with defaults and ranges.
    constraints : tuple of str
        The rules between the values, in words.
    table_min_points : int or None
        The fewest points of its table of offsets (``hull.offsets``); None when it has none.
    """

    name: str
    title: str
    reference: str
    parameters: tuple[Parameter, ...]
    constraints: tuple[str, ...]
    table_min_points: int | None

    @classmethod
    def of(cls, hull_type: type[Hull]) -> Family:
        """The catalog entry that a family's class declares.

        Parameters
        ----------
        hull_type : type of Hull
            The family's class.

        Returns
        -------
        Family
            Its name, title, reference, parameters and constraints.
        """
        return cls(
            hull_type.family,
            hull_type.TITLE,
            hull_type.REFERENCE,
            family_parameters(hull_type),
            hull_type.CONSTRAINTS,
            hull_type.TABLE_MIN_POINTS,
        )

    def to_dict(self) -> dict[str, object]:
        """The JSON of ``GET /catalog/hull-families`` for this family.

        Returns
        -------
        dict of str to object
            The fields above, the parameters as objects.
        """
        return asdict(self)


FAMILIES: dict[str, Family] = {name: Family.of(cls) for name, cls in HULL_TYPES.items()}
"""The catalog: every design family's entry by name."""
