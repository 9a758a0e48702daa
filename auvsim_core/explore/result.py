"""A study's results together: rows, JSON, plot data and the kind's own table (their CSV and JSON
text are ``export/study.py``'s).

The rows have one column per field a point sets (a sensitivity's: ``parameter`` and ``value``; a
comparison's: ``design``), then every metric under its own name (the name carries the unit,
``tactical_diameter_m``), the design figures (``fin_area_m2``, ``net_buoyancy_n``, …), the stability
verdicts when asked, ``status`` and ``error``. A list-valued metric (``overshoot_angles_deg``) is
JSON text in a row.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

from auvsim_core.errors import DesignError
from auvsim_core.explore.comparison import ComparisonTable, comparison_table
from auvsim_core.explore.evaluate import PROPERTY_UNITS, PointResult, json_safe
from auvsim_core.explore.optimize import OptimizationResult
from auvsim_core.explore.specs import Comparison, Sensitivity, Sweep
from auvsim_core.explore.study import Study
from auvsim_core.explore.tornado import Tornado, tornado

STABILITY_COLUMNS = ("stable", "slowest_root_re_per_s")


@dataclass(frozen=True, eq=False)
class StudyResult:
    """The results of a study's points, in point order.

    Parameters
    ----------
    study : Study
        The study.
    points : tuple[PointResult, ...]
        One result per evaluated point, sorted by index.
    wall_s : float
        Wall time of the whole study [s].
    workers : int
        Processes that evaluated the points (1: the caller's).
    cancelled : bool
        Whether the study was stopped before every point was evaluated.
    optimization : OptimizationResult | None
        An optimisation's outcome.
    """

    study: Study
    points: tuple[PointResult, ...]
    wall_s: float = 0.0
    workers: int = 1
    cancelled: bool = False
    optimization: OptimizationResult | None = None

    @property
    def n_failed(self) -> int:
        """Points that failed."""
        return sum(1 for p in self.points if not p.ok)

    @property
    def points_per_s(self) -> float:
        """Evaluated points per second of wall time [1/s]."""
        return len(self.points) / self.wall_s if self.wall_s > 0.0 else 0.0

    def summary(self) -> str:
        """One line: points, failures, wall time, rate and workers.

        Returns
        -------
        str
            E.g. ``sweep: 9 points, 0 failed, 0.61 s, 14.8 points/s, 1 worker``.
        """
        workers = f"{self.workers} worker{'s' if self.workers != 1 else ''}"
        done = ", cancelled" if self.cancelled else ""
        return (
            f"{self.study.name}: {len(self.points)} points, {self.n_failed} failed, {self.wall_s:.3g} s, "
            f"{self.points_per_s:.3g} points/s, {workers}{done}"
        )

    def value_columns(self) -> list[str]:
        """The columns of what each point sets: a sensitivity's ``parameter`` and ``value``, else
        the study's fields.

        Returns
        -------
        list[str]
            Their names, in the rows' order.
        """
        if isinstance(self.study.spec, Sensitivity):
            return ["parameter", "value"]
        return list(self.study.columns)

    def _metric_columns(self) -> list[str]:
        names: dict[str, None] = {}
        for p in self.points:
            names |= dict.fromkeys(p.figures)
        return list(names)

    def columns(self) -> list[str]:
        """The columns of :meth:`rows`, in order.

        Returns
        -------
        list[str]
            ``index``, the point's fields, the metrics, the design figures, the stability columns
            (when asked), ``status``, ``error``.
        """
        props = [k for k in PROPERTY_UNITS if any(k in p.properties for p in self.points)]
        stab = [f"{plane}_{c}" for plane in ("horizontal", "vertical") for c in STABILITY_COLUMNS]
        return [
            "index", *self.value_columns(), *self._metric_columns(), *props,
            *(stab if self.study.stability else []), "status", "error",
        ]  # fmt: skip

    def rows(self) -> list[dict[str, Any]]:
        """One row per point (absent values None, list-valued metrics as JSON text).

        Returns
        -------
        list[dict[str, Any]]
            The rows, keyed by :meth:`columns`.
        """
        columns = self.columns()
        return [{c: row.get(c) for c in columns} for row in map(self._row, self.points)]

    def _row(self, p: PointResult) -> dict[str, Any]:
        row: dict[str, Any] = {"index": p.index, "status": p.status, "error": p.error}
        if isinstance(self.study.spec, Sensitivity):
            path, value = next(iter(p.values.items()), ("base", None))
            row |= {"parameter": path, "value": value}
        else:
            row |= p.values
        for name, value in (*p.figures.items(), *p.properties.items()):
            row[name] = json.dumps(json_safe(value)) if isinstance(value, list) else value
        for plane, verdict in (p.stability or {}).items():
            row[f"{plane}_stable"] = verdict["stable"]
            row[f"{plane}_slowest_root_re_per_s"] = verdict["slowest_root_per_s"]["re"]
        return json_safe(row)

    def to_dict(self) -> dict[str, Any]:
        """The JSON of the study's result: its points and the kind's table.

        Returns
        -------
        dict[str, Any]
            ``kind``, ``name``, ``study`` (the document), counts and timing, ``columns``, ``points``
            (``PointResult.to_dict()``), and ``tornado``, ``comparison`` or ``optimization``.
        """
        spec = self.study.spec
        drawn = isinstance(spec, Comparison)
        doc: dict[str, Any] = {
            "kind": self.study.kind,
            "name": self.study.name,
            "study": self.study.document,
            "n_points": len(self.points),
            "n_failed": self.n_failed,
            "wall_s": self.wall_s,
            "points_per_s": self.points_per_s,
            "workers": self.workers,
            "cancelled": self.cancelled,
            "columns": self.columns(),
            "points": [{**p.to_dict(), **({"plot_data": None} if drawn else {})} for p in self.points],
        }
        if isinstance(spec, Sensitivity):
            doc["tornado"] = self.tornado().to_dict()
        elif drawn:
            doc["comparison"] = self.comparison().to_dict()
        elif self.optimization is not None:
            doc["optimization"] = self.optimization.to_dict()
        return json_safe(doc)

    def tornado(self) -> Tornado:
        """A sensitivity study's tornado table (point 0 the base, 2k + 1 and 2k + 2 parameter k).

        Returns
        -------
        Tornado
            The ranked table per metric.
        """
        spec = self.study.spec
        if not isinstance(spec, Sensitivity):
            raise ValueError(f"a {self.study.kind} study has no tornado table")
        by_index = {p.index: p for p in self.points}
        base = by_index.get(0)
        base_metrics = base.metrics if base is not None and base.ok else {}
        if base is not None and base.ok:
            for i, name in enumerate(spec.metrics):
                if name not in base.metrics:
                    known = ", ".join(base.figures)
                    raise DesignError(
                        f"metrics[{i}]", name, f"a metric of the {self.study.maneuver} maneuver ({known})"
                    )
        low, high = {}, {}
        for k, param in enumerate(spec.parameters):
            lo, hi = by_index.get(2 * k + 1), by_index.get(2 * k + 2)
            low[param.path] = lo.metrics if lo is not None else {}
            high[param.path] = hi.metrics if hi is not None else {}
        units = base.units if base is not None else {}
        return tornado(base_metrics, low, high, spec.step_percent, spec.metrics, units, spec.skipped)

    def comparison(self) -> ComparisonTable:
        """A comparison study's table: a row per metric, a column per design, and the runs overlaid.

        Returns
        -------
        ComparisonTable
            The table.
        """
        spec = self.study.spec
        if not isinstance(spec, Comparison):
            raise ValueError(f"a {self.study.kind} study has no comparison table")
        return comparison_table(spec.labels, self.points)

    def plot_data(self, x: str, y: str) -> dict[str, Any]:
        """Metric ``y`` against the field ``x``: a line per value of the other axes (a 2-axis grid: a map).

        Parameters
        ----------
        x : str
            A field the points set (an axis's path).
        y : str
            A metric or design figure.

        Returns
        -------
        dict[str, Any]
            ``x``, ``y``, the unit of y (``units``), ``series`` (``label``, ``x``, ``y`` sorted by x), and
            for a grid of two axes ``grid``: ``x`` (the values of x), ``axis`` (the other axis's path),
            ``axis_values``, and ``values[j][i]``, y at axis_values[j] and x[i].
        """
        fields = list(self.study.columns)
        if x not in fields:
            raise DesignError("x", x, f"one of the study's fields ({', '.join(fields)})")
        known = list(dict.fromkeys([*self._metric_columns(), *PROPERTY_UNITS]))
        if y not in known:
            raise DesignError("y", y, f"a metric of the runs ({', '.join(known)})")
        others = [f for f in fields if f != x]
        groups: dict[tuple[Any, ...], list[tuple[Any, Any]]] = {}
        for p in self.points:
            key = tuple(p.values.get(f) for f in others)
            groups.setdefault(key, []).append((p.values.get(x), p.value_of(y) if p.ok else None))
        series = []
        for key, pairs in groups.items():
            pairs.sort(key=lambda pair: pair[0])
            label = ", ".join(
                f"{f} = {v:g}" if isinstance(v, float) else f"{f} = {v}"
                for f, v in zip(others, key, strict=True)
            )
            series.append({"label": label, "x": [a for a, _ in pairs], "y": [b for _, b in pairs]})
        units = next((p.units for p in self.points if p.ok), {})
        out: dict[str, Any] = {
            "x": x,
            "y": y,
            "units": {"y": units.get(y, PROPERTY_UNITS.get(y, "-"))},
            "series": series,
        }
        spec = self.study.spec
        if isinstance(spec, Sweep) and spec.mode == "grid" and len(fields) == 2:
            other = others[0]
            xs = sorted({p.values[x] for p in self.points})
            ys = sorted({p.values[other] for p in self.points})
            cell = {
                (p.values.get(x), p.values.get(other)): (p.value_of(y) if p.ok else None) for p in self.points
            }
            out["grid"] = {
                "x": xs,
                "axis": other,
                "axis_values": ys,
                "values": [[cell.get((a, b)) for a in xs] for b in ys],
            }
        return json_safe(out)
