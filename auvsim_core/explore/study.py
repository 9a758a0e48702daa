"""Study documents (issue 11) read into a :class:`Study`: one base scenario and what varies around it.

Four kinds share the document's ``scenario`` (a scenario document as ``parse_scenario`` reads it,
or a shipped scenario's name; its ``design`` inline or a shipped design's name) and the engine:

- ``sweep``: ``axes`` of ``{"path", "values"}`` or ``{"path", "start", "stop", "num"}``, crossed
  (``mode: grid``), zipped (``list``) or sampled (``lhs``: ``{"path", "start", "stop"}``, ``samples``
  points from ``seed``); ``stability`` adds the straight-run verdicts, ``keep_trajectories`` the runs.
- ``sensitivity``: each of ``parameters`` (paths, or ``"derivatives"``: every non-zero derivative of
  the base design, perturbed through ``design.derivatives_override.NAME``) at × (1 − p) and × (1 + p),
  p = ``step_percent`` / 100, after the base; ``metrics`` (default: the maneuver's main ones).
- ``comparison``: the scenario once for each of ``designs`` (documents or shipped names, 2 to 20),
  named by ``labels``; the scenario's own design is replaced.
- ``optimization``: ``variables`` (``{"path", "lower", "upper"}``), an ``objective``
  (``{"metric", "sense": "min" | "max"}``), ``constraints`` (``stable``, ``buoyancy``, ``metric``,
  ``fin_area``), ``max_evaluations``, ``popsize`` and ``seed`` (``explore/optimize.py``).

Paths are those of ``explore/paths.py``. Every error is a :class:`DesignError` naming the field of
the study document (``axes[1].path``, ``scenario.design.hull.length_m``).
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from auvsim_core import library
from auvsim_core.errors import DesignError
from auvsim_core.explore import paths
from auvsim_core.explore.sampling import MAX_POINTS, MODES, Axis, count, linspace, sample
from auvsim_core.sname import NAMES
from auvsim_core.validate import check_number, choice, integer, join, number, number_list, text

KINDS = ("sweep", "sensitivity", "comparison", "optimization")
MAX_AXES = 8
MAX_DESIGNS = 20
MAX_VARIABLES = 10
PLOT_POINTS = 500
"""Rows of each run's plot data in a comparison (downsampled)."""

MAIN_METRICS: dict[str, tuple[str, ...]] = {
    "turning": ("tactical_diameter_m", "advance_m", "transfer_m", "steady_turning_diameter_m",
                "speed_loss_fraction"),
    "helical": ("helix_diameter_m", "helix_pitch_m", "descent_rate_m_s"),
    "depth_change": ("rise_time_s", "overshoot_m", "settling_time_s", "max_pitch_deg"),
    "zigzag": ("first_overshoot_deg", "second_overshoot_deg", "period_s"),
    "straight": ("mean_speed_m_s", "depth_drift_m", "heading_drift_deg"),
    "schedule": ("mean_speed_m_s", "depth_drift_m", "heading_drift_deg"),
}  # fmt: skip
"""A sensitivity's default metrics, by maneuver type."""

MIRRORED = (("Yrdot", "Nvdot"), ("Zqdot", "Mwdot"))
"""Derivatives that are one by reciprocity (M_A symmetric): perturbed together, as the first name."""

OVERRIDE_PREFIX = "design.derivatives_override."

CONSTRAINT_KINDS = ("stable", "buoyancy", "metric", "fin_area")
PLANES = ("horizontal", "vertical")
SENSES = ("min", "max")

_COMMON = ("kind", "name", "description", "scenario")
_OPTIONS = ("stability", "keep_trajectories")
KEYS: dict[str, tuple[str, ...]] = {
    "sweep": (*_COMMON, "axes", "mode", "samples", "seed", *_OPTIONS),
    "sensitivity": (*_COMMON, "parameters", "step_percent", "metrics", *_OPTIONS),
    "comparison": (*_COMMON, "designs", "labels", *_OPTIONS),
    "optimization": (*_COMMON, "variables", "objective", "constraints", "max_evaluations", "popsize", "seed"),
}
"""The keys each kind of study document may have."""


@dataclass(frozen=True)
class Point:
    """One point of a study: its index and the values it sets, ``{path: value}``.

    Parameters
    ----------
    index : int
        Position in the study (0-based; an optimisation numbers its evaluations in order).
    assignments : dict[str, Any]
        The fields set on the base scenario (a comparison sets ``{"design": label}``).
    """

    index: int
    assignments: dict[str, Any]


@dataclass(frozen=True)
class Sweep:
    """A sweep's axes and how they combine (``explore/sampling.py``).

    Parameters
    ----------
    axes : tuple[Axis, ...]
        The swept fields.
    mode : str
        ``grid``, ``list`` or ``lhs``.
    samples : int
        Points of an LHS.
    seed : int
        Seed of the LHS.
    """

    axes: tuple[Axis, ...]
    mode: str = "grid"
    samples: int = 100
    seed: int = 0

    def points(self) -> list[Point]:
        """The sweep's points, in a fixed order.

        Returns
        -------
        list[Point]
            One point per combination of axis values.
        """
        rows = sample(self.axes, self.mode, self.samples, self.seed)
        paths_ = [a.path for a in self.axes]
        return [
            Point(i, {p: float(v) for p, v in zip(paths_, row, strict=True)}) for i, row in enumerate(rows)
        ]


@dataclass(frozen=True)
class Parameter:
    """One perturbed field of a sensitivity study.

    Parameters
    ----------
    path : str
        The field's path.
    base_value : float
        Its value in the base scenario [the field's unit].
    linked : tuple[str, ...]
        Further paths set to the same value (the mirror of a reciprocal added-mass derivative).
    """

    path: str
    base_value: float
    linked: tuple[str, ...] = ()


@dataclass(frozen=True)
class Sensitivity:
    """A one-at-a-time sensitivity: the base, then each parameter at × (1 − p) and × (1 + p).

    Parameters
    ----------
    parameters : tuple[Parameter, ...]
        The perturbed fields.
    step_percent : float
        p in percent [%].
    metrics : tuple[str, ...]
        The metrics of the tornado table.
    skipped : dict[str, str]
        Parameters left out, with why (zero in the base, mirrored).
    """

    parameters: tuple[Parameter, ...]
    step_percent: float
    metrics: tuple[str, ...]
    skipped: dict[str, str] = field(default_factory=dict)

    def points(self) -> list[Point]:
        """Point 0 is the base; point 2k + 1 parameter k low, point 2k + 2 parameter k high.

        Returns
        -------
        list[Point]
            1 + 2 × (number of parameters) points.
        """
        p = self.step_percent / 100.0
        out = [Point(0, {})]
        for param in self.parameters:
            for factor in (1.0 - p, 1.0 + p):
                value = param.base_value * factor
                out.append(Point(len(out), {path: value for path in (param.path, *param.linked)}))
        return out


@dataclass(frozen=True)
class Comparison:
    """Designs run through the same scenario.

    Parameters
    ----------
    labels : tuple[str, ...]
        A unique label per design.
    designs : tuple[dict[str, Any], ...]
        The design documents.
    """

    labels: tuple[str, ...]
    designs: tuple[dict[str, Any], ...]

    def points(self) -> list[Point]:
        """One point per design, ``{"design": label}``.

        Returns
        -------
        list[Point]
            The points, in the order of ``designs``.
        """
        return [Point(i, {"design": label}) for i, label in enumerate(self.labels)]


@dataclass(frozen=True)
class Variable:
    """A design variable of an optimisation and its bounds.

    Parameters
    ----------
    path : str
        The field's path.
    lower : float
        Lower bound [the field's unit].
    upper : float
        Upper bound [the field's unit].
    """

    path: str
    lower: float
    upper: float


@dataclass(frozen=True)
class Objective:
    """The metric an optimisation minimises or maximises.

    Parameters
    ----------
    metric : str
        A metric name of the scenario's maneuver (``tactical_diameter_m``, …).
    sense : str
        ``min`` or ``max``.
    """

    metric: str
    sense: str = "min"


@dataclass(frozen=True)
class Constraint:
    """One constraint of an optimisation (``explore/optimize.py`` says how each is measured).

    Parameters
    ----------
    kind : str
        ``stable``, ``buoyancy``, ``metric`` or ``fin_area``.
    planes : tuple[str, ...]
        ``stable``: the planes that must be stable (default both).
    tolerance_n : float
        ``buoyancy``: the largest |B − W| [N].
    metric : str
        ``metric``: the metric's name.
    min, max : float | None
        ``metric``: its bounds [the metric's unit]; ``fin_area``: ``max`` is the largest total [m²].
    """

    kind: str
    planes: tuple[str, ...] = PLANES
    tolerance_n: float = 5.0
    metric: str = ""
    min: float | None = None
    max: float | None = None


@dataclass(frozen=True)
class Optimization:
    """A bounded optimisation by differential evolution (``explore/optimize.py``).

    Parameters
    ----------
    variables : tuple[Variable, ...]
        The design variables.
    objective : Objective
        What to minimise or maximise.
    constraints : tuple[Constraint, ...]
        What a feasible point satisfies.
    max_evaluations : int
        The budget of evaluated points.
    popsize : int
        scipy's population multiplier: a generation has max(5, popsize × variables) points.
    seed : int
        The generator's seed.
    x0 : tuple[float, ...] | None
        The base scenario's values of the variables (None when one is unknown or out of bounds).
    """

    variables: tuple[Variable, ...]
    objective: Objective
    constraints: tuple[Constraint, ...]
    max_evaluations: int = 300
    popsize: int = 10
    seed: int = 0
    x0: tuple[float, ...] | None = None

    @property
    def population(self) -> int:
        """Points per generation, max(5, popsize × variables) (scipy's rule)."""
        return max(5, self.popsize * len(self.variables))


Spec = Sweep | Sensitivity | Comparison | Optimization


@dataclass(frozen=True, eq=False)
class Study:
    """A validated study: the base scenario, the kind's specification and the evaluation options.

    Parameters
    ----------
    kind : str
        ``sweep``, ``sensitivity``, ``comparison`` or ``optimization``.
    name : str
        The study's name.
    scenario : dict[str, Any]
        The base scenario document, its design inline (``design_patch`` applied).
    spec : Sweep | Sensitivity | Comparison | Optimization
        What varies.
    stability : bool
        Whether each point carries the straight-run stability verdicts.
    keep_trajectories : bool
        Whether each point keeps its trajectory (compact npz bytes).
    plot_points : int
        Rows of each point's plot data (0: none; a comparison's runs are overlaid).
    document : dict[str, Any]
        The study document as given.
    """

    kind: str
    name: str
    scenario: dict[str, Any]
    spec: Spec
    stability: bool = False
    keep_trajectories: bool = False
    plot_points: int = 0
    document: dict[str, Any] = field(default_factory=dict)

    @property
    def maneuver(self) -> str:
        """The maneuver type of the base scenario (one per study)."""
        return str(self.scenario["maneuver"]["type"])

    @property
    def columns(self) -> tuple[str, ...]:
        """The fields a point may set, in order (``design`` for a comparison)."""
        spec = self.spec
        if isinstance(spec, Sweep):
            return tuple(a.path for a in spec.axes)
        if isinstance(spec, Sensitivity):
            return tuple(path for p in spec.parameters for path in (p.path, *p.linked))
        if isinstance(spec, Comparison):
            return ("design",)
        return tuple(v.path for v in spec.variables)

    def base_document(self) -> dict[str, Any]:
        """The base scenario document with a design (a comparison's: its first design).

        Returns
        -------
        dict[str, Any]
            A new scenario document.
        """
        if isinstance(self.spec, Comparison):
            return self.scenario_document({"design": self.spec.labels[0]})
        return copy.deepcopy(self.scenario)

    def points(self) -> list[Point]:
        """The study's points (sweep, sensitivity, comparison), deterministic.

        Returns
        -------
        list[Point]
            ``(index, assignments)`` pairs in index order. An optimisation has none up front: each
            generation follows from the last (:func:`auvsim_core.explore.optimize.optimize`).
        """
        if isinstance(self.spec, Optimization):
            raise ValueError(
                "an optimisation's points come from optimize(): each generation follows the last"
            )
        return self.spec.points()

    def scenario_document(self, assignments: Mapping[str, Any]) -> dict[str, Any]:
        """The scenario document of a point: the base with ``assignments`` set.

        Parameters
        ----------
        assignments : Mapping[str, Any]
            ``{path: value}``, or ``{"design": label}`` in a comparison.

        Returns
        -------
        dict[str, Any]
            A new scenario document.
        """
        if isinstance(self.spec, Comparison):
            doc = copy.deepcopy(self.scenario)
            doc["design"] = copy.deepcopy(self.spec.designs[self.spec.labels.index(assignments["design"])])
            return doc
        return paths.with_values(self.scenario, assignments)


def parse_study(doc: Any, kind: str) -> Study:
    """Validate a study document of ``kind`` and return the :class:`Study` it describes.

    Parameters
    ----------
    doc : Any
        The study document (JSON object), see the module's docstring and docs/exploration.md.
    kind : str
        ``sweep``, ``sensitivity``, ``comparison`` or ``optimization``.

    Returns
    -------
    Study
        The validated study; :class:`DesignError` names the first bad field otherwise.

    Examples
    --------
    >>> study = parse_study({"scenario": "turning", "axes": [
    ...     {"path": "maneuver.rudder_deg", "start": 5, "stop": 15, "num": 3}]}, "sweep")
    >>> [p.assignments for p in study.points()]
    [{'maneuver.rudder_deg': 5.0}, {'maneuver.rudder_deg': 10.0}, {'maneuver.rudder_deg': 15.0}]
    """
    if kind not in KINDS:
        raise DesignError("kind", kind, f"one of {', '.join(KINDS)}")
    if not isinstance(doc, Mapping):
        raise DesignError("study", type(doc).__name__, "a JSON object")
    given = doc.get("kind", kind)
    if given != kind:
        raise DesignError("kind", given, f"{kind} (the document is read as a {kind} study)")
    for key in doc:
        if key not in KEYS[kind]:
            shown = (
                doc[key]
                if paths.is_number(doc[key]) or isinstance(doc[key], str)
                else type(doc[key]).__name__
            )
            raise DesignError(str(key), shown, f"a key of a {kind} study ({', '.join(KEYS[kind])})")
    name = text(doc, "name", default=kind)
    options: dict[str, Any] = {
        "stability": _flag(doc, "stability"),
        "keep_trajectories": _flag(doc, "keep_trajectories"),
    }
    spec: Spec
    if kind == "comparison":  # the designs replace the scenario's, its design_patch applied to each
        scenario = _scenario_document(doc.get("scenario"))
        scenario.pop("design", None)
        spec = _comparison(doc, scenario.pop("design_patch", None))
        _check_scenario({**scenario, "design": spec.designs[0]}, "scenario")
        options["plot_points"] = PLOT_POINTS
        return Study(kind=kind, name=name, scenario=scenario, spec=spec, document=dict(doc), **options)
    raw, normalised = _base_scenario(doc.get("scenario"))
    if kind == "sweep":
        spec = _sweep(doc, raw, normalised)
    elif kind == "sensitivity":
        spec = _sensitivity(doc, raw, normalised)
    else:
        spec = _optimization(doc, raw, normalised)
        options["stability"] = any(c.kind == "stable" for c in spec.constraints)
    return Study(kind=kind, name=name, scenario=raw, spec=spec, document=dict(doc), **options)


def _scenario_document(value: Any) -> dict[str, Any]:
    """A copy of the study's scenario document, or of the shipped scenario of that name."""
    if isinstance(value, str):
        if value not in library.names("scenarios"):
            known = ", ".join(library.names("scenarios"))
            raise DesignError("scenario", value, f"a scenario object or a shipped scenario name ({known})")
        value = library.load("scenarios", value)
    if not isinstance(value, Mapping):
        raise DesignError("scenario", value, "a scenario object or the name of a shipped scenario")
    return copy.deepcopy(dict(value))


def _base_scenario(value: Any) -> tuple[dict[str, Any], dict[str, Any]]:
    """(raw, normalised): the scenario with its design inline, and its normalised form (no design)."""
    raw = _scenario_document(value)
    raw["design"] = _design_document(raw.get("design"), "scenario.design", raw.pop("design_patch", None))
    scenario = _check_scenario(raw, "scenario")
    normalised = {key: value for key, value in scenario.to_dict().items() if key != "design"}
    return raw, normalised


def _design_document(value: Any, field_: str, patch: Any = None) -> dict[str, Any]:
    """A design document, or the shipped design of that name, with the scenario's ``design_patch``."""
    if isinstance(value, str):
        if value not in library.names("designs"):
            known = ", ".join(library.names("designs"))
            raise DesignError(field_, value, f"a design object or a shipped design name ({known})")
        value = library.load("designs", value)
    if not isinstance(value, Mapping):
        raise DesignError(field_, value, "a design object or the name of a shipped design")
    if patch is None:
        return copy.deepcopy(dict(value))
    from auvsim_core.maneuvers.scenario import merge_patch

    if not isinstance(patch, Mapping):
        raise DesignError("scenario.design_patch", patch, "an object (a JSON merge patch of the design)")
    return copy.deepcopy(dict(merge_patch(value, patch)))


def _check_scenario(doc: Mapping[str, Any], where: str) -> Any:
    """The parsed scenario; its errors name the field from the study's root."""
    from auvsim_core.maneuvers.scenario import parse_scenario

    try:
        return parse_scenario(doc)
    except DesignError as exc:
        raise DesignError(f"{where}.{exc.field}", exc.value, exc.allowed) from None


def _flag(doc: Mapping[str, Any], key: str) -> bool:
    value = doc.get(key, False)
    if not isinstance(value, bool):
        raise DesignError(key, value, "true or false")
    return value


def _items(doc: Mapping[str, Any], key: str, lo: int, hi: int, what: str) -> list[Any]:
    value = doc.get(key)
    if not isinstance(value, list) or not lo <= len(value) <= hi:
        shown = f"<{len(value)} items>" if isinstance(value, list) else value
        raise DesignError(key, shown, f"a list of {lo} to {hi} {what}")
    return value


def _object(value: Any, field_: str, keys: Sequence[str]) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise DesignError(field_, value, f"an object with {', '.join(keys)}")
    for key in value:
        if key not in keys:
            raise DesignError(join(field_, str(key)), value[key], f"absent (the keys are {', '.join(keys)})")
    return value


def _unique(paths_: Sequence[str], field_: str) -> None:
    for i, path in enumerate(paths_):
        if path in paths_[:i]:
            raise DesignError(f"{field_}[{i}].path", path, "a path not given before (each field varies once)")


def _sweep(doc: Mapping[str, Any], raw: dict[str, Any], normalised: dict[str, Any]) -> Sweep:
    mode = choice(doc, "mode", MODES, default="grid")
    samples = integer(doc, "samples", default=100, ge=1, le=MAX_POINTS)
    seed = integer(doc, "seed", default=0, ge=0, le=2**32 - 1)
    axes = [
        _axis(a, f"axes[{i}]", mode, raw, normalised)
        for i, a in enumerate(_items(doc, "axes", 1, MAX_AXES, "axes"))
    ]
    _unique([a.path for a in axes], "axes")
    if mode == "list":
        for i, axis in enumerate(axes[1:], 1):
            if len(axis.values) != len(axes[0].values):
                raise DesignError(
                    f"axes[{i}].values", f"<{len(axis.values)} values>",
                    f"as many values as axes[0] ({len(axes[0].values)}): list mode zips the axes",
                )  # fmt: skip
    n = count(axes, mode, samples)
    if n > MAX_POINTS:
        sizes = " × ".join(str(len(a.values)) for a in axes)
        raise DesignError("axes", f"{n} points", f"at most {MAX_POINTS} points (the grid is {sizes} = {n})")
    return Sweep(tuple(axes), mode, samples, seed)


def _axis(value: Any, field_: str, mode: str, raw: dict[str, Any], normalised: dict[str, Any]) -> Axis:
    axis = _object(value, field_, ("path", "values", "start", "stop", "num"))
    path = paths.check_path(join(field_, "path"), axis.get("path"), raw, normalised)
    if mode == "lhs":
        if "values" in axis or "num" in axis:
            key = "values" if "values" in axis else "num"
            raise DesignError(
                join(field_, key), axis[key], "absent: an lhs axis is a range {path, start, stop}"
            )
        start, stop = number(axis, "start", field_), number(axis, "stop", field_)
        if not stop > start:
            raise DesignError(
                join(field_, "stop"), stop, f"> start ({start:g}): the range the samples stratify"
            )
        return Axis(path, (), start, stop)
    if "values" in axis:
        for key in ("start", "stop", "num"):
            if key in axis:
                raise DesignError(join(field_, key), axis[key], "absent when values are given")
        return Axis(path, tuple(number_list(axis, "values", field_, max_length=MAX_POINTS)))
    if "start" not in axis:
        raise DesignError(join(field_, "values"), None, "a list of numbers, or start, stop and num")
    start, stop = number(axis, "start", field_), number(axis, "stop", field_)
    num = integer(axis, "num", field_, ge=1, le=MAX_POINTS)
    return Axis(path, linspace(start, stop, num), start, stop)


def _base_value(path: str, raw: Mapping[str, Any], normalised: Mapping[str, Any]) -> float | None:
    """The base scenario's value of ``path`` (None: an override the design does not give)."""
    parts = paths.split(path)
    for view in (raw, normalised):
        value, depth = paths.lookup(view, parts)
        if depth == len(parts) and paths.is_number(value):
            return float(value)
    return None


def _sensitivity(doc: Mapping[str, Any], raw: dict[str, Any], normalised: dict[str, Any]) -> Sensitivity:
    step = number(doc, "step_percent", default=10.0, gt=0.0, lt=100.0)
    maneuver = str(normalised["maneuver"]["type"])
    given = _items(doc, "parameters", 1, 200, 'paths (or "derivatives")')
    parameters: list[Parameter] = []
    skipped: dict[str, str] = {}
    integrated = _integrated_terms(normalised["cross_flow"])
    mirror, second = dict(MIRRORED), {b: a for a, b in MIRRORED}
    for i, entry in enumerate(given):
        if entry == "derivatives":
            found, why = _derivative_parameters(raw, integrated)
            parameters += [p for p in found if p.path not in {q.path for q in parameters}]
            skipped |= why
            continue
        path = paths.check_path(f"parameters[{i}]", entry, raw, normalised)
        if path in {p.path for p in parameters}:
            raise DesignError(f"parameters[{i}]", path, "a path not given before")
        name = path.removeprefix(OVERRIDE_PREFIX) if path.startswith(OVERRIDE_PREFIX) else ""
        if name in second:
            raise DesignError(
                f"parameters[{i}]",
                path,
                f"{OVERRIDE_PREFIX}{second[name]} (M_A is symmetric: {name} moves with it)",
            )
        if name in integrated:
            skipped[path] = integrated[name]
            continue
        base = _base_value(path, raw, normalised)
        if base is None:  # an override the design does not give: the estimated value
            base = _derivative_values(raw)[name]
        if base == 0.0:
            skipped[path] = "zero in the base: a relative step does not move it"
            continue
        linked = (OVERRIDE_PREFIX + mirror[name],) if name in mirror else ()
        parameters.append(Parameter(path, base, linked))
    if "metrics" in doc:
        metrics = _items(doc, "metrics", 1, 100, "metric names")
        for i, m in enumerate(metrics):
            if not isinstance(m, str) or not m:
                raise DesignError(f"metrics[{i}]", m, "a metric name, e.g. tactical_diameter_m")
    else:
        metrics = list(MAIN_METRICS[maneuver])
    return Sensitivity(tuple(parameters), step, tuple(metrics), skipped)


def _integrated_terms(cross_flow: str) -> dict[str, str]:
    """The cross-flow derivatives an integrated cross flow does not use, with why they are skipped."""
    from auvsim_core.dynamics.model import CROSS_FLOW_TERMS

    if cross_flow != "integrated":
        return {}
    why = ("the scenario integrates the cross flow along the hull and does not use it; an override "
           "would switch the plane to the split form (cross_flow: split includes it)")  # fmt: skip
    return {name: why for names in CROSS_FLOW_TERMS.values() for name in names}


def _derivative_values(raw: Mapping[str, Any]) -> dict[str, float]:
    """The base design's derivative set (overrides applied), estimated."""
    from auvsim_core.design import parse_design
    from auvsim_core.hydro.derivatives import estimate_derivatives

    try:
        return dict(estimate_derivatives(parse_design(raw["design"])).values)
    except DesignError as exc:
        raise DesignError(f"scenario.design.{exc.field}", exc.value, exc.allowed) from None


def _derivative_parameters(
    raw: Mapping[str, Any], integrated: Mapping[str, str]
) -> tuple[list[Parameter], dict[str, str]]:
    """Every non-zero derivative of the base design the model uses, one parameter per reciprocal pair."""
    values = _derivative_values(raw)
    mirror = dict(MIRRORED)
    second = {b: a for a, b in MIRRORED}
    found, skipped = [], {}
    for name in NAMES:
        path = OVERRIDE_PREFIX + name
        if name in second:
            skipped[path] = f"one with {second[name]} (M_A is symmetric): perturbed with it"
        elif name in integrated:
            skipped[path] = integrated[name]
        elif values[name] == 0.0:
            skipped[path] = "zero in the base design: a relative step does not move it"
        else:
            linked = (OVERRIDE_PREFIX + mirror[name],) if name in mirror else ()
            found.append(Parameter(path, values[name], linked))
    return found, skipped


def _comparison(doc: Mapping[str, Any], patch: Any) -> Comparison:
    from auvsim_core.design import parse_design

    given = _items(doc, "designs", 2, MAX_DESIGNS, "designs (documents or shipped names)")
    designs, names = [], []
    for i, value in enumerate(given):
        design = _design_document(value, f"designs[{i}]", patch)
        try:
            parse_design(design)
        except DesignError as exc:
            raise DesignError(f"designs[{i}].{exc.field}", exc.value, exc.allowed) from None
        designs.append(design)
        names.append(value if isinstance(value, str) else str(design.get("name") or f"design {i + 1}"))
    if "labels" in doc:
        labels = _items(doc, "labels", len(given), len(given), "labels, one per design")
        for i, label in enumerate(labels):
            if not isinstance(label, str) or not label or label in labels[:i]:
                raise DesignError(f"labels[{i}]", label, "a non-empty label not used before")
    else:
        labels = [n if names.count(n) == 1 else f"{n} ({i + 1})" for i, n in enumerate(names)]
    return Comparison(tuple(labels), tuple(designs))


def _optimization(doc: Mapping[str, Any], raw: dict[str, Any], normalised: dict[str, Any]) -> Optimization:
    variables = []
    for i, value in enumerate(_items(doc, "variables", 1, MAX_VARIABLES, "variables {path, lower, upper}")):
        where = f"variables[{i}]"
        var = _object(value, where, ("path", "lower", "upper"))
        path = paths.check_path(join(where, "path"), var.get("path"), raw, normalised)
        lower, upper = number(var, "lower", where), number(var, "upper", where)
        if not upper > lower:
            raise DesignError(join(where, "upper"), upper, f"> lower ({lower:g})")
        variables.append(Variable(path, lower, upper))
    _unique([v.path for v in variables], "variables")
    objective_doc = _object(doc.get("objective"), "objective", ("metric", "sense"))
    metric = objective_doc.get("metric")
    if not isinstance(metric, str) or not metric:
        raise DesignError("objective.metric", metric, "a metric name, e.g. tactical_diameter_m")
    objective = Objective(metric, choice(objective_doc, "sense", SENSES, "objective", default="min"))
    given = _items(doc, "constraints", 0, 20, "constraints") if "constraints" in doc else []
    constraints = tuple(_constraint(c, f"constraints[{i}]") for i, c in enumerate(given))
    popsize = integer(doc, "popsize", default=10, ge=1, le=100)
    budget = integer(doc, "max_evaluations", default=300, ge=1, le=MAX_POINTS)
    population = max(5, popsize * len(variables))
    if budget < population:
        raise DesignError(
            "max_evaluations", budget,
            f">= {population}, one generation (popsize {popsize} × {len(variables)} variables, at least 5)",
        )  # fmt: skip
    base = [_base_value(v.path, raw, normalised) for v in variables]
    inside = all(b is not None and v.lower <= b <= v.upper for b, v in zip(base, variables, strict=True))
    x0 = tuple(float(b) for b in base if b is not None) if inside else None
    seed = integer(doc, "seed", default=0, ge=0, le=2**32 - 1)
    return Optimization(tuple(variables), objective, constraints, budget, popsize, seed, x0)


def _constraint(value: Any, where: str) -> Constraint:
    keys = {
        "stable": ("kind", "planes"),
        "buoyancy": ("kind", "tolerance_n"),
        "metric": ("kind", "metric", "min", "max"),
        "fin_area": ("kind", "max_m2"),
    }
    if not isinstance(value, Mapping):
        raise DesignError(where, value, 'an object {"kind": …}')
    kind = choice(value, "kind", CONSTRAINT_KINDS, where)
    c = _object(value, where, keys[kind])
    if kind == "stable":
        planes = c.get("planes", list(PLANES))
        if not isinstance(planes, list) or not planes or any(p not in PLANES for p in planes):
            raise DesignError(join(where, "planes"), planes, f"a non-empty list of {', '.join(PLANES)}")
        return Constraint(kind, planes=tuple(dict.fromkeys(planes)))
    if kind == "buoyancy":
        return Constraint(kind, tolerance_n=number(c, "tolerance_n", where, default=5.0, ge=0.0))
    if kind == "fin_area":
        return Constraint(kind, max=number(c, "max_m2", where, gt=0.0))
    metric = c.get("metric")
    if not isinstance(metric, str) or not metric:
        raise DesignError(join(where, "metric"), metric, "a metric name, e.g. tactical_diameter_m")
    lo = check_number(join(where, "min"), c["min"]) if c.get("min") is not None else None
    hi = check_number(join(where, "max"), c["max"]) if c.get("max") is not None else None
    if lo is None and hi is None:
        raise DesignError(join(where, "max"), None, "a number (a metric constraint needs min, max or both)")
    if lo is not None and hi is not None and not hi >= lo:
        raise DesignError(join(where, "max"), hi, f">= min ({lo:g})")
    return Constraint(kind, metric=metric, min=lo, max=hi)
