"""Small readers for JSON-like documents that fail with a :class:`DesignError` naming the field.

Every public document of the core (design, scenario) is read through these, so that one bad
value always gives one clear message: the dotted field, the value and the allowed range.
"""

from __future__ import annotations

import copy
import math
import re
import sys
from collections.abc import Callable, Collection, Mapping, MutableMapping, Sequence
from dataclasses import dataclass
from typing import Any, Generic, NamedTuple, TypeVar

from auvsim_core.errors import DesignError, OutOfRangeError, UnknownFieldError

_MISSING: Any = object()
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
    """One field of a document's section, declared once: the reader reads by it (:meth:`read`) and the
    published JSON Schema is made from it (:meth:`schema`), so neither holds a second list of fields.

    Parameters
    ----------
    key : str
        The key in the section.
    kind : str
        ``number`` (a finite real within the bounds), ``choice`` (one of ``choices``) or ``numbers``
        (a list of ``length`` finite reals).
    unit : str
        Its unit (``m``, ``kg/m^3``; ``-`` for none).
    description : str
        What it is, in a few words.
    default : Any
        The value when the section leaves it out [unit]; :data:`REQUIRED` when it must give it.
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
    """

    key: str
    kind: str
    unit: str
    description: str
    default: Any = _MISSING
    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    nullable: bool = False
    choices: tuple[str, ...] = ()
    length: int = 0
    rule: str = ""

    @property
    def required(self) -> bool:
        """The section must give it."""
        return self.default is _MISSING

    def read(self, doc: Mapping[str, Any], path: str = "") -> Any:
        """The field's value in ``doc`` (its default when left out), checked.

        Parameters
        ----------
        doc : mapping
            The section.
        path : str
            The section's dotted path, for messages.

        Returns
        -------
        Any
            A float (or None where nullable), a choice's canonical spelling, or a tuple of floats.

        Raises
        ------
        DesignError
            Missing where required, of the wrong type or out of its bounds, naming the field.
        """
        if self.kind == "number":
            bounds = {"gt": self.gt, "ge": self.ge, "lt": self.lt, "le": self.le}
            return number(doc, self.key, path, default=self.default, nullable=self.nullable, **bounds)
        if self.kind == "choice":
            return choice(doc, self.key, self.choices, path, default=None if self.required else self.default)
        field = join(path, self.key)
        value = doc.get(self.key, self.default)
        if not isinstance(value, list | tuple) or len(value) != self.length:
            raise DesignError(field, value, f"a list of {self.length} numbers ({self.description})")
        return tuple(check_number(f"{field}[{i}]", v) for i, v in enumerate(value))

    def to_dict(self, path: str = "") -> dict[str, Any]:
        """The field as ``GET /catalog/design-fields`` serves it.

        Parameters
        ----------
        path : str
            Its section's dotted path in the document (``""`` at the top).

        Returns
        -------
        dict
            ``path`` (the field's dotted path), ``kind``, ``unit``, ``description``, ``required``,
            ``default`` (None when required; a list for ``numbers``) and the bounds, choices,
            length and rule.
        """
        default = None if self.required else self.default
        default = list(default) if isinstance(default, tuple) else default
        return {
            "path": join(path, self.key), "kind": self.kind, "unit": self.unit,
            "description": self.description, "required": self.required, "default": default,
            "gt": self.gt, "ge": self.ge, "lt": self.lt, "le": self.le, "nullable": self.nullable,
            "choices": list(self.choices), "length": self.length, "rule": self.rule,
        }  # fmt: skip

    def schema(self) -> dict[str, Any]:
        """The field's JSON Schema (2020-12, as OpenAPI 3.1 takes it).

        Returns
        -------
        dict
            Its type, bounds, default, unit (``x-unit``) and description.
        """
        unit = f" [{self.unit}]" if self.unit != "-" else ""
        out: dict[str, Any] = {"type": _JSON_TYPES[self.kind]}
        if self.kind == "numbers":
            out |= {"items": {"type": "number"}, "minItems": self.length, "maxItems": self.length}
        for name, bound in (("exclusiveMinimum", self.gt), ("minimum", self.ge),
                            ("exclusiveMaximum", self.lt), ("maximum", self.le)):  # fmt: skip
            if bound is not None:
                out[name] = bound
        if self.choices:
            out["enum"] = list(self.choices)
        if self.unit != "-":
            out["x-unit"] = self.unit
        if not self.required:
            out["default"] = list(self.default) if isinstance(self.default, tuple) else self.default
        out["description"] = "; ".join(s for s in (self.description + unit, self.rule) if s)
        if self.nullable:
            unit_of = {"x-unit": out["x-unit"]} if "x-unit" in out else {}
            return {"anyOf": [out, {"type": "null"}], "default": out.pop("default", None),
                    "description": out.pop("description"), **unit_of}  # fmt: skip
        return out


REQUIRED: Any = _MISSING
"""A :class:`Field`'s ``default`` when the section must give it."""
_JSON_TYPES = {"number": "number", "choice": "string", "numbers": "array"}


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
    known_keys(doc, [f.key for f in fields], path)
    return {f.key: f.read(doc, path) for f in fields}


def object_schema(fields: Sequence[Field], description: str, **properties: Any) -> dict[str, Any]:
    """A closed object's JSON Schema: the fields' schemas (and ``properties``), any other key refused.

    Parameters
    ----------
    fields : sequence of Field
        Its declared fields.
    description : str
        What the object is.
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
        "properties": {f.key: f.schema() for f in fields} | properties,
        "additionalProperties": False,
        "description": description,
    }
    required = [f.key for f in fields if f.required]
    return out | ({"required": required} if required else {})
