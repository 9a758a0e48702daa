"""What each hull family takes, as the design document reads it and the catalog serves it.

The families' own classes declare it (``hull/base.py``): this registry names them and builds each
catalog entry from the class.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

from auvsim_core.hull.base import DIMENSIONS, Hull
from auvsim_core.hull.drdc import DrdcHull
from auvsim_core.hull.myring import MyringHull
from auvsim_core.hull.offsets import OffsetsHull
from auvsim_core.hull.series58 import Series58Hull
from auvsim_core.hull.suboff import SuboffHull
from auvsim_core.validate import Field, declared, object_schema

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
    parameters : tuple of Field
        What the family's sub-object may give, with defaults and ranges.
    constraints : tuple of str
        The rules between the values, in words.
    table_min_points : int or None
        The fewest points of its table of offsets (``hull.offsets``); None when it has none.
    table : Field or None
        Its own table (``hull.<table.name>``, kind ``table``: its columns with their units), which
        the document writes as one list per column (``layout`` ``columns`` in the catalog); None
        when it has none.
    """

    name: str
    title: str
    reference: str
    parameters: tuple[Field, ...]
    constraints: tuple[str, ...]
    table_min_points: int | None
    table: Field | None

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
            declared(hull_type),
            hull_type.CONSTRAINTS,
            hull_type.TABLE_MIN_POINTS,
            hull_type.TABLE,
        )

    def to_dict(self) -> dict[str, object]:
        """The JSON of ``GET /catalog/hull-families`` for this family.

        Returns
        -------
        dict of str to object
            The fields above, the parameters and the table as objects (:meth:`Field.to_dict`), the
            table's ``layout`` ``columns`` (one list per column).
        """
        table = None if self.table is None else self.table.to_dict() | {"layout": "columns"}
        return {f.name: getattr(self, f.name) for f in fields(self)} | {
            "parameters": [p.to_dict() for p in self.parameters],
            "table": table,
        }


FAMILIES: dict[str, Family] = {name: Family.of(cls) for name, cls in HULL_TYPES.items()}
"""The catalog: every design family's entry by name."""


def hull_schema() -> dict[str, Any]:
    """The JSON Schema of the design's ``hull`` object, from the families' declarations.

    Returns
    -------
    dict
        A closed object: ``family`` (one of the catalog's), ``length_m`` and ``diameter_m``
        (:data:`~auvsim_core.hull.base.DIMENSIONS`), each family's own parameters as a closed
        sub-object named for it, and each family's own table (``offsets``: one list per column, of the
        reader's fewest points).
    """
    own = {
        f.name: object_schema(f.parameters, f"{f.title}; {'; '.join(f.constraints)}")
        for f in FAMILIES.values()
        if f.parameters
    }
    tables = {
        f.table.name: _columns_schema(f.table, f.table_min_points or 1)
        for f in FAMILIES.values()
        if f.table is not None
    }
    return {
        "type": "object",
        "required": ["family"],
        "properties": {
            "family": {"type": "string", "enum": list(FAMILIES)},
            **{d.name: d.schema() for d in DIMENSIONS},
            **own,
            **tables,
        },
        "additionalProperties": False,
        "description": "the hull family and its parameters (GET /catalog/hull-families)",
    }  # fmt: skip


def _columns_schema(table: Field, fewest: int) -> dict[str, Any]:
    """The JSON Schema of a family's table as the document writes it: one list per column.

    Parameters
    ----------
    table : Field
        The table (kind ``table``), its columns' declarations.
    fewest : int
        The fewest rows the reader takes.

    Returns
    -------
    dict
        A closed object of one array per column, each item the column's schema.
    """
    columns = {
        c.name: {"type": "array", "items": c.schema(), "minItems": fewest, "maxItems": table.max_rows}
        for c in table.columns
    }
    return {
        "type": "object",
        "properties": columns,
        "required": list(columns),
        "additionalProperties": False,
        "description": f"{table.label}: {table.rule}",
    }
