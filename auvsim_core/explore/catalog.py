"""The example study documents shipped with the package (``data/studies/``), as designs and scenarios are.

Each document names its ``kind`` (``sweep``, ``sensitivity``, ``comparison``, ``optimization``);
``auvsim_core.library`` reads the folder, as it reads the designs' and the scenarios'.
"""

from __future__ import annotations

from typing import Any

from auvsim_core import library


def study_names() -> list[str]:
    """Names of the shipped study documents, sorted.

    Returns
    -------
    list[str]
        The names (file names without ``.json``).
    """
    return library.names("studies")


def load_study(name: str) -> dict[str, Any]:
    """The shipped study document ``name`` as a fresh dict.

    Parameters
    ----------
    name : str
        One of :func:`study_names`.

    Returns
    -------
    dict[str, Any]
        The document (its ``kind`` says which).
    """
    return library.load("studies", name)
