"""Designs side by side: one row per metric, one column per design, and their runs overlaid."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from auvsim_core.explore.evaluate import PointResult


@dataclass(frozen=True)
class ComparisonRow:
    """One metric across the designs.

    Parameters
    ----------
    metric : str
        The metric's (or design figure's) name.
    unit : str
        Its unit.
    values : tuple[Any, ...]
        Its value for each design (None: undefined there, or the run failed).
    """

    metric: str
    unit: str
    values: tuple[Any, ...]


@dataclass(frozen=True)
class ComparisonTable:
    """A comparison study's result.

    Parameters
    ----------
    labels : tuple[str, ...]
        The designs' labels, the columns.
    rows : tuple[ComparisonRow, ...]
        The metrics of the maneuver, then the design figures.
    errors : dict[str, str]
        Why a design's run failed, by label.
    plot_data : dict[str, Any]
        Each design's downsampled run (``None`` for a failed one), by label.
    """

    labels: tuple[str, ...]
    rows: tuple[ComparisonRow, ...]
    errors: dict[str, str]
    plot_data: dict[str, Any]

    def to_dict(self) -> dict[str, Any]:
        """The JSON of the comparison.

        Returns
        -------
        dict[str, Any]
            ``designs``, ``rows`` (``metric``, ``unit``, ``values``), ``errors`` and ``plot_data``.
        """
        return {
            "designs": list(self.labels),
            "rows": [{"metric": r.metric, "unit": r.unit, "values": list(r.values)} for r in self.rows],
            "errors": dict(self.errors),
            "plot_data": self.plot_data,
        }


def comparison_table(labels: Sequence[str], results: Sequence[PointResult]) -> ComparisonTable:
    """The side-by-side table of a comparison's results (one per label, in order).

    Parameters
    ----------
    labels : Sequence[str]
        The designs' labels.
    results : Sequence[PointResult]
        Their results, point ``i`` for ``labels[i]``.

    Returns
    -------
    ComparisonTable
        The table, errors and overlaid plot data.
    """
    by_index = {r.index: r for r in results}
    points = [by_index.get(i) for i in range(len(labels))]
    names: dict[str, str] = {}
    for r in points:
        if r is not None and r.ok:
            units = r.units
            for name in (*r.figures, *r.properties):
                names.setdefault(name, units.get(name, "-"))
    rows = tuple(
        ComparisonRow(name, unit, tuple(None if r is None or not r.ok else r.value_of(name) for r in points))
        for name, unit in names.items()
    )
    errors = {
        lab: "not evaluated" if r is None else r.error or ""
        for lab, r in zip(labels, points, strict=True)
        if r is None or not r.ok
    }
    plots = {lab: None if r is None else r.plot_data for lab, r in zip(labels, points, strict=True)}
    return ComparisonTable(tuple(labels), rows, errors, plots)
