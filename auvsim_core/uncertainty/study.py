"""An uncertainty study: its request read into :class:`UncertaintyStudy`, and one sample evaluated.

The request (docs/uncertainty.md)::

    {"design": "fig5-myring",            # or "designs": [d1, d2, …] (a comparison) and "labels"
     "scenario": "turning",              # a scenario document or a shipped name; its design replaced
     "samples": 256, "seed": 0,
     "uncertainty": {"families": {...}, "derivatives": {...}},   # model.parse_model
     "indices": "rbd_fast" | "sobol" | "none"}

Each sample is a full nonlinear run through the compiled path, for each design: the design's
derivatives estimated with the sample's input factors (``hydro/factors.py``) and overrides, its
vehicle model, the scenario run and measured (``metrics.measure``, as a study's point), and the
straight run's stability verdict per plane. A sample that cannot be evaluated is a failed outcome
with its message; it never raises.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from auvsim_core import library
from auvsim_core.errors import AuvsimError, DesignError, SimulationCancelled
from auvsim_core.uncertainty.model import INPUTS, UncertaintyModel, parse_model
from auvsim_core.uncertainty.sampling import Sample, lhs_samples, sobol_samples
from auvsim_core.validate import known_keys

if TYPE_CHECKING:
    from auvsim_core.design import Design
    from auvsim_core.hydro.derivatives import EstimationBasis
    from auvsim_core.maneuvers.scenario import Scenario
    from auvsim_core.simulation.trajectory import Columns

DEFAULT_SAMPLES = 256
MIN_SAMPLES = 8
"""At least two samples per LHS block, for the Monte-Carlo error."""
MAX_SAMPLES = 100_000
"""The core's bound on one study's LHS samples (a service bounds a team's lower)."""
INDEX_METHODS = ("rbd_fast", "sobol", "none")
KEYS = ("name", "design", "designs", "labels", "scenario", "samples", "seed", "uncertainty", "indices")
FAN_POINTS = 101
"""Rows of each run's trajectory kept for the fan (evenly spread over the run, first and last)."""
FAN_COLUMNS = ("t_s", "x_m", "y_m", "z_m", "r_deg_s")
"""The fan's series: the plan view (x, y), the depth z and the yaw rate r, against the time."""
STABILITY_METRICS = ("horizontal_slowest_root_re_per_s", "vertical_slowest_root_re_per_s")
"""The straight run's slowest root per plane (its real part: < 0 stable) [1/s], a metric of every
sample."""


def metric_unit(name: str) -> str:
    """The unit of a metric of an uncertainty study (a maneuver's, or a slowest root's, 1/s).

    Parameters
    ----------
    name : str
        The metric.

    Returns
    -------
    str
        Its unit.
    """
    from auvsim_core.metrics.common import unit_of

    return "1/s" if name in STABILITY_METRICS else unit_of(name)


@dataclass(frozen=True)
class Outcome:
    """One design's run on one sample.

    Parameters
    ----------
    ok : bool
        Whether the run finished (False: ``error`` says why; every metric is then undefined).
    metrics : dict[str, float | None]
        The numeric metrics (None: undefined on this run, e.g. a turn that never reaches 180°).
    stable : dict[str, bool | None]
        ``horizontal`` and ``vertical``: the straight run's verdict (None: not computed).
    error : str or None
        Why the run failed.
    series : dict[str, list[float]]
        The run's :data:`FAN_COLUMNS` at :data:`FAN_POINTS` rows (empty when it failed) [s, m, deg/s].
    """

    ok: bool
    metrics: dict[str, float | None] = field(default_factory=dict)
    stable: dict[str, bool | None] = field(default_factory=dict)
    error: str | None = None
    series: dict[str, list[float]] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """The outcome as JSON (a stored sample's part).

        Returns
        -------
        dict
            ``ok``, ``metrics``, ``stable``, ``error``, ``series``.
        """
        return {
            "ok": self.ok,
            "metrics": self.metrics,
            "stable": self.stable,
            "error": self.error,
            "series": self.series,
        }

    @classmethod
    def from_dict(cls, doc: Mapping[str, Any]) -> Outcome:
        """The outcome of :meth:`to_dict`'s JSON.

        Parameters
        ----------
        doc : Mapping[str, Any]
            A document of :meth:`to_dict`.

        Returns
        -------
        Outcome
            The outcome.
        """
        return cls(
            bool(doc["ok"]),
            dict(doc["metrics"]),
            dict(doc["stable"]),
            doc.get("error"),
            dict(doc.get("series") or {}),
        )


@dataclass(frozen=True)
class SampleResult:
    """A sample's outcome for each design of the study, in the study's order.

    Parameters
    ----------
    index : int
        The sample's index.
    block : int
        Its LHS block (-1: the Sobol design).
    z : tuple of float
        Its standard normal row [-].
    outcomes : tuple of Outcome
        One per design.
    """

    index: int
    block: int
    z: tuple[float, ...]
    outcomes: tuple[Outcome, ...]

    def to_dict(self) -> dict[str, Any]:
        """The sample as JSON (what a service stores).

        Returns
        -------
        dict
            ``index``, ``block``, ``z``, ``outcomes``.
        """
        return {
            "index": self.index,
            "block": self.block,
            "z": list(self.z),
            "outcomes": [o.to_dict() for o in self.outcomes],
        }

    @classmethod
    def from_dict(cls, doc: Mapping[str, Any]) -> SampleResult:
        """The sample of :meth:`to_dict`'s JSON.

        Parameters
        ----------
        doc : Mapping[str, Any]
            A document of :meth:`to_dict`.

        Returns
        -------
        SampleResult
            The sample.
        """
        outcomes = tuple(Outcome.from_dict(o) for o in doc["outcomes"])
        return cls(int(doc["index"]), int(doc["block"]), tuple(float(x) for x in doc["z"]), outcomes)


@dataclass(frozen=True, eq=False)
class UncertaintyStudy:
    """A validated uncertainty study (module docstring).

    Parameters
    ----------
    name : str
        The study's name.
    labels : tuple of str
        The designs' labels.
    designs : tuple of Design
        The designs (one, or several for a comparison).
    scenarios : tuple of Scenario
        The scenario with each design.
    models : tuple of UncertaintyModel
        Each design's uncertainty model (the same families; its own overrides).
    samples : int
        LHS samples.
    seed : int
        Their seed.
    indices : str
        ``rbd_fast`` (on the LHS samples), ``sobol`` (SALib's design by family, extra runs) or ``none``.
    document : dict[str, Any]
        The request as given.
    scenario_document : dict[str, Any]
        The scenario document (a shipped one read), without its design.
    """

    name: str
    labels: tuple[str, ...]
    designs: tuple[Design, ...]
    scenarios: tuple[Scenario, ...]
    models: tuple[UncertaintyModel, ...]
    samples: int
    seed: int
    indices: str
    document: dict[str, Any]
    scenario_document: dict[str, Any]
    _bases: dict[int, EstimationBasis] = field(default_factory=dict, init=False, repr=False)
    """Each design's estimation basis (``hydro.derivatives.EstimationBasis``, by the design's index),
    made at its first sample in this process and kept: a sample's estimate then only applies its
    factors. Not for a design whose own numbers are drawn: each sample's design is another."""

    def normalised(self) -> dict[str, Any]:
        """The request with its designs and scenario inline: what a resumed run reads to draw the
        same samples, whatever changed in the shipped documents since.

        Returns
        -------
        dict
            A request that :func:`parse_uncertainty_study` reads into the same study.
        """
        out = {
            "name": self.name,
            "designs": [d.document for d in self.designs],
            "labels": list(self.labels),
            "scenario": self.scenario_document,
            "samples": self.samples,
            "seed": self.seed,
            "indices": self.indices,
        }
        if self.document.get("uncertainty") is not None:
            out["uncertainty"] = self.document["uncertainty"]
        return out

    @property
    def n_steps(self) -> int:
        """Integration steps of one design's run of the scenario (the longest of the designs)."""
        return max(s.n_steps for s in self.scenarios)

    @property
    def dimension(self) -> int:
        """Columns of a sample."""
        return self.models[0].dimension

    @property
    def groups(self) -> list[str]:
        """The family of each column (``derivatives_override``, ``design_inputs`` after the inputs')."""
        return self.models[0].groups

    @property
    def sobol_base(self) -> int:
        """N of the Sobol design, the power of 2 nearest to ``samples`` / (g + 2) for g groups."""
        g = len(set(self.groups))
        return int(2 ** max(1, round(math.log2(max(2.0, self.samples / (g + 2))))))

    @property
    def varied_groups(self) -> list[str]:
        """The groups with a spread in any design (those the indices report)."""
        spread = {i.family for m in self.models for i in INPUTS if m.sigmas[i.name] > 0}
        spread |= set(self.groups[len(INPUTS) :])
        return [g for g in dict.fromkeys(self.groups) if g in spread]

    def all_samples(self) -> list[Sample]:
        """Every sample: the LHS blocks, then the Sobol design when asked (indices after the LHS).

        Returns
        -------
        list of Sample
            In index order.
        """
        lhs = lhs_samples(self.samples, self.dimension, self.seed)
        if self.indices != "sobol":
            return lhs
        return lhs + sobol_samples(self.sobol_base, self.groups, self.seed, len(lhs))

    def evaluate(
        self,
        samples: Sequence[Sample],
        should_cancel: Callable[[], bool] | None = None,
        progress: Callable[[int, int], None] | None = None,
    ) -> list[SampleResult]:
        """Evaluate ``samples`` here, one after the other (``explore.pool``'s evaluator protocol).

        Parameters
        ----------
        samples : Sequence[Sample]
            Samples of this study.
        should_cancel : Callable[[], bool] | None
            Asked before each sample; True stops (the samples finished are returned).
        progress : Callable[[int, int], None] | None
            Told ``(done, len(samples))`` after each.

        Returns
        -------
        list of SampleResult
            In the order of ``samples``.
        """
        out: list[SampleResult] = []
        for sample in samples:
            if should_cancel is not None and should_cancel():
                break
            try:
                out.append(self.evaluate_sample(sample))
            except SimulationCancelled:
                break
            if progress is not None:
                progress(len(out), len(samples))
        return out

    def warm_up(self) -> None:
        """Load the compiled kernel in this process (a worker's first act): the first design's
        straight run, for a few steps."""
        from auvsim_core.maneuvers.scenario import parse_scenario
        from auvsim_core.simulation.measure import measure

        design = self.designs[0].document
        measure(parse_scenario({"design": design, "maneuver": {"type": "straight"}, "duration_s": 0.05}))

    def evaluate_sample(self, sample: Sample) -> SampleResult:
        """The outcome of each design on ``sample``.

        Parameters
        ----------
        sample : Sample
            A sample of this study.

        Returns
        -------
        SampleResult
            Its outcomes.
        """
        z = np.asarray(sample.z, dtype=float)
        outcomes = tuple(self._run(k, z) for k in range(len(self.designs)))
        return SampleResult(sample.index, sample.block, sample.z, outcomes)

    def _run(self, k: int, z: np.ndarray) -> Outcome:
        """Design ``k``'s outcome on the sample ``z``."""
        from auvsim_core.design import parse_design
        from auvsim_core.dynamics.model import VehicleModel
        from auvsim_core.hydro.derivatives import EstimationBasis, estimate_derivatives
        from auvsim_core.maneuvers.scenario import parse_scenario
        from auvsim_core.simulation.measure import measure
        from auvsim_core.stability import stability

        design, scenario, model = self.designs[k], self.scenarios[k], self.models[k]
        stable: dict[str, bool | None] = {"horizontal": None, "vertical": None}
        roots: dict[str, float | None] = dict.fromkeys(STABILITY_METRICS)
        try:
            if model.design_inputs:  # the design's own numbers drawn: parsed (validated) again
                drawn = model.design_document(design.document, z)
                design = parse_design(drawn)
                scenario = parse_scenario({**self.scenario_document, "design": drawn})
                basis = EstimationBasis.of(design)
            else:  # made in the try: a design whose basis fails fails each sample, saying why
                kept = self._bases.get(k)
                basis = self._bases[k] = EstimationBasis.of(design) if kept is None else kept
            overrides = model.overrides(design.derivatives_override, z)
            sampled = design
            if model.derivatives:
                sampled = dataclasses.replace(design, derivatives_override=overrides)
            derivatives = estimate_derivatives(sampled, factors=model.factors(z), basis=basis)
            verdicts = stability(derivatives, sampled, scenario.speed_m_s)
            for plane, key in zip((verdicts.horizontal, verdicts.vertical), STABILITY_METRICS, strict=True):
                stable[plane.plane] = bool(plane.stable)
                roots[key] = float(np.max(plane.eigenvalues.real))
            vehicle = VehicleModel.from_derivatives(derivatives, sampled, scenario.cross_flow)
            result = measure(scenario, model=vehicle)
        except AuvsimError as exc:
            return Outcome(False, roots, stable, str(exc))
        except Exception as exc:  # a sample never takes its chunk down; the type says it is a bug
            return Outcome(False, roots, stable, f"internal error ({type(exc).__name__}): {exc}")
        if result.stop_reason is not None:
            return Outcome(False, roots, stable, f"{result.stop_reason}, at t = {result.stop_time_s:.6g} s")
        metrics: dict[str, float | None] = {
            name: (float(v) if v is not None and math.isfinite(v) else None)
            for name, v in result.metrics.figures.items()
            if v is None or (isinstance(v, int | float) and not isinstance(v, bool))
        }
        return Outcome(True, metrics | roots, stable, None, fan_series(result.run.columns))


def fan_series(columns: Columns) -> dict[str, list[float]]:
    """A run's :data:`FAN_COLUMNS` at :data:`FAN_POINTS` rows spread evenly over it, first and last.

    Parameters
    ----------
    columns : Columns
        The run's columns (a ``RunColumns``).

    Returns
    -------
    dict of str to list of float
        Each series, rounded to 4 decimals [s, m, deg/s].
    """
    rows = np.linspace(0, len(columns) - 1, min(FAN_POINTS, len(columns))).round().astype(int)
    return {name: [round(float(v), 4) for v in columns[name][rows]] for name in FAN_COLUMNS}


def parse_uncertainty_study(doc: Any) -> UncertaintyStudy:
    """Validate an uncertainty request (module docstring) and return its study.

    Parameters
    ----------
    doc : Any
        The request (JSON object).

    Returns
    -------
    UncertaintyStudy
        The study. Otherwise a :class:`DesignError` names the first bad field.

    Examples
    --------
    >>> study = parse_uncertainty_study({"design": "fig5-myring", "scenario": "turning", "samples": 16})
    >>> study.samples, study.labels, len(study.all_samples())
    (16, ('fig5-myring',), 16)
    """
    from auvsim_core.design import parse_design
    from auvsim_core.maneuvers.scenario import parse_scenario

    if not isinstance(doc, Mapping):
        raise DesignError("request", type(doc).__name__, "a JSON object")
    known_keys(doc, KEYS)
    if ("design" in doc) == ("designs" in doc):
        raise DesignError("design", doc.get("design"), "given, or designs (a comparison), not both")
    given = [doc["design"]] if "design" in doc else doc["designs"]
    if not isinstance(given, list) or not 1 <= len(given) <= 20:
        raise DesignError("designs", given, "a list of 1 to 20 designs")
    where = ["design"] if "design" in doc else [f"designs[{k}]" for k in range(len(given))]
    labels = _labels(doc, given)
    scenario_doc = library.document("scenarios", doc.get("scenario"), "scenario")
    scenario_doc.pop("design", None)
    designs, scenarios, models = [], [], []
    for value, path in zip(given, where, strict=True):
        design_doc = library.document("designs", value, path)
        try:
            design = parse_design(design_doc)
        except DesignError as exc:
            raise exc.under(f"{path}.") from None
        try:
            scenario = parse_scenario({**scenario_doc, "design": design_doc})
        except DesignError as exc:
            raise exc.under("scenario.") from None
        designs.append(design)
        scenarios.append(scenario)
        models.append(
            parse_model(doc.get("uncertainty"), design.derivatives_override, design=design.document)
        )
    samples = _integer(doc, "samples", DEFAULT_SAMPLES, MIN_SAMPLES, MAX_SAMPLES)
    seed = _integer(doc, "seed", 0, 0, 2**63 - 1)
    indices = doc.get("indices", "rbd_fast")
    if indices not in INDEX_METHODS:
        raise DesignError("indices", indices, f"one of {', '.join(INDEX_METHODS)}")
    name = doc.get("name", f"uncertainty of {' vs '.join(labels)}")
    if not isinstance(name, str):
        raise DesignError("name", name, "a string")
    return UncertaintyStudy(
        name,
        tuple(labels),
        tuple(designs),
        tuple(scenarios),
        tuple(models),
        samples,
        seed,
        indices,
        dict(doc),
        scenario_doc,
    )


def _labels(doc: Mapping[str, Any], given: list[Any]) -> list[str]:
    labels = doc.get("labels")
    if labels is None:
        names = [v if isinstance(v, str) else str(v.get("name", f"design {k}")) for k, v in enumerate(given)]
        return [n if names.count(n) == 1 else f"{n} ({k})" for k, n in enumerate(names)]
    if not isinstance(labels, list) or len(labels) != len(given) or len(set(labels)) != len(labels):
        raise DesignError("labels", labels, f"a list of {len(given)} distinct strings")
    if not all(isinstance(x, str) and x for x in labels):
        raise DesignError("labels", labels, "non-empty strings")
    return list(labels)


def _integer(doc: Mapping[str, Any], key: str, default: int, lo: int, hi: int) -> int:
    value = doc.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi:
        raise DesignError(key, value, f"an integer in [{lo}, {hi}]")
    return value
