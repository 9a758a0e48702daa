"""Evaluating a study's points in the calling process: ``evaluate_points`` and :class:`PointResult`.

Each point's scenario is the base with the point's values set, validated as any scenario; its
design's derivatives and vehicle model are computed once per distinct design in this process
(an LRU cache keyed by the canonical JSON of the design document) and the compiled kernel is
reused. A run's trajectory is not built unless the study keeps trajectories (then kept as its
compact npz bytes) or draws runs (a comparison's plot data): the metrics read only the columns they
need from the kernel's rows (``simulation.runner.RunColumns``). A point that cannot be evaluated
(an invalid value, a run that diverges or surfaces) is a failed point with the message; it never
raises.

The one call into the simulation and the metrics is :func:`_run_point`.
"""

from __future__ import annotations

import base64
import functools
import json
import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from auvsim_core.errors import AuvsimError, SimulationCancelled
from auvsim_core.explore.specs import Point
from auvsim_core.explore.study import Study

if TYPE_CHECKING:
    from auvsim_core.design import Design
    from auvsim_core.dynamics.model import VehicleModel
    from auvsim_core.hydro.derivatives import Derivatives
    from auvsim_core.maneuvers.scenario import Scenario
    from auvsim_core.simulation.result import SimulationResult

CACHE_DESIGNS = 64
"""Distinct designs whose derivatives and models a process keeps (least recently used dropped)."""

OK, FAILED = "ok", "failed"

PROPERTY_UNITS = {
    "fin_area_m2": "m^2",
    "mass_kg": "kg",
    "weight_n": "N",
    "buoyancy_n": "N",
    "net_buoyancy_n": "N",
}
"""The design figures of every point: total fin planform area (two rudders and two stern planes),
mass, weight W = m g, buoyancy B = ρ g ∇ and B − W (``auvsim_core/mass.py``)."""

CANCEL_WITHIN_RUN_STEPS = 200_000
"""Runs longer than this many steps (about 0.3 s) also ask ``should_cancel`` during the run (about
every 1 % of it); shorter ones only between points, which spares the run its chunking."""

Progress = Callable[[int, int], None]
"""``progress(done, total)``: points evaluated so far, of how many."""


@dataclass(frozen=True)
class PointResult:
    """The outcome of one point.

    Parameters
    ----------
    index : int
        The point's index in its study.
    values : dict[str, Any]
        The values the point set, ``{path: value}`` (``{"design": label}`` in a comparison).
    status : str
        ``ok`` or ``failed``.
    metrics : dict[str, Any]
        The run's maneuver metrics, as ``Metrics.to_dict()`` (``maneuver``, each metric, ``undefined``);
        empty when the point failed.
    error : str | None
        Why the point failed.
    stability : dict[str, Any] | None
        When the study asks: per plane ``stable``, ``marginal``, ``verdict`` and the slowest root
        ``slowest_root_per_s`` {re, im} [1/s] of the straight run at the scenario's speed.
    properties : dict[str, float]
        The design figures of :data:`PROPERTY_UNITS` (empty when the design is invalid).
    trajectory : bytes | None
        The run's trajectory as ``export.trajectory.to_npz_bytes``, when the study keeps trajectories.
    plot_data : dict[str, Any] | None
        The run's downsampled plot series, when the study draws runs.
    elapsed_s : float
        Wall time of the point [s].
    metric_units : dict[str, str]
        The unit of each metric, from the run's ``Metrics.units``.
    """

    index: int
    values: dict[str, Any]
    status: str
    metrics: dict[str, Any] = field(default_factory=dict)
    error: str | None = None
    stability: dict[str, Any] | None = None
    properties: dict[str, float] = field(default_factory=dict)
    trajectory: bytes | None = None
    plot_data: dict[str, Any] | None = None
    elapsed_s: float = 0.0
    metric_units: dict[str, str] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """True when the point was evaluated."""
        return self.status == OK

    @property
    def figures(self) -> dict[str, Any]:
        """The metrics alone (no ``maneuver``, no ``undefined``)."""
        return {k: v for k, v in self.metrics.items() if k not in ("maneuver", "undefined")}

    @property
    def units(self) -> dict[str, str]:
        """The unit of each metric and design figure: the run's ``Metrics.units``, or, for a point
        read back from storage without them, the metrics' own naming rules (``Metrics.units``)."""
        from auvsim_core.metrics.common import Metrics

        metric_units = self.metric_units or Metrics(self.metrics).units
        return metric_units | {k: PROPERTY_UNITS[k] for k in self.properties}

    def value_of(self, name: str) -> Any:
        """The metric or design figure ``name`` (None when absent or undefined).

        Parameters
        ----------
        name : str
            A metric name (``tactical_diameter_m``) or a design figure (``fin_area_m2``).

        Returns
        -------
        Any
            Its value.
        """
        return self.metrics.get(name, self.properties.get(name))

    def to_dict(self) -> dict[str, Any]:
        """The JSON of the point (NaN as null; the trajectory as base64 text of its npz bytes).

        Returns
        -------
        dict[str, Any]
            Keys ``index``, ``values``, ``status``, ``metrics``, ``units``, ``error``, ``stability``,
            ``properties``, ``trajectory``, ``plot_data``, ``elapsed_s``.
        """
        doc = {
            "index": self.index,
            "values": self.values,
            "status": self.status,
            "metrics": self.metrics,
            "units": self.units,
            "error": self.error,
            "stability": self.stability,
            "properties": self.properties,
            "trajectory": None if self.trajectory is None else base64.b64encode(self.trajectory).decode(),
            "plot_data": self.plot_data,
            "elapsed_s": self.elapsed_s,
        }
        return json_safe(doc)

    @classmethod
    def from_dict(cls, doc: Mapping[str, Any]) -> PointResult:
        """The point of :meth:`to_dict`'s JSON (as a store gives it back).

        Parameters
        ----------
        doc : Mapping[str, Any]
            A document of :meth:`to_dict`.

        Returns
        -------
        PointResult
            The point.
        """
        blob = doc.get("trajectory")
        return cls(
            index=int(doc["index"]),
            values=dict(doc["values"]),
            status=str(doc["status"]),
            metrics=dict(doc.get("metrics") or {}),
            error=doc.get("error"),
            stability=doc.get("stability"),
            properties=dict(doc.get("properties") or {}),
            trajectory=None if blob is None else base64.b64decode(blob),
            plot_data=doc.get("plot_data"),
            elapsed_s=float(doc.get("elapsed_s") or 0.0),
            metric_units={k: v for k, v in (doc.get("units") or {}).items() if k not in PROPERTY_UNITS},
        )


def evaluate_points(
    study: Study,
    points: Sequence[Point],
    should_cancel: Callable[[], bool] | None = None,
    progress: Progress | None = None,
) -> list[PointResult]:
    """Evaluate ``points`` of ``study`` here, one after the other (a failed point is a result, not a raise).

    Parameters
    ----------
    study : Study
        The study the points belong to (``parse_study``).
    points : Sequence[Point]
        ``(index, assignments)`` pairs, e.g. a chunk of ``study.points()``.
    should_cancel : Callable[[], bool] | None
        Asked before each point (and during runs longer than :data:`CANCEL_WITHIN_RUN_STEPS`
        steps, about every 1 % of them); True stops.
    progress : Callable[[int, int], None] | None
        Told ``(done, len(points))`` after each point.

    Returns
    -------
    list[PointResult]
        One result per point, in the order of ``points``; when cancelled, those finished before.

    Examples
    --------
    >>> from auvsim_core.explore import parse_study
    >>> study = parse_study({"scenario": {"design": "fig5-myring", "duration_s": 40,
    ...     "maneuver": {"type": "turning", "rudder_deg": 15}},
    ...     "axes": [{"path": "maneuver.rudder_deg", "values": [10, 15, 20]}]}, "sweep")
    >>> for r in evaluate_points(study, study.points()):
    ...     print(r.index, r.status, r.error or round(r.metrics["tactical_diameter_m"], 2))
    0 ok 20.15
    1 ok 13.89
    2 failed maneuver.rudder_deg = 20.0: must be within ±15 deg (the design's fins.max_deflection_deg)
    """
    results: list[PointResult] = []
    for point in points:
        if should_cancel is not None and should_cancel():
            break
        try:
            results.append(_evaluate(study, point, should_cancel))
        except SimulationCancelled:
            break
        if progress is not None:
            progress(len(results), len(points))
    return results


def _evaluate(study: Study, point: Point, should_cancel: Callable[[], bool] | None) -> PointResult:
    from auvsim_core.maneuvers.scenario import parse_scenario

    began = time.perf_counter()
    values = dict(point.assignments)
    stability: dict[str, Any] | None = None
    properties: dict[str, float] = {}
    try:
        scenario = parse_scenario(study.scenario_document(point.assignments))
        key = canonical(scenario.design.document)
        design, derivatives = _derivatives(key)
        properties = _properties(design, derivatives)
        if study.stability:
            stability = _stability(key, scenario.speed_m_s)
        run, trajectory, plot = _run_point(
            scenario,
            _model(key, scenario.cross_flow),
            keep_trajectory=study.keep_trajectories,
            plot_points=study.plot_points,
            should_cancel=should_cancel if scenario.n_steps > CANCEL_WITHIN_RUN_STEPS else None,
        )
    except SimulationCancelled:
        raise
    except AuvsimError as exc:
        error = str(exc)
    except Exception as exc:  # a point never takes its chunk down; the type says it is a bug
        error = f"internal error ({type(exc).__name__}): {exc}"
    else:
        if run.stop_reason is None:
            return PointResult(
                point.index, values, OK, dict(run.metrics), None, stability, properties,
                trajectory, plot, time.perf_counter() - began, run.metrics.units,
            )  # fmt: skip
        error = f"{run.stop_reason}, at t = {run.stop_time_s:.6g} s"
    return PointResult(
        point.index, values, FAILED, {}, error, stability, properties, elapsed_s=time.perf_counter() - began
    )


def _run_point(
    scenario: Scenario,
    model: VehicleModel,
    *,
    keep_trajectory: bool = False,
    plot_points: int = 0,
    should_cancel: Callable[[], bool] | None = None,
) -> tuple[SimulationResult, bytes | None, dict[str, Any] | None]:
    """The run and its metrics (``simulation.measure``, as ``api.simulate``), with the kept
    trajectory's bytes and the plot data when the study asks for them (else never built)."""
    from auvsim_core.export.trajectory import to_npz_bytes
    from auvsim_core.simulation.measure import measure

    result = measure(scenario, model=model, should_cancel=should_cancel)
    trajectory = to_npz_bytes(result.trajectory) if keep_trajectory else None
    return result, trajectory, result.plot_data(plot_points) if plot_points else None


def warm_up(study: Study) -> None:
    """Load the compiled kernel and the base design's model in this process (a worker's first act).

    Parameters
    ----------
    study : Study
        Its base scenario is run for a few steps; a failure there is left to the points to report.
    """
    from auvsim_core.maneuvers.scenario import parse_scenario

    try:
        scenario = parse_scenario({**study.base_document(), "duration_s": 0.05, "output_every": 1})
        key = canonical(scenario.design.document)
        _run_point(scenario, _model(key, scenario.cross_flow))
    except AuvsimError:
        pass


def canonical(doc: Any) -> str:
    """The canonical JSON of a document (sorted keys, no spaces): the cache key of a design.

    Parameters
    ----------
    doc : Any
        A JSON-able document.

    Returns
    -------
    str
        Its canonical text.
    """
    return json.dumps(doc, sort_keys=True, separators=(",", ":"), allow_nan=False)


@functools.lru_cache(maxsize=CACHE_DESIGNS)
def _derivatives(design_json: str) -> tuple[Design, Derivatives]:
    from auvsim_core.design import parse_design
    from auvsim_core.hydro.derivatives import estimate_derivatives

    design = parse_design(json.loads(design_json))
    return design, estimate_derivatives(design)


@functools.lru_cache(maxsize=CACHE_DESIGNS)
def _model(design_json: str, cross_flow: str) -> VehicleModel:
    from auvsim_core.dynamics.model import VehicleModel

    design, derivatives = _derivatives(design_json)
    return VehicleModel.from_derivatives(derivatives, design, cross_flow)


@functools.lru_cache(maxsize=CACHE_DESIGNS)
def _stability(design_json: str, speed_m_s: float) -> dict[str, Any]:
    import numpy as np

    from auvsim_core.stability import stability

    design, derivatives = _derivatives(design_json)
    result = stability(derivatives, design, speed_m_s)
    out = {}
    for plane in (result.horizontal, result.vertical):
        slowest = plane.eigenvalues[int(np.argmax(plane.eigenvalues.real))]
        out[plane.plane] = {
            "stable": plane.stable,
            "marginal": plane.marginal,
            "verdict": plane.verdict,
            "slowest_root_per_s": {"re": float(slowest.real), "im": float(slowest.imag)},
        }
    return out


def _properties(design: Design, derivatives: Derivatives) -> dict[str, float]:
    mp = derivatives.mass_properties
    area = 2.0 * sum(f.area_m2 for f in (design.fins.rudder, design.fins.stern_plane) if f is not None)
    return {
        "fin_area_m2": area,
        "mass_kg": mp.mass_kg,
        "weight_n": mp.weight_n,
        "buoyancy_n": mp.buoyancy_n,
        "net_buoyancy_n": mp.buoyancy_n - mp.weight_n,
    }


def json_safe(value: Any) -> Any:
    """``value`` with NaN and infinities as None, tuples as lists, numpy scalars as Python numbers.

    Parameters
    ----------
    value : Any
        A JSON-like value.

    Returns
    -------
    Any
        A value ``json.dumps(..., allow_nan=False)`` accepts.
    """
    if isinstance(value, Mapping):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str | int):
        return value
    if hasattr(value, "item"):  # a numpy scalar
        value = value.item()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    return value
