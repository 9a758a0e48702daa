"""Small readers for JSON-like documents that fail with a :class:`DesignError` naming the field.

Every public document of the core (design, scenario) is read through these, so that one bad
value always gives one clear message: the dotted field, the value and the allowed range.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
import sys
from collections.abc import Callable, Collection, Mapping, MutableMapping, Sequence
from dataclasses import dataclass, replace
from typing import Any, Generic, NamedTuple, TypeVar

from auvsim_core.errors import DesignError, OutOfRangeError, UnknownFieldError

_MISSING: Any = object()
_SAME: Any = object()  # :meth:`Field.read`'s default: the declared one
T = TypeVar("T")


def join(path: str, key: str) -> str:
    """Dotted path of ``key`` under ``path``."""
    return f"{path}.{key}" if path else key


def known_keys(doc: Mapping[str, Any], keys: Collection[str], path: str = "") -> None:
    """Refuse the first key of ``doc`` not among ``keys`` (:class:`UnknownFieldError`, with the closest)."""
    for key in doc:
        if key not in keys:
            raise UnknownFieldError(join(path, str(key)), str(key), tuple(keys), doc)


class Stored(NamedTuple, Generic[T]):
    """What :func:`read_stored` read: the value, the document it was read from, the keys dropped."""

    value: T
    document: Any
    dropped: list[str]


def read_stored(read: Callable[[Any], T], doc: Any) -> Stored[T]:
    """``read(doc)`` with the keys that ``read`` refuses as unknown dropped from a copy of ``doc``.

    For a document stored before unknown keys were refused: its reader ignored them then, so it
    reads as it did. A key is dropped from the object of ``doc`` at the key's dotted path (a study's
    scenario, which its reader copies, included); one that ``doc`` does not hold there (a key of a
    document the reader made itself) is raised as it is.

    Parameters
    ----------
    read : callable
        The document's reader, e.g. ``parse_design``.
    doc : Any
        The document (JSON-like; not changed).

    Returns
    -------
    Stored
        ``read``'s value, the document without the unknown keys, and their dotted fields in order.

    Examples
    --------
    >>> from auvsim_core.design import parse_design
    >>> from auvsim_core.library import load
    >>> stored = read_stored(parse_design, load("designs", "fig5-myring") | {"colour": "yellow"})
    >>> stored.value.name, stored.dropped, "colour" in stored.document
    ('fig5-myring', ['colour'], False)
    """
    doc = copy.deepcopy(doc)
    dropped: list[str] = []
    while True:
        try:
            return Stored(read(doc), doc, dropped)
        except UnknownFieldError as exc:
            holder = _holder(doc, exc.field)  # the object of ``doc`` at the key's path
            if holder is None:
                holder = exc.within  # the reader names the key by where it read it from
            if exc.field in dropped or not isinstance(holder, MutableMapping) or exc.key not in holder:
                raise  # a copy's key that ``doc`` does not hold where the path says
            del holder[exc.key]
            dropped.append(exc.field)


def _holder(doc: Any, field: str) -> Any:
    """The object of ``doc`` that holds the last key of the dotted ``field`` (``a.b[2].c``: the
    object ``doc["a"]["b"][2]``), or None when ``doc`` has no such path."""
    node = doc
    for part in re.findall(r"[^.\[\]]+|\[\d+\]", field)[:-1]:
        if part.startswith("["):
            index = int(part[1:-1])
            if not isinstance(node, list) or index >= len(node):
                return None
            node = node[index]
        elif isinstance(node, Mapping) and part in node:
            node = node[part]
        else:
            return None
    return node


def section(doc: Mapping[str, Any], key: str, path: str = "", *, required: bool = True) -> Mapping[str, Any]:
    """The sub-document ``doc[key]``, which must be a JSON object."""
    field = join(path, key)
    value = doc.get(key, _MISSING)
    if value is _MISSING or value is None:
        if required:
            raise DesignError(field, None, "an object (it is required)")
        return {}
    if not isinstance(value, Mapping):
        raise DesignError(field, value, "an object")
    return value


def number(
    doc: Mapping[str, Any],
    key: str,
    path: str = "",
    *,
    default: Any = _MISSING,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    nullable: bool = False,
) -> Any:
    """A finite real number ``doc[key]`` within the given bounds.

    ``default`` is returned when the key is absent; with ``nullable`` an explicit null is
    returned as None.
    """
    field = join(path, key)
    if key not in doc:
        if default is _MISSING:
            raise DesignError(field, None, "a number (it is required)")
        return default
    value = doc[key]
    if value is None and nullable:
        return None
    return check_number(field, value, gt=gt, ge=ge, lt=lt, le=le)


def check_number(
    field: str,
    value: Any,
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
) -> float:
    """``value`` as a float, refusing non-numbers, NaN, infinities, subnormal numbers and values out of
    bounds."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise DesignError(field, value, "a number")
    x = float(value)
    if not math.isfinite(x):
        raise DesignError(field, value, "a finite number")
    if 0.0 < abs(x) < sys.float_info.min:  # subnormal (IEEE 754): no physical input; its reciprocal is inf
        raise DesignError(field, value, f"0 or of magnitude >= {sys.float_info.min:g} (a normal float)")
    bounds: list[str] = []
    if gt is not None:
        bounds.append(f"> {gt:g}")
    if ge is not None:
        bounds.append(f">= {ge:g}")
    if lt is not None:
        bounds.append(f"< {lt:g}")
    if le is not None:
        bounds.append(f"<= {le:g}")
    out_of_range = OutOfRangeError(field, value, " and ".join(bounds), (gt, ge, lt, le))
    if not out_of_range.admits(x):
        raise out_of_range
    return x


def integer(
    doc: Mapping[str, Any],
    key: str,
    path: str = "",
    *,
    default: Any = _MISSING,
    ge: int | None = None,
    le: int | None = None,
) -> int:
    """An integer ``doc[key]`` within bounds."""
    field = join(path, key)
    if key not in doc:
        if default is _MISSING:
            raise DesignError(field, None, "an integer (it is required)")
        return int(default)
    value = doc[key]
    if isinstance(value, bool) or not isinstance(value, int):
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        else:
            raise DesignError(field, value, "an integer")
    if (ge is not None and value < ge) or (le is not None and value > le):
        lo = "" if ge is None else f">= {ge}"
        hi = "" if le is None else f"<= {le}"
        raise OutOfRangeError(field, value, " and ".join(s for s in (lo, hi) if s), (None, ge, None, le))
    return int(value)


def choice(
    doc: Mapping[str, Any],
    key: str,
    options: Sequence[str],
    path: str = "",
    *,
    default: str | None = None,
    case_insensitive: bool = True,
) -> str:
    """One of ``options`` (returned in its canonical spelling)."""
    field = join(path, key)
    value = doc.get(key, default)
    if value is None:
        raise DesignError(field, None, f"one of {', '.join(options)} (it is required)")
    if isinstance(value, str):
        for option in options:
            if value == option or (case_insensitive and value.lower() == option.lower()):
                return option
    raise DesignError(field, value, f"one of {', '.join(options)}")


def text(
    doc: Mapping[str, Any], key: str, path: str = "", *, default: str = "", max_length: int = 200
) -> str:
    """A string of at most ``max_length`` characters."""
    field = join(path, key)
    value = doc.get(key, default)
    if not isinstance(value, str):
        raise DesignError(field, value, "a string")
    if len(value) > max_length:
        raise DesignError(field, value[:40] + "…", f"a string of at most {max_length} characters")
    return value


def number_list(
    doc: Mapping[str, Any], key: str, path: str = "", *, min_length: int = 1, max_length: int = 10_000
) -> list[float]:
    """A list of finite numbers."""
    field = join(path, key)
    value = doc.get(key, _MISSING)
    if value is _MISSING or not isinstance(value, list | tuple):
        raise DesignError(field, None if value is _MISSING else value, "a list of numbers")
    if not min_length <= len(value) <= max_length:
        raise DesignError(field, f"<{len(value)} items>", f"a list of {min_length} to {max_length} numbers")
    return [check_number(f"{field}[{i}]", v) for i, v in enumerate(value)]


@dataclass(frozen=True)
class Field:
    """One bounded, documented field of a document, declared once: the reader reads by it
    (:meth:`read`), the published JSON Schema is made from it (:meth:`schema`) and the catalog serves
    it (:meth:`to_dict`, the GUI's form), so none of them holds a second list of fields.

    A design section's fields (``design.py``), a hull family's parameters (``hull/parameter.py``) and
    a maneuver's and a scenario's settings (``maneuvers/setting.py``) are all declared with it.

    Parameters
    ----------
    name : str
        The key in its object (a dataclass field's declaration is named by the field: :func:`declared`).
    kind : str
        ``number`` (a finite real within the bounds), ``integer``, ``angle`` (a fin angle [deg]: a
        number also within ± the design's ``fins.max_deflection_deg``), ``flag`` (true or false),
        ``choice`` (one of ``choices``), ``numbers`` (a list of ``length`` finite reals) or ``table``
        (a list of 1 to ``max_rows`` objects whose keys are ``columns``, ``t_s`` first and never
        decreasing).
    unit : str
        Its unit (``m``, ``kg/m^3``; ``-`` for none).
    label : str
        What it is, in a few words (the GUI's label, the schema's description).
    default : Any
        The value when the object leaves it out [unit], as the document writes it; :data:`REQUIRED`
        when it must give it; None when it is null (``nullable``) or when ``default_rule`` sets it.
    gt, ge, lt, le : float or None
        The fixed bounds of a number [unit] (a bound that depends on another section, such as the hull's
        length, is the reader's and is said in ``rule``).
    nullable : bool
        An explicit null is allowed (and read as None).
    choices : tuple of str
        A choice's allowed values.
    length : int
        The length of a ``numbers`` list.
    rule : str
        A further condition, in words (for the schema's description).
    default_rule : str
        When the default depends on the design or another field: the rule, in words.
    columns : tuple of Field
        A table's columns, ``t_s`` first.
    max_rows : int
        A table's largest number of rows.
    example : Any
        A valid value of a required field, for a form to start from (None otherwise).
    """

    name: str
    kind: str
    unit: str
    label: str
    default: Any = _MISSING
    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    nullable: bool = False
    choices: tuple[str, ...] = ()
    length: int = 0
    rule: str = ""
    default_rule: str = ""
    columns: tuple[Field, ...] = ()
    max_rows: int = 0
    example: Any = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"a field's kind is one of {', '.join(KINDS)}, not {self.kind!r}")

    @property
    def required(self) -> bool:
        """The object must give it."""
        return self.default is _MISSING

    def read(
        self, doc: Mapping[str, Any], path: str = "", *, default: Any = _SAME, limit: float | None = None
    ) -> Any:
        """The field's value in ``doc`` (its default when left out), checked.

        Parameters
        ----------
        doc : mapping
            The object holding it.
        path : str
            The object's dotted path, for messages.
        default : Any
            The value when ``doc`` leaves it out, in place of the declared one (a maneuver's setting:
            in the maneuver's own form, or a default its rule sets); :data:`REQUIRED`: it must be given.
        limit : float or None
            An angle's bound [deg]: the design's ``fins.max_deflection_deg`` (an angle is read against it).

        Returns
        -------
        Any
            A float (or None where nullable), an int, a bool, a choice's canonical spelling, a tuple of
            floats, or a table as a tuple of row tuples (the columns in order).

        Raises
        ------
        DesignError
            Missing where required, of the wrong type or out of its bounds, naming the field.
        """
        given = self.default if default is _SAME else default
        field = join(path, self.name)
        bounds = {"gt": self.gt, "ge": self.ge, "lt": self.lt, "le": self.le}
        if self.kind == "number":
            value = number(doc, self.name, path, default=given, nullable=self.nullable, **bounds)
            return None if value is None else float(value)
        if self.kind == "angle":  # within the design's max deflection, then the declared range
            if limit is None:
                raise ValueError(f"the angle {field} is read against a design's max deflection")
            value = float(number(doc, self.name, path, default=given))
            if abs(value) > limit + 1e-9:
                raise DesignError(
                    field, value, f"within ±{limit:g} deg (the design's fins.max_deflection_deg)"
                )
            return check_number(field, value, **bounds)
        if self.kind == "integer":
            low, high = (None if b is None else int(b) for b in (self.ge, self.le))
            return integer(doc, self.name, path, default=given, ge=low, le=high)
        if self.kind == "flag":
            value = doc.get(self.name, given)
            if not isinstance(value, bool):
                raise DesignError(field, None if value is _MISSING else value, "true or false")
            return value
        if self.kind == "choice":
            return choice(doc, self.name, self.choices, path, default=None if given is _MISSING else given)
        if self.kind == "numbers":
            value = doc.get(self.name, given)
            if not isinstance(value, list | tuple) or len(value) != self.length:
                raise DesignError(field, value, f"a list of {self.length} numbers ({self.label})")
            return tuple(check_number(f"{field}[{i}]", v) for i, v in enumerate(value))
        raw = doc.get(self.name)
        if raw is None and given is not _MISSING:
            return given
        return tuple(
            (t, *(c.read(row, p, limit=limit) for c in self.columns[1:]))
            for t, row, p in timed_rows(raw, field, self.columns, self.max_rows)
        )

    def write(self, value: Any) -> Any:
        """A value in its reader's form (:meth:`read`) as the document writes it (a table's rows as objects).

        Parameters
        ----------
        value : Any
            The value as :meth:`read` gives it.

        Returns
        -------
        Any
            The value in the document's form.
        """
        if self.kind != "table":
            return list(value) if isinstance(value, tuple) else value
        return [{c.name: v for c, v in zip(self.columns, row, strict=True)} for row in value]

    def to_dict(self) -> dict[str, Any]:
        """The field as the catalog serves it (``GET /catalog/design-fields``, ``/catalog/hull-families``,
        ``/catalog/maneuvers``, ``/catalog/scenario-settings``).

        Returns
        -------
        dict
            The fields above as JSON has them, and ``required``; ``default`` None when required, a
            list for ``numbers``; a table's columns as such objects.
        """
        default = None if self.required else self.default
        return {
            "name": self.name, "kind": self.kind, "label": self.label, "unit": self.unit,
            "required": self.required, "default": list(default) if isinstance(default, tuple) else default,
            "gt": self.gt, "ge": self.ge, "lt": self.lt, "le": self.le, "nullable": self.nullable,
            "choices": list(self.choices), "length": self.length, "rule": self.rule,
            "default_rule": self.default_rule, "columns": [c.to_dict() for c in self.columns],
            "max_rows": self.max_rows, "example": self.example,
        }  # fmt: skip

    def schema(self) -> dict[str, Any]:
        """The field's JSON Schema (2020-12, as OpenAPI 3.1 takes it).

        Returns
        -------
        dict
            Its type, bounds, default, unit (``x-unit``) and description (the label, the unit and the
            rules in words).
        """
        words = [self.label + (f" [{self.unit}]" if self.unit != "-" else "")]
        out: dict[str, Any] = {"type": _JSON_TYPES[self.kind]}
        if self.kind == "table":
            out |= {"items": object_schema(self.columns), "minItems": 1, "maxItems": self.max_rows}
            words.append("one object a row, t_s never decreasing")
        if self.kind == "numbers":
            out |= {"items": {"type": "number"}, "minItems": self.length, "maxItems": self.length}
        if self.kind == "angle":
            words.append("within ± the design's fins.max_deflection_deg")
        for name, bound in (("exclusiveMinimum", self.gt), ("minimum", self.ge),
                            ("exclusiveMaximum", self.lt), ("maximum", self.le)):  # fmt: skip
            if bound is not None:
                out[name] = bound
        if self.choices:
            out["enum"] = list(self.choices)
        if self.unit != "-":
            out["x-unit"] = self.unit
        if not self.required and self.default is not None:
            out["default"] = list(self.default) if isinstance(self.default, tuple) else self.default
        words += [self.rule, f"default: {self.default_rule}" if self.default_rule else ""]
        out["description"] = "; ".join(s for s in words if s)
        if self.nullable:
            unit_of = {"x-unit": out["x-unit"]} if "x-unit" in out else {}
            return {"anyOf": [out, {"type": "null"}], "default": out.pop("default", None),
                    "description": out.pop("description"), **unit_of}  # fmt: skip
        return out


REQUIRED: Any = _MISSING
"""A :class:`Field`'s ``default`` when the object must give it."""
KINDS = ("number", "integer", "angle", "flag", "choice", "numbers", "table")
"""The kinds of a :class:`Field`."""
_JSON_TYPES = {
    "number": "number", "integer": "integer", "angle": "number", "flag": "boolean", "choice": "string",
    "numbers": "array", "table": "array",
}  # fmt: skip
_METADATA_KEY = "declared_field"


def declare(spec: Field, default: Any) -> Any:
    """A dataclass field declared by ``spec`` (named by the dataclass field: :func:`declared`).

    Parameters
    ----------
    spec : Field
        The declaration (its ``name`` left ``""``).
    default : Any
        The dataclass field's default, in the class's own form (a table: a tuple of row tuples).

    Returns
    -------
    dataclasses.Field
        ``field(default=default)`` carrying ``spec`` in its metadata.
    """
    return dataclasses.field(default=default, metadata={_METADATA_KEY: spec})


def declared(cls: type) -> tuple[Field, ...]:
    """The fields that the dataclass ``cls`` declares with :func:`declare`, in the order of its fields.

    Parameters
    ----------
    cls : type
        A dataclass (a hull family, a maneuver, the autopilot's gains).

    Returns
    -------
    tuple of Field
        One per declared dataclass field, named by it.
    """
    return tuple(
        replace(f.metadata[_METADATA_KEY], name=f.name)
        for f in dataclasses.fields(cls)
        if _METADATA_KEY in f.metadata
    )


def read_fields(doc: Mapping[str, Any], fields: Sequence[Field], path: str) -> dict[str, Any]:
    """Every field of a section by its key, any other key refused (:func:`known_keys`).

    Parameters
    ----------
    doc : mapping
        The section.
    fields : sequence of Field
        Its declarations.
    path : str
        Its dotted path, for messages.

    Returns
    -------
    dict of str to Any
        Each field's value (:meth:`Field.read`), by key, in the declarations' order.
    """
    known_keys(doc, [f.name for f in fields], path)
    return {f.name: f.read(doc, path) for f in fields}


def object_schema(fields: Sequence[Field], description: str = "", **properties: Any) -> dict[str, Any]:
    """A closed object's JSON Schema: the fields' schemas (and ``properties``), any other key refused.

    Parameters
    ----------
    fields : sequence of Field
        Its declared fields.
    description : str
        What the object is (``""``: no description).
    **properties : dict
        The schemas of keys that are not a :class:`Field` (a sub-object).

    Returns
    -------
    dict
        ``type: object`` with ``properties``, ``required`` (where any is) and
        ``additionalProperties: false``.
    """
    out: dict[str, Any] = {
        "type": "object",
        "properties": {f.name: f.schema() for f in fields} | properties,
        "additionalProperties": False,
    } | ({"description": description} if description else {})
    required = [f.name for f in fields if f.required]
    return out | ({"required": required} if required else {})


def timed_rows(
    raw: Any, field_: str, columns: Sequence[Field], max_rows: int
) -> list[tuple[float, Mapping[str, Any], str]]:
    """The rows of a timed table: 1 to ``max_rows`` objects whose first column (``t_s``) never decreases.

    Parameters
    ----------
    raw : Any
        The list as the document gives it.
    field_ : str
        Its dotted path, for messages.
    columns : sequence of Field
        The rows' keys, the time first (its bounds as declared); any other key is refused.
    max_rows : int
        The most rows allowed.

    Returns
    -------
    list of (float, mapping, str)
        (the time [s], the row, its path) of each row, in order.

    Raises
    ------
    DesignError
        Not such a list, a row not an object or with another key, a time out of its bounds or
        decreasing.
    """
    keys = tuple(c.name for c in columns)
    shown = ", ".join(f'"{k}"' for k in keys)
    if not isinstance(raw, list) or not 1 <= len(raw) <= max_rows:
        raise DesignError(field_, raw, f"a list of 1 to {max_rows} {{{shown}}} points")
    out: list[tuple[float, Mapping[str, Any], str]] = []
    for i, row in enumerate(raw):
        p = f"{field_}[{i}]"
        if not isinstance(row, Mapping):
            raise DesignError(p, row, f"an object {{{shown}}}")
        known_keys(row, keys, p)
        t = float(columns[0].read(row, p))
        if out and t < out[-1][0]:
            raise DesignError(join(p, keys[0]), t, f">= {out[-1][0]:g} (times must not decrease)")
        out.append((t, row, p))
    return out
