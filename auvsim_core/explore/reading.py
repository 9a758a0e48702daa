"""A study document's base scenario and its kind's fields, read into a specification (``specs.py``).

The scenario is a document or a shipped scenario's name, its design a document or a shipped
design's name, its ``design_patch`` applied; a comparison's designs replace it. Every error is a
:class:`DesignError` naming the field from the study document's root (``axes[1].path``,
``scenario.design.hull.length_m``); the keys of each kind are listed in ``explore/study.py``.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from typing import Any

from auvsim_core import library
from auvsim_core.errors import DesignError, OutOfRangeError, suggestion
from auvsim_core.explore import paths
from auvsim_core.explore.sampling import MAX_POINTS, MODES, Axis, count, linspace
from auvsim_core.explore.specs import (
    PLANES,
    Comparison,
    Constraint,
    Objective,
    Optimization,
    Parameter,
    Sensitivity,
    Spec,
    Sweep,
    Variable,
)
from auvsim_core.maneuvers.catalog import MANEUVERS, metric_names
from auvsim_core.sname import NAMES
from auvsim_core.validate import check_number, choice, integer, join, known_keys, number, number_list

MAX_AXES = 8
MAX_DESIGNS = 20
MAX_VARIABLES = 10

OVERRIDE_PREFIX = "design.derivatives_override."

CONSTRAINT_KINDS = ("stable", "buoyancy", "metric", "fin_area")
SENSES = ("min", "max")


def read_spec(doc: Mapping[str, Any], kind: str) -> tuple[dict[str, Any], Spec]:
    """The base scenario document and the specification of a study document of ``kind``.

    Parameters
    ----------
    doc : Mapping[str, Any]
        The study document, its keys those of ``kind`` (``study.KEYS``).
    kind : str
        ``sweep``, ``sensitivity``, ``comparison`` or ``optimization``.

    Returns
    -------
    tuple[dict[str, Any], Spec]
        The scenario document with its design inline and ``design_patch`` applied (a comparison's:
        without a design, each of its designs patched), and what varies.
    """
    if kind == "comparison":  # the designs replace the scenario's, its design_patch applied to each
        scenario = library.document("scenarios", doc.get("scenario"), "scenario")
        scenario.pop("design", None)
        spec = _comparison(doc, scenario.pop("design_patch", None))
        _check_scenario({**scenario, "design": spec.designs[0]}, "scenario")
        return scenario, spec
    raw, normalised = _base_scenario(doc.get("scenario"))
    if kind == "sweep":
        return raw, _sweep(doc, raw, normalised)
    if kind == "sensitivity":
        return raw, _sensitivity(doc, raw, normalised)
    return raw, _optimization(doc, raw, normalised)


def _base_scenario(value: Any) -> tuple[dict[str, Any], dict[str, Any]]:
    """(raw, normalised): the scenario with its design inline, and its normalised form (no design)."""
    raw = library.document("scenarios", value, "scenario")
    raw["design"] = _design_document(raw.get("design"), "scenario.design", raw.pop("design_patch", None))
    scenario = _check_scenario(raw, "scenario")
    normalised = {key: value for key, value in scenario.to_dict().items() if key != "design"}
    return raw, normalised


def _design_document(value: Any, field_: str, patch: Any = None) -> dict[str, Any]:
    """A design document, or the shipped design of that name, with the scenario's ``design_patch``."""
    design = library.document("designs", value, field_)
    if patch is None:
        return design
    from auvsim_core.maneuvers.scenario import merge_patch

    if not isinstance(patch, Mapping):
        raise DesignError("scenario.design_patch", patch, "an object (a JSON merge patch of the design)")
    return copy.deepcopy(dict(merge_patch(design, patch)))


def _check_scenario(doc: Mapping[str, Any], where: str) -> Any:
    """The parsed scenario; its errors name the field from the study's root."""
    from auvsim_core.maneuvers.scenario import parse_scenario

    try:
        return parse_scenario(doc)
    except DesignError as exc:
        raise exc.under(f"{where}.") from None


def _items(doc: Mapping[str, Any], key: str, lo: int, hi: int, what: str) -> list[Any]:
    value = doc.get(key)
    if not isinstance(value, list) or not lo <= len(value) <= hi:
        shown = f"<{len(value)} items>" if isinstance(value, list) else value
        raise DesignError(key, shown, f"a list of {lo} to {hi} {what}")
    return value


def _object(value: Any, field_: str, keys: Sequence[str]) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise DesignError(field_, value, f"an object with {', '.join(keys)}")
    known_keys(value, keys, field_)
    return value


def _unique(paths_: Sequence[str], field_: str) -> None:
    for i, path in enumerate(paths_):
        if path in paths_[:i]:
            raise DesignError(f"{field_}[{i}].path", path, "a path not given before (each field varies once)")


def _sweep(doc: Mapping[str, Any], raw: dict[str, Any], normalised: dict[str, Any]) -> Sweep:
    mode = choice(doc, "mode", MODES, default=MODES[0])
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
    for i, (axis, given) in enumerate(zip(axes, _items(doc, "axes", 1, MAX_AXES, "axes"), strict=True)):
        if "values" in given:
            _in_range(axis.path, [(f"axes[{i}].values[{j}]", v) for j, v in enumerate(axis.values)], raw)
        else:
            _in_range(axis.path, [(f"axes[{i}].start", axis.start), (f"axes[{i}].stop", axis.stop)], raw)
    return Sweep(tuple(axes), mode, samples, seed)


def _in_range(path: str, given: Sequence[tuple[str, float]], raw: Mapping[str, Any]) -> None:
    """Refuse the first of ``given`` (field, value) outside the fixed range of the field at ``path``.

    The smallest and the largest value are each set alone in the base scenario, which is read: an
    :class:`OutOfRangeError` of that field is a range that no other field moves (``mass_kg > 0``), so
    no point could take the value. A refusal that another field moves (a fin beyond a hull's length
    that another axis stretches) is left to the points, each failing alone.
    """
    from auvsim_core.maneuvers.scenario import parse_scenario

    for _, value in (min(given, key=lambda g: g[1]), max(given, key=lambda g: g[1])):
        try:
            parse_scenario(paths.with_values(raw, {path: value}))
        except OutOfRangeError as exc:
            if exc.field != path:
                continue
            field_, bad = next((f, v) for f, v in given if not exc.admits(v))
            raise OutOfRangeError(field_, bad, f"{exc.allowed} (the range of {path})", exc.bounds) from None
        except DesignError:
            continue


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
    mirror, second = _mirrored()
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
            _metric(f"metrics[{i}]", m, maneuver)
    else:
        metrics = list(MANEUVERS[maneuver].SENSITIVITY_METRICS)
    return Sensitivity(tuple(parameters), step, tuple(metrics), skipped)


def _mirrored() -> tuple[dict[str, str], dict[str, str]]:
    """The reciprocal added-mass pairs (M_A symmetric, ``hydro.derivatives.MIRRORED``), first → second
    and second → first: a pair is perturbed together, as its first name."""
    from auvsim_core.hydro.derivatives import MIRRORED

    return dict(MIRRORED), {b: a for a, b in MIRRORED}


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
        raise exc.under("scenario.design.") from None


def _derivative_parameters(
    raw: Mapping[str, Any], integrated: Mapping[str, str]
) -> tuple[list[Parameter], dict[str, str]]:
    """Every non-zero derivative of the base design the model uses, one parameter per reciprocal pair."""
    values = _derivative_values(raw)
    mirror, second = _mirrored()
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
            raise exc.under(f"designs[{i}].") from None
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
        _in_range(path, [(join(where, "lower"), lower), (join(where, "upper"), upper)], raw)
        variables.append(Variable(path, lower, upper))
    _unique([v.path for v in variables], "variables")
    maneuver = str(normalised["maneuver"]["type"])
    objective_doc = _object(doc.get("objective"), "objective", ("metric", "sense"))
    metric = _metric("objective.metric", objective_doc.get("metric"), maneuver)
    objective = Objective(metric, choice(objective_doc, "sense", SENSES, "objective", default="min"))
    given = _items(doc, "constraints", 0, 20, "constraints") if "constraints" in doc else []
    constraints = tuple(_constraint(c, f"constraints[{i}]", maneuver) for i, c in enumerate(given))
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


def _metric(field_: str, name: Any, maneuver: str) -> str:
    """``name`` if it is a metric of the ``maneuver`` type (``maneuvers.catalog.metric_names``), else
    the refusal, with the closest one."""
    if not isinstance(name, str) or not name:
        raise DesignError(field_, name, "a metric name, e.g. tactical_diameter_m")
    known = sorted(metric_names(maneuver))
    if name not in known:
        close = suggestion(name, known)
        hint = f"did you mean `{close}`? " if close else ""
        raise DesignError(field_, name, f"a metric of the {maneuver} maneuver ({hint}{', '.join(known)})")
    return name


def _constraint(value: Any, where: str, maneuver: str) -> Constraint:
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
    metric = _metric(join(where, "metric"), c.get("metric"), maneuver)
    lo = check_number(join(where, "min"), c["min"]) if c.get("min") is not None else None
    hi = check_number(join(where, "max"), c["max"]) if c.get("max") is not None else None
    if lo is None and hi is None:
        raise DesignError(join(where, "max"), None, "a number (a metric constraint needs min, max or both)")
    if lo is not None and hi is not None and not hi >= lo:
        raise DesignError(join(where, "max"), hi, f">= min ({lo:g})")
    return Constraint(kind, metric=metric, min=lo, max=hi)
