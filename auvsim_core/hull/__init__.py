"""Hull families and their geometry.

``hull_from_document`` reads the design's ``hull`` object (docs/architecture.md) into a :class:`Hull`,
refusing impossible combinations with a message naming the parameter and its allowed range. Each
family's class declares its parameters, defaults, ranges and constraints once (``hull/base.py``);
the catalog (``hull/catalog.py``) is built from them.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from auvsim_core.hull.base import Hull
from auvsim_core.hull.catalog import FAMILIES, HULL_TYPES
from auvsim_core.hull.drdc import DrdcHull
from auvsim_core.hull.geometry import Geometry, hull_geometry
from auvsim_core.hull.myring import MyringHull
from auvsim_core.hull.offsets import OffsetsHull
from auvsim_core.hull.series58 import Series58Hull
from auvsim_core.hull.suboff import SuboffHull
from auvsim_core.validate import choice

__all__ = [
    "FAMILIES",
    "HULL_TYPES",
    "DrdcHull",
    "Geometry",
    "Hull",
    "MyringHull",
    "OffsetsHull",
    "Series58Hull",
    "SuboffHull",
    "hull_from_document",
    "hull_geometry",
]


def hull_from_document(doc: Mapping[str, Any], path: str = "hull") -> Hull:
    """The :class:`Hull` that the design's ``hull`` object describes.

    Parameters
    ----------
    doc : Mapping[str, Any]
        The ``hull`` object: ``family``, ``length_m``, ``diameter_m`` and the family's sub-object
        (docs/hulls.md).
    path : str
        Its path in the document, for the messages.

    Returns
    -------
    Hull
        The hull, of the family's class (:data:`HULL_TYPES`).

    Raises
    ------
    DesignError
        An unknown family, a value out of its range or a constraint not met, naming the field.
    """
    family = choice(doc, "family", list(HULL_TYPES), path)
    return HULL_TYPES[family].from_document(doc, path)
