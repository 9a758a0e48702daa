"""A user's table of offsets, interpolated monotonically (PCHIP: no overshoot)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from auvsim_core.errors import DesignError
from auvsim_core.hull.base import FloatArray, Hull
from auvsim_core.validate import REQUIRED, Field, check_number, join, known_keys, number_list, section


@dataclass(frozen=True)
class OffsetsHull(Hull):
    """Hull from a table of offsets.

    Parameters
    ----------
    length_m : float
        Overall length L, the last offset's x [m].
    diameter_m : float
        Maximum diameter D, 2 max(r) [m].
    x_m : tuple of float
        Axial positions from the nose tip, strictly increasing from 0 to L [m].
    r_m : tuple of float
        Radii at ``x_m``, each >= 0 [m].

    A design gives the table as ``hull.offsets``; ``length_m`` and ``diameter_m`` may be given
    beside it, and must then agree with it within 1 %.
    """

    x_m: tuple[float, ...] = ()
    r_m: tuple[float, ...] = ()
    family: str = field(init=False, default="offsets")

    TITLE: ClassVar[str] = "User offsets (monotone cubic interpolation)"
    REFERENCE: ClassVar[str] = "Fritsch & Carlson (1980), PCHIP"
    CONSTRAINTS: ClassVar[tuple[str, ...]] = (
        "x_m strictly increasing from 0 to length_m",
        "r_m >= 0, max(2 r_m) = diameter_m within 1 %",
    )
    TABLE_MIN_POINTS: ClassVar[int] = 3  # the nose, a station and the tail
    # the table as the catalog serves it and the schema is made from (its columns, units, bounds);
    # :meth:`_dimensions` reads it, not Field.read: one list per column, x from 0 strictly increasing
    TABLE: ClassVar[Field] = Field(
        "offsets", "table", "-", "Offsets", REQUIRED,
        columns=(
            Field("x_m", "number", "m", "x from the nose tip", REQUIRED, ge=0.0),
            Field("r_m", "number", "m", "radius r", REQUIRED, ge=0.0),
        ),
        max_rows=10_000,
        rule="one list per column; x_m strictly increasing from 0 to length_m",
        example={"x_m": [0.0, 0.1, 0.3, 1.3, 1.6], "r_m": [0.0, 0.06, 0.094, 0.094, 0.0]},
    )  # fmt: skip

    @classmethod
    def _sections(cls, declared: Sequence[Field]) -> tuple[str, ...]:
        """The ``offsets`` table."""
        return ("offsets",)

    @classmethod
    def _dimensions(cls, doc: Mapping[str, Any], path: str) -> tuple[float, float, dict[str, Any]]:
        """L and D of the ``offsets`` table (:attr:`TABLE`'s columns), and the table; ``length_m``,
        ``diameter_m`` agree within 1 %."""
        sub = section(doc, "offsets", path)
        sub_path = join(path, "offsets")
        known_keys(sub, [c.name for c in cls.TABLE.columns], sub_path)
        fewest, most = cls.TABLE_MIN_POINTS, cls.TABLE.max_rows
        xs = number_list(sub, "x_m", sub_path, min_length=fewest, max_length=most)
        if xs[0] != 0.0:
            raise DesignError(join(sub_path, "x_m[0]"), xs[0], "0 (x is measured from the nose tip)")
        for i in range(1, len(xs)):
            if xs[i] <= xs[i - 1]:
                raise DesignError(
                    f"{sub_path}.x_m[{i}]", xs[i], f"> x_m[{i - 1}] = {xs[i - 1]:g} (strictly increasing)"
                )
        rs = number_list(sub, "r_m", sub_path, min_length=fewest, max_length=most)
        if len(xs) != len(rs):
            raise DesignError(
                join(sub_path, "r_m"), f"<{len(rs)} items>", f"as long as x_m ({len(xs)} items)"
            )
        for i, r in enumerate(rs):
            check_number(f"{sub_path}.r_m[{i}]", r, ge=cls.TABLE.columns[1].ge)
        length = xs[-1]
        diameter = 2.0 * max(rs)
        if diameter <= 0.0:
            raise DesignError(join(sub_path, "r_m"), rs, "a table with at least one radius > 0")
        for key, derived in (("length_m", length), ("diameter_m", diameter)):
            if key in doc:
                given = check_number(join(path, key), doc[key], gt=0.0)
                if not math.isclose(given, derived, rel_tol=0.01):
                    raise DesignError(
                        join(path, key), given, f"{derived:g} m as the offsets give (within 1 %)"
                    )
        return length, diameter, {"x_m": tuple(xs), "r_m": tuple(rs)}

    def _radius(self, x: FloatArray) -> FloatArray:
        # Fritsch–Carlson monotone cubic (PCHIP): between two offsets r stays within their range.
        # Imported here: scipy.interpolate costs every process (each worker) a third of a second.
        from scipy.interpolate import PchipInterpolator

        interpolant = PchipInterpolator(np.asarray(self.x_m), np.asarray(self.r_m), extrapolate=False)
        return np.nan_to_num(np.asarray(interpolant(x), dtype=float))

    def stations(self, n: int = 2001) -> FloatArray:
        """Cosine-clustered stations with the offsets themselves among them.

        Parameters
        ----------
        n : int
            Number of cosine-spaced stations before the offsets are added [-].

        Returns
        -------
        FloatArray
            Stations from the nose tip [m], increasing, the offsets' x included.
        """
        return np.union1d(super().stations(n), np.asarray(self.x_m))

    def parameters(self) -> dict[str, float]:
        """The table's size, for the geometry report.

        Returns
        -------
        dict of str to float
            ``n_offsets``, the number of rows [-].
        """
        return {"n_offsets": float(len(self.x_m))}
