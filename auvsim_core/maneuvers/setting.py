"""A maneuver's setting, declared once on the maneuver's dataclass field.

The declaration is a :class:`~auvsim_core.validate.Field` (as a design section's fields and a hull
family's parameters are declared): the one source of the setting's default, unit, range, label and
kind. The scenario document's ``maneuver`` object is read by it (:meth:`Field.read`, through
:meth:`Maneuver.from_document`), written by it (:meth:`Field.write`), and the catalog serves it
(``maneuvers/catalog.py``: ``GET /catalog/maneuvers``, the GUI's form, the JSON Schema).

What is a maneuver's own here: the dataclass field's default is in the maneuver's own form (a
table: a tuple of row tuples), the declaration's as the document writes it; and an angle's fixed
range is the widest any design allows (± :data:`~auvsim_core.design.MAX_DEFLECTION_DEG`), the
design's own ``fins.max_deflection_deg`` bounding it when it is read.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from auvsim_core.design import MAX_DEFLECTION_DEG
from auvsim_core.validate import REQUIRED, Field, declare

MAX_TIME_S = 1e6
"""The latest time a maneuver may name [s] (an execute time, a row of a timed table)."""


def setting(
    kind: str,
    default: Any,
    label: str,
    unit: str = "-",
    *,
    required: bool = False,
    default_rule: str = "",
    gt: float | None = None,
    ge: float | None = None,
    le: float | None = None,
    choices: tuple[str, ...] = (),
    columns: tuple[Field, ...] = (),
    max_rows: int = 0,
    example: Any = None,
) -> Any:
    """A dataclass field that is a maneuver setting (its declaration as the catalog serves it).

    Parameters
    ----------
    kind : str
        ``angle``, ``number``, ``integer``, ``flag``, ``choice`` or ``table`` (:class:`Field`).
    default : Any
        The field's default, in the maneuver's own form (a table: a tuple of row tuples, the
        columns in order); for a required setting, the value the class is built with when none
        is given (never read from a document).
    label : str
        What it is, in a few words (the GUI's label).
    unit : str
        Its unit (``deg``, ``s``, ``m``; ``-`` for none).
    required : bool
        The document must give it.
    default_rule : str
        When the default depends on the design or another setting: the rule, in words (the
        maneuver's ``_default`` applies it).
    gt, ge, le, choices, columns, max_rows, example
        As :class:`Field`.

    Returns
    -------
    dataclasses.Field
        ``field(default=default)`` carrying the declaration.
    """
    spec = _angle_range(
        Field("", kind, unit, label, gt=gt, ge=ge, le=le, choices=choices, default_rule=default_rule,
              columns=columns, max_rows=max_rows, example=example)
    )  # fmt: skip
    shown = REQUIRED if required else None if default_rule else spec.write(default)
    return declare(replace(spec, default=shown), default)


def column(
    name: str,
    kind: str,
    label: str,
    unit: str,
    *,
    default: Any = REQUIRED,
    ge: float | None = None,
    le: float | None = None,
) -> Field:
    """One column of a table setting (a key of each row object).

    Parameters
    ----------
    name : str
        The key in each row.
    kind : str
        ``angle`` or ``number``.
    label : str
        What it is, in a few words.
    unit : str
        Its unit.
    default : Any
        The value when a row leaves it out; :data:`REQUIRED`: each row must give it.
    ge, le : float or None
        The allowed range [unit].

    Returns
    -------
    Field
        The column.
    """
    return _angle_range(Field(name, kind, unit, label, default, ge=ge, le=le))


def _angle_range(spec: Field) -> Field:
    """An angle's declaration with the widest range any design allows (± MAX_DEFLECTION_DEG) where
    it gives none; any other as it is."""
    if spec.kind != "angle":
        return spec
    low = -MAX_DEFLECTION_DEG if spec.gt is None and spec.ge is None else spec.ge
    return replace(spec, ge=low, le=MAX_DEFLECTION_DEG if spec.le is None else spec.le)


TIME_COLUMN = column("t_s", "number", "Time", "s", ge=0.0, le=MAX_TIME_S)
"""A timed table's first column: when the row's values begin [s], never decreasing."""
