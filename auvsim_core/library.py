"""The demo designs, scenarios and example studies shipped with the package (``data/``)."""

from __future__ import annotations

import copy
import json
from collections.abc import Mapping
from importlib import resources
from typing import Any

from auvsim_core.errors import AuvsimError, DesignError

KINDS = ("designs", "scenarios", "studies")
ONE = {"designs": "design", "scenarios": "scenario", "studies": "study"}
"""Each kind's singular, as the messages name one document."""


def _folder(kind: str) -> Any:
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}")
    return resources.files("auvsim_core").joinpath("data", kind)


def names(kind: str) -> list[str]:
    """Names of the shipped documents of ``kind`` (``designs``, ``scenarios`` or ``studies``), sorted."""
    return sorted(p.name[:-5] for p in _folder(kind).iterdir() if p.name.endswith(".json"))


def load(kind: str, name: str) -> dict[str, Any]:
    """The shipped document ``name`` of ``kind`` as a fresh dict."""
    if name not in names(kind):
        raise AuvsimError(f"no shipped {ONE[kind]} named {name!r}; known: {', '.join(names(kind))}")
    doc: dict[str, Any] = json.loads(_folder(kind).joinpath(f"{name}.json").read_text())
    return doc


def document(kind: str, value: Any, field_: str) -> dict[str, Any]:
    """``value`` as a fresh dict: a JSON object copied, or the shipped document of ``kind`` it names.

    Anything else is a DesignError naming ``field_`` (a name not shipped: with the names that are).
    """
    one = ONE[kind]
    if isinstance(value, str):
        if value not in names(kind):
            known = ", ".join(names(kind))
            raise DesignError(field_, value, f"a {one} object or a shipped {one} name ({known})")
        return load(kind, value)
    if not isinstance(value, Mapping):
        raise DesignError(field_, value, f"a {one} object or the name of a shipped {one}")
    return copy.deepcopy(dict(value))
