"""The example study documents shipped with the package (``data/studies/``), as designs and scenarios are.

Each document names its ``kind`` (``sweep``, ``sensitivity``, ``comparison``, ``optimization``).
"""

from __future__ import annotations

import json
from importlib import resources
from typing import Any

from auvsim_core.errors import AuvsimError


def _folder() -> Any:
    return resources.files("auvsim_core").joinpath("data", "studies")


def study_names() -> list[str]:
    """Names of the shipped study documents, sorted.

    Returns
    -------
    list[str]
        The names (file names without ``.json``).
    """
    return sorted(p.name[:-5] for p in _folder().iterdir() if p.name.endswith(".json"))


def load_study(name: str) -> dict[str, Any]:
    """The shipped study document ``name`` as a fresh dict.

    Parameters
    ----------
    name : str
        One of :func:`study_names`.

    Returns
    -------
    dict[str, Any]
        The document.
    """
    if name not in study_names():
        raise AuvsimError(f"no shipped study named {name!r}; known: {', '.join(study_names())}")
    doc: dict[str, Any] = json.loads(_folder().joinpath(f"{name}.json").read_text())
    return doc
