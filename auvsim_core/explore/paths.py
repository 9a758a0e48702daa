"""Dotted paths into a scenario document: ``maneuver.rudder_deg``, ``design.hull.length_m``, ``….kt[0]``.

A path names one numeric field of the scenario document (``speed_m_s``, ``maneuver.rudder_deg``,
``current.speed_m_s``, …) or, under ``design.``, of its design document, including
``design.derivatives_override.NAME`` for any derivative name of ``auvsim_core/sname.py``. A field
the scenario document leaves to its default (``maneuver.start_s``, ``initial_heading_deg``) counts
as present: it is looked up in the normalised scenario (``Scenario.to_dict()``). A design field must
be written in the design document.
"""

from __future__ import annotations

import copy
import itertools
import math
import re
from collections.abc import Mapping, Sequence
from typing import Any

from auvsim_core.errors import DesignError
from auvsim_core.sname import NAMES

Part = str | int

_SEGMENT = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)$")
_INDEX = re.compile(r"\[(\d+)\]")
_MISSING: Any = object()
OVERRIDE = ("design", "derivatives_override")


def split(path: str) -> list[Part]:
    """The parts of ``path``: names and list indices (``propeller.kt[0]`` → ``["propeller", "kt", 0]``).

    Parameters
    ----------
    path : str
        A dotted path; a list item is written ``name[i]``.

    Returns
    -------
    list[str | int]
        The keys and indices, outermost first; ValueError if ``path`` is not of that form.
    """
    parts: list[Part] = []
    for segment in path.split("."):
        match = _SEGMENT.match(segment)
        if match is None:
            raise ValueError(f"not a dotted path of names: {path!r}")
        parts.append(match.group(1))
        parts.extend(int(i) for i in _INDEX.findall(match.group(2)))
    return parts


def lookup(doc: Any, parts: Sequence[Part]) -> tuple[Any, int]:
    """(value, depth): the value at ``parts`` in ``doc`` and how many parts were found.

    Parameters
    ----------
    doc : Any
        A JSON-like document.
    parts : Sequence[str | int]
        The path's parts (:func:`split`).

    Returns
    -------
    tuple[Any, int]
        The value (a private marker when absent) and the number of leading parts that exist.
    """
    node = doc
    for depth, part in enumerate(parts):
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                return _MISSING, depth
            node = node[part]
        else:
            if not isinstance(node, Mapping) or part not in node:
                return _MISSING, depth
            node = node[part]
    return node, len(parts)


def is_number(value: Any) -> bool:
    """True for a JSON number (an int or a float, not a boolean).

    Parameters
    ----------
    value : Any
        Any value.

    Returns
    -------
    bool
        Whether ``value`` is a number.
    """
    return isinstance(value, int | float) and not isinstance(value, bool)


def finite(value: Any) -> float | None:
    """``value`` as a float when it is a finite number, else None.

    Parameters
    ----------
    value : Any
        Anything a metric may hold.

    Returns
    -------
    float | None
        The number, or None.
    """
    if is_number(value) and math.isfinite(float(value)):
        return float(value)
    return None


def check_path(field: str, path: Any, raw: Mapping[str, Any], normalised: Mapping[str, Any]) -> str:
    """``path`` if it names a numeric field of the scenario, else a :class:`DesignError` on ``field``.

    Parameters
    ----------
    field : str
        Where the path stands in the study document, e.g. ``axes[1].path``.
    path : Any
        The path as given.
    raw : Mapping[str, Any]
        The base scenario document, its design inline (``design_patch`` applied).
    normalised : Mapping[str, Any]
        The same scenario normalised (every default written), for the scenario's own fields.

    Returns
    -------
    str
        ``path``, checked.
    """
    if not isinstance(path, str):
        raise DesignError(field, path, "a dotted path (e.g. maneuver.rudder_deg, design.hull.length_m)")
    try:
        parts = split(path)
    except ValueError:
        raise DesignError(field, path, "a dotted path of names, e.g. design.fins.rudder.span_m") from None
    if tuple(parts[:2]) == OVERRIDE:
        name = parts[2] if len(parts) == 3 else None
        if isinstance(name, str) and name in NAMES:
            return path
        close = [n for n in NAMES if isinstance(name, str) and n.lower() == name.lower()]
        hint = f"; did you mean {close[0]}?" if close else ""
        raise DesignError(field, path, f"design.derivatives_override.NAME with NAME a derivative name{hint}")
    value, depth = lookup(raw, parts)
    views = [raw]
    if value is _MISSING and parts[0] != "design":
        views.append(normalised)
        value, depth = max(lookup(raw, parts), lookup(normalised, parts), key=lambda found: found[1])
    if value is _MISSING:
        parent = parts[:depth]
        keys: list[str] = []
        for view in views:
            node, _ = lookup(view, parent)
            if isinstance(node, Mapping):
                keys += [k for k, v in node.items() if k not in keys and (is_number(v) or _branch(v))]
        where = join_parts(parent) or "the scenario"
        listed = ", ".join(keys) if keys else "no numeric fields"
        raise DesignError(field, path, f"a numeric field of the scenario document ({where} has: {listed})")
    if not is_number(value):
        raise DesignError(field, path, f"a numeric field ({path} is {_describe(value)})")
    return path


def assign(doc: dict[str, Any], path: str, value: Any) -> None:
    """Set the field ``path`` of ``doc`` to ``value`` in place, creating missing objects on the way.

    Parameters
    ----------
    doc : dict[str, Any]
        A scenario document (changed).
    path : str
        A path checked by :func:`check_path`.
    value : Any
        The new value.
    """
    parts = split(path)
    node: Any = doc
    for part, following in itertools.pairwise(parts):
        if isinstance(part, int):
            node = node[part]
            continue
        child = node.get(part)
        if child is None:
            child = [] if isinstance(following, int) else {}
            node[part] = child
        node = child
    last = parts[-1]
    if isinstance(last, int) and last >= len(node):
        raise DesignError(path, value, "an item the base scenario gives (write the list there first)")
    node[last] = value


def with_values(doc: Mapping[str, Any], values: Mapping[str, Any]) -> dict[str, Any]:
    """A copy of ``doc`` with each path of ``values`` set to its value.

    Parameters
    ----------
    doc : Mapping[str, Any]
        A scenario document (not changed).
    values : Mapping[str, Any]
        ``{path: value}``.

    Returns
    -------
    dict[str, Any]
        The new document.
    """
    out = copy.deepcopy(dict(doc))
    for path, value in values.items():
        assign(out, path, value)
    return out


def join_parts(parts: Sequence[Part]) -> str:
    """The dotted text of ``parts`` (the inverse of :func:`split`).

    Parameters
    ----------
    parts : Sequence[str | int]
        Keys and indices.

    Returns
    -------
    str
        E.g. ``propeller.kt[0]``.
    """
    text = ""
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else part)
    return text


def _branch(value: Any) -> bool:
    return isinstance(value, Mapping) or (
        isinstance(value, list) and any(_branch(v) or is_number(v) for v in value)
    )


def _describe(value: Any) -> str:
    if isinstance(value, bool):
        return f"{str(value).lower()}, a boolean"
    if value is None:
        return "null in the document; give it a number there first"
    if isinstance(value, str):
        return f"{value!r}, a string"
    if isinstance(value, Mapping):
        return f"an object with {', '.join(map(str, value)) or 'no keys'}"
    return "a list"
