"""A maneuver's setting, declared once on the maneuver's dataclass field.

The declaration is the one source of the setting's default, unit, range, label and kind: the
scenario document's ``maneuver`` object is read by it (:func:`read_setting`, through
:meth:`Maneuver._read`), written by it (:func:`write_setting`), and the catalog serves it
(``maneuvers/catalog.py``: ``GET /catalog/maneuvers``, the GUI's form, the JSON Schema), as a
hull family's parameters are declared (``hull/parameter.py``).

Kinds: ``angle`` (a fin angle, within the design's ± ``fins.max_deflection_deg``), ``number``,
``integer``, ``flag`` (true or false), ``choice`` (one of ``choices``) and ``table`` (a list of
objects, one per row, whose ``columns`` are settings themselves, ``t_s`` first and never
decreasing).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields, replace
from typing import TYPE_CHECKING, Any

from auvsim_core.errors import DesignError
from auvsim_core.validate import choice, integer, join, known_keys, number

if TYPE_CHECKING:
    from auvsim_core.design import Design

METADATA_KEY = "maneuver_setting"
KINDS = ("angle", "number", "integer", "flag", "choice", "table")
MAX_TIME_S = 1e6
"""The latest time a maneuver may name [s] (an execute time, a row of a timed table)."""


@dataclass(frozen=True)
class Setting:
    """One setting of a maneuver's document: ``name`` [``unit``], its kind, default and range.

    Parameters
    ----------
    name : str
        The key in the ``maneuver`` object (the dataclass field's name).
    kind : str
        ``angle``, ``number``, ``integer``, ``flag``, ``choice`` or ``table`` (module doc).
    label : str
        What it is, in a few words (the GUI's label).
    unit : str
        Its unit (``deg``, ``s``, ``m``; ``-`` for none).
    default : Any
        The value when the document leaves it out [unit] (a table: a list of row objects); None
        when ``required`` or when ``default_rule`` sets it.
    required : bool
        The document must give it.
    default_rule : str
        When the default depends on the design or another setting: the rule, in words.
    minimum : float or None
        Smallest allowed value [unit] (an angle's range is also the design's max deflection).
    maximum : float or None
        Largest allowed value [unit].
    exclusive_minimum : bool
        True when ``minimum`` itself is not allowed.
    choices : tuple of str
        A choice's allowed values.
    columns : tuple of Setting
        A table's columns, ``t_s`` first.
    max_rows : int
        A table's largest number of rows.
    example : Any
        A valid value of a required setting, for a form to start from (None otherwise).
    """

    name: str
    kind: str
    label: str
    unit: str
    default: Any
    required: bool = False
    default_rule: str = ""
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False
    choices: tuple[str, ...] = ()
    columns: tuple[Setting, ...] = ()
    max_rows: int = 0
    example: Any = None

    def to_dict(self) -> dict[str, Any]:
        """The setting as ``GET /catalog/maneuvers`` serves it.

        Returns
        -------
        dict of str to object
            The fields above as JSON has them (lists; the columns as objects).
        """
        return asdict(self) | {"choices": list(self.choices), "columns": [c.to_dict() for c in self.columns]}


def setting(
    kind: str,
    default: Any,
    label: str,
    unit: str = "-",
    *,
    required: bool = False,
    default_rule: str = "",
    minimum: float | None = None,
    maximum: float | None = None,
    exclusive_minimum: bool = False,
    choices: tuple[str, ...] = (),
    columns: tuple[Setting, ...] = (),
    max_rows: int = 0,
    example: Any = None,
) -> Any:
    """A dataclass field that is a maneuver setting (its declaration as the catalog serves it).

    Parameters
    ----------
    kind : str
        ``angle``, ``number``, ``integer``, ``flag``, ``choice`` or ``table``.
    default : Any
        The field's default, in the maneuver's own form (a table: a tuple of row tuples, the
        columns in order); for a required setting, the value the class is built with when none
        is given (never read from a document).
    label, unit, required, default_rule, minimum, maximum, exclusive_minimum, choices, columns, \
max_rows, example
        As :class:`Setting`.

    Returns
    -------
    dataclasses.Field
        ``field(default=default)`` carrying the declaration in its metadata.
    """
    if kind not in KINDS:
        raise ValueError(f"a setting's kind is one of {', '.join(KINDS)}, not {kind!r}")
    shown = None if required or default_rule else _document_value(kind, default, columns)
    spec = Setting(
        "", kind, label, unit, shown, required, default_rule, minimum, maximum, exclusive_minimum,
        choices, columns, max_rows, example,
    )  # fmt: skip
    return field(default=default, metadata={METADATA_KEY: spec})


def column(
    name: str,
    kind: str,
    label: str,
    unit: str,
    *,
    default: Any = None,
    minimum: float | None = None,
    maximum: float | None = None,
) -> Setting:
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
        The value when a row leaves it out; None: each row must give it.
    minimum, maximum : float or None
        The allowed range [unit].

    Returns
    -------
    Setting
        The column.
    """
    return Setting(
        name, kind, label, unit, default, required=default is None, minimum=minimum, maximum=maximum
    )


TIME_COLUMN = column("t_s", "number", "Time", "s", minimum=0.0, maximum=MAX_TIME_S)
"""A timed table's first column: when the row's values begin [s], never decreasing."""


def settings_of(maneuver_type: type) -> tuple[Setting, ...]:
    """The settings that ``maneuver_type`` declares, in the order of its fields.

    Parameters
    ----------
    maneuver_type : type
        A maneuver's dataclass.

    Returns
    -------
    tuple of Setting
        One per field declared with :func:`setting`, named by its field.
    """
    return tuple(
        replace(f.metadata[METADATA_KEY], name=f.name)
        for f in fields(maneuver_type)
        if METADATA_KEY in f.metadata
    )


def read_setting(
    doc: Mapping[str, Any], spec: Setting, path: str, design: Design | None, default: Any
) -> Any:
    """The value of one setting in a ``maneuver`` object (or a table's row), validated.

    Parameters
    ----------
    doc : mapping
        The object holding it.
    spec : Setting
        Its declaration.
    path : str
        The object's dotted path, for messages.
    design : Design or None
        The vehicle (its fins' ``max_deflection_deg`` bounds the angles); None where no setting
        is an angle.
    default : Any
        The value when ``doc`` leaves it out, in the maneuver's own form; None: it is required.

    Returns
    -------
    Any
        The value in the maneuver's own form (an angle [deg], a table as a tuple of row tuples).

    Raises
    ------
    DesignError
        Missing where required, of the wrong type, or out of its range, naming the field.
    """
    key = spec.name
    if spec.kind == "angle":
        if design is None:
            raise ValueError(f"the angle {key} is read against a design")
        limit = design.fins.max_deflection_deg
        kwargs: dict[str, Any] = {} if default is None else {"default": default}
        value = float(number(doc, key, path, **kwargs))
        if abs(value) > limit + 1e-9:
            raise DesignError(
                join(path, key), value, f"within ±{limit:g} deg (the design's fins.max_deflection_deg)"
            )
        if spec.minimum is not None and not (
            value > spec.minimum if spec.exclusive_minimum else value >= spec.minimum
        ):
            raise DesignError(
                join(path, key), value, f"{'>' if spec.exclusive_minimum else '>='} {spec.minimum:g}"
            )
        return value
    if spec.kind == "number":
        bounds: dict[str, Any] = {"gt" if spec.exclusive_minimum else "ge": spec.minimum, "le": spec.maximum}
        if default is not None:
            bounds["default"] = default
        return float(number(doc, key, path, **bounds))
    if spec.kind == "integer":
        low = None if spec.minimum is None else int(spec.minimum)
        high = None if spec.maximum is None else int(spec.maximum)
        return integer(doc, key, path, **({} if default is None else {"default": default}), ge=low, le=high)
    if spec.kind == "flag":
        value = doc.get(key, default)
        if not isinstance(value, bool):
            raise DesignError(join(path, key), value, "true or false")
        return value
    if spec.kind == "choice":
        return choice(doc, key, spec.choices, path, default=default)
    raw = doc.get(key)
    if raw is None and default is not None:
        return default
    return tuple(
        (t, *(read_setting(point, c, p, design, c.default) for c in spec.columns[1:]))
        for t, point, p in timed_points(raw, join(path, key), spec.columns, spec.max_rows)
    )


def write_setting(spec: Setting, value: Any) -> Any:
    """A setting's value as the scenario document writes it (a table's rows as objects).

    Parameters
    ----------
    spec : Setting
        Its declaration.
    value : Any
        The value in the maneuver's own form.

    Returns
    -------
    Any
        The value in the document's form.
    """
    return _document_value(spec.kind, value, spec.columns)


def _document_value(kind: str, value: Any, columns: tuple[Setting, ...]) -> Any:
    if kind != "table":
        return value
    return [{c.name: v for c, v in zip(columns, row, strict=True)} for row in value]


def timed_points(
    raw: Any, field_: str, columns: tuple[Setting, ...], max_points: int
) -> list[tuple[float, Mapping[str, Any], str]]:
    """The rows of a timed table: 1 to ``max_points`` objects whose ``t_s`` never decreases.

    Parameters
    ----------
    raw : Any
        The list as the document gives it.
    field_ : str
        Its dotted path, for messages.
    columns : tuple of Setting
        The rows' keys (``t_s`` first); any other is refused.
    max_points : int
        The most rows allowed.

    Returns
    -------
    list of (float, mapping, str)
        (t_s [s], the row, its path) of each row, in order.

    Raises
    ------
    DesignError
        Not such a list, a row not an object or with another key, a time out of [0, 1e6] s or
        decreasing.
    """
    keys = tuple(c.name for c in columns)
    shown = ", ".join(f'"{k}"' for k in keys)
    if not isinstance(raw, list) or not 1 <= len(raw) <= max_points:
        raise DesignError(field_, raw, f"a list of 1 to {max_points} {{{shown}}} points")
    out: list[tuple[float, Mapping[str, Any], str]] = []
    for i, point in enumerate(raw):
        p = f"{field_}[{i}]"
        if not isinstance(point, Mapping):
            raise DesignError(p, point, f"an object {{{shown}}}")
        known_keys(point, keys, p)
        t = float(number(point, "t_s", p, ge=0.0, le=MAX_TIME_S))
        if out and t < out[-1][0]:
            raise DesignError(join(p, "t_s"), t, f">= {out[-1][0]:g} (times must not decrease)")
        out.append((t, point, p))
    return out
