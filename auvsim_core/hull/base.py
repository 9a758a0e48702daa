"""The axisymmetric hull: a radius function r(x) over the length, x from the nose tip.

A design family is a subclass that declares, once, what the catalog serves and the design document
may give: its parameters as fields (:func:`~auvsim_core.hull.parameter.parameter`), its ``TITLE``,
``REFERENCE`` and ``CONSTRAINTS``, and the checks of those constraints (``_check``).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar, Self

import numpy as np
from numpy.typing import ArrayLike, NDArray

from auvsim_core.errors import DesignError
from auvsim_core.validate import REQUIRED, Field, declared, join, known_keys, read_fields, section

FloatArray = NDArray[np.float64]

DIMENSIONS = (
    Field("length_m", "number", "m", "hull length L, nose tip to tail end", REQUIRED, gt=0.0, le=1e3,
          rule="> diameter_m; with hull.offsets: optional, the table's within 1 %"),
    Field("diameter_m", "number", "m", "maximum diameter D", REQUIRED, gt=0.0, le=1e2,
          rule="with hull.offsets: optional, the table's within 1 %"),
)  # fmt: skip
"""The ``hull`` object's length and diameter, declared once: every family but one reads them by these
(:meth:`Hull._dimensions`); the design's JSON Schema and ``GET /catalog/design-fields`` serve them."""


@dataclass(frozen=True)
class Hull(ABC):
    """An axisymmetric hull of revolution.

    Parameters
    ----------
    length_m : float
        Overall length, nose tip to tail end [m].
    diameter_m : float
        Maximum diameter [m].
    """

    length_m: float
    diameter_m: float
    family: str = field(init=False, default="")

    TITLE: ClassVar[str] = ""
    """The family's name in the catalog."""

    REFERENCE: ClassVar[str] = ""
    """Where the profile is published."""

    CONSTRAINTS: ClassVar[tuple[str, ...]] = ()
    """The family's constraints in words, as the catalog serves them; ``_check`` enforces them."""

    TABLE_MIN_POINTS: ClassVar[int | None] = None
    """The fewest points of the family's table of offsets (None: it has no table)."""

    TABLE: ClassVar[Field | None] = None
    """The family's own table (``hull.<its name>``), a :class:`~auvsim_core.validate.Field` of kind
    ``table`` whose rows the document writes as one list per column (None: it has no table)."""

    @classmethod
    def from_document(cls, doc: Mapping[str, Any], path: str) -> Self:
        """The hull of the design's ``hull`` object (its ``family`` already read).

        The length and diameter (``length_m`` and ``diameter_m``, or what the family's own table
        gives) with L > D, then the family's parameters from its sub-object (defaults and ranges as
        the fields declare them), then the family's constraints.

        Parameters
        ----------
        doc : Mapping[str, Any]
            The ``hull`` object of the design document.
        path : str
            Its path in the document, for the messages (``hull``).

        Returns
        -------
        Hull
            The hull, of this family.

        Raises
        ------
        DesignError
            A value out of its range or a constraint of the family not met, naming the field.
        """
        parameters = declared(cls)  # hull/parameter.py
        known_keys(doc, ("family", *(d.name for d in DIMENSIONS), *cls._sections(parameters)), path)
        length, diameter, values = cls._dimensions(doc, path)
        if length <= diameter:
            raise DesignError(join(path, "length_m"), length, f"> diameter_m ({diameter:g} m)")
        if parameters:
            sub = section(doc, cls.family, path, required=False)
            values |= read_fields(sub, parameters, join(path, cls.family))
        hull = cls(length, diameter, **values)
        hull._check(path)
        return hull

    @classmethod
    def _sections(cls, declared: Sequence[Field]) -> tuple[str, ...]:
        """The sub-objects of the ``hull`` object this family reads: its parameters' (named for the
        family), when it declares any; a family whose own table gives the dimensions adds it."""
        return (cls.family,) if declared else ()

    @classmethod
    def _dimensions(cls, doc: Mapping[str, Any], path: str) -> tuple[float, float, dict[str, Any]]:
        """``length_m`` and ``diameter_m`` of :meth:`from_document` [m], and the fields that gave them.

        Here the document's two numbers (:data:`DIMENSIONS`) and no fields; a family whose own table
        gives them reads it.
        """
        length, diameter = (f.read(doc, path) for f in DIMENSIONS)
        return length, diameter, {}

    def _check(self, path: str) -> None:
        """Raise :class:`DesignError` where the family's ``CONSTRAINTS`` do not hold (none here)."""
        return None

    @abstractmethod
    def _radius(self, x: FloatArray) -> FloatArray:
        """Radius [m] at ``x`` [m] from the nose, for x already clipped to [0, L]."""

    def radius(self, x_m: ArrayLike) -> FloatArray:
        """Local hull radius r(x), 0 outside the hull.

        Parameters
        ----------
        x_m : ArrayLike
            Axial positions from the nose tip [m].

        Returns
        -------
        FloatArray
            r(x) [m], of the shape of ``x_m``.
        """
        x = np.asarray(x_m, dtype=float)
        inside = (x >= 0.0) & (x <= self.length_m)
        r = self._radius(np.clip(x, 0.0, self.length_m))
        return np.where(inside, np.maximum(r, 0.0), 0.0)

    def joins_m(self) -> tuple[float, ...]:
        """Axial positions where one piece of the profile meets the next.

        Returns
        -------
        tuple of float
            Positions from the nose tip [m] (none for a profile in one piece).
        """
        return ()

    def parameters(self) -> dict[str, float]:
        """Family parameters that the geometry report repeats.

        Returns
        -------
        dict of str to float
            Name to value, lengths in m, angles in deg (the name carries the unit).
        """
        return {}

    def stations(self, n: int = 2001) -> FloatArray:
        """Axial stations over [0, L], clustered at both ends (cosine spacing).

        Parameters
        ----------
        n : int
            Number of stations [-].

        Returns
        -------
        FloatArray
            ``n`` stations from the nose tip [m], increasing, 0 and L included.
        """
        s = 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, n)))
        return s * self.length_m
