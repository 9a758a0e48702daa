"""What the samples say: intervals with their Monte-Carlo error, the share stable, the indices,
the comparisons. ``summarize(study, results) -> dict`` is the public result (docs/uncertainty.md).

- An interval is the sample median and the 5th and 95th percentiles of the samples whose metric is
  defined (numpy's linear interpolation); ``undefined`` counts the others (a turn that never
  reaches 180°, a failed run), never dropped silently. ``mc_error`` is the Monte-Carlo standard
  error of those three statistics: each computed on each of the 4 independent LHS blocks apart,
  std(ddof=1) / √4, the largest of the three.
- ``stable_share``: per plane, the samples whose straight run is stable over all the samples (a
  sample whose derivatives could not be estimated counts as not stable).
- ``indices``: by family, for each metric that has them (``indices_skipped`` says why one has
  none: the same on every sample, or defined on too few). ``rbd_fast``: SALib's RBD-FAST
  first-order index of each input on the LHS samples (Plischke 2010; any sampling design), a
  family's the sum of its inputs' (exact for an additive model, otherwise an approximation), no
  total index. ``sobol``: SALib's Sobol' analysis
  of its own design by family (Saltelli 2002, Jansen's total; first order and total).
- ``fan``: the trajectory's percentile bands (5, 50 and 95 %) at each of the kept rows, over the
  runs that finished: the plan view (x, y, each banded apart), the depth and the yaw rate, against
  the time (the runs share the scenario's time grid).
- A comparison (several designs): for each design after the first, the difference of each metric
  to the first design's on the same samples, its interval, and ``resolved`` when the 5–95 %
  interval excludes 0.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np

from auvsim_core.uncertainty.sampling import BLOCKS
from auvsim_core.uncertainty.study import FAN_COLUMNS, Outcome, SampleResult, UncertaintyStudy, metric_unit

PERCENTILES = (5.0, 50.0, 95.0)
RBD_HARMONICS = 10
"""M of RBD-FAST (SALib's default)."""
RESAMPLES = 2
"""SALib's bootstrap of an index's confidence, which is not reported (the index does not depend on
it; SALib's default of 100 costs 0.2 s per metric)."""


def interval(values: Sequence[float | None], blocks: Sequence[int]) -> dict[str, Any]:
    """Median, 5 % and 95 % of the defined ``values``, their Monte-Carlo error, the undefined count.

    Parameters
    ----------
    values : Sequence[float | None]
        One value per sample, in the metric's unit (None: undefined) [-].
    blocks : Sequence[int]
        Each sample's LHS block.

    Returns
    -------
    dict
        ``median``, ``p05``, ``p95``, ``mc_error`` (None with fewer than 2 blocks of defined
        values), ``undefined``.

    Examples
    --------
    >>> out = interval([1.0, 2.0, 3.0, None], [0, 1, 2, 3])
    >>> out["median"], out["undefined"]
    (2.0, 1)
    """
    x = np.array([np.nan if v is None else v for v in values], dtype=float)
    b = np.asarray(blocks)
    defined = np.isfinite(x)
    out: dict[str, Any] = {"median": None, "p05": None, "p95": None, "mc_error": None}
    if defined.any():
        p05, p50, p95 = np.percentile(x[defined], PERCENTILES)
        out |= {"median": float(p50), "p05": float(p05), "p95": float(p95)}
        per_block = [
            np.percentile(x[defined & (b == k)], PERCENTILES)
            for k in range(BLOCKS)
            if (defined & (b == k)).sum() >= 2
        ]
        if len(per_block) >= 2:
            spread = np.std(np.array(per_block), axis=0, ddof=1) / math.sqrt(len(per_block))
            out["mc_error"] = float(spread.max())
    out["undefined"] = int((~defined).sum())
    return out


def rbd_fast_indices(
    z: np.ndarray, y: np.ndarray, groups: Sequence[str], wanted: Sequence[str], seed: int
) -> list[dict[str, Any]]:
    """First-order indices by family from SALib's RBD-FAST on given samples (module docstring).

    Parameters
    ----------
    z : np.ndarray
        (n, d) inputs of the samples [-].
    y : np.ndarray
        (n,) the output, finite.
    groups : Sequence[str]
        The family of each column.
    wanted : Sequence[str]
        The families to report.
    seed : int
        SALib's seed (its bootstrap).

    Returns
    -------
    list of dict
        ``name``, ``first_order``, ``total`` (None: RBD-FAST has none).
    """
    from SALib.analyze import rbd_fast

    problem = {
        "num_vars": z.shape[1],
        "names": [f"x{k}" for k in range(z.shape[1])],
        "bounds": [[-4.0, 4.0]] * z.shape[1],
    }
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s1 = np.asarray(
            rbd_fast.analyze(problem, z, y, M=RBD_HARMONICS, num_resamples=RESAMPLES, seed=seed)["S1"]
        )
    return [
        {
            "name": g,
            "first_order": float(sum(s for s, h in zip(s1, groups, strict=True) if h == g)),
            "total": None,
        }
        for g in wanted
    ]


def sobol_indices(y: np.ndarray, groups: Sequence[str], wanted: Sequence[str]) -> list[dict[str, Any]]:
    """First-order and total indices by family from SALib's Sobol' analysis of its own design.

    Parameters
    ----------
    y : np.ndarray
        The output on the rows of ``sampling.sobol_samples``, in its order, finite.
    groups : Sequence[str]
        The family of each column.
    wanted : Sequence[str]
        The families to report.

    Returns
    -------
    list of dict
        ``name``, ``first_order``, ``total``.
    """
    from SALib.analyze import sobol

    from auvsim_core.uncertainty.sampling import sobol_problem

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        si = sobol.analyze(sobol_problem(list(groups)), y, calc_second_order=False, num_resamples=RESAMPLES)
    order = list(dict.fromkeys(groups))
    return [
        {"name": g, "first_order": float(si["S1"][order.index(g)]), "total": float(si["ST"][order.index(g)])}
        for g in wanted
    ]


def summarize(study: UncertaintyStudy, results: Sequence[SampleResult]) -> dict[str, Any]:
    """The public result of ``study`` from its samples' ``results`` (module docstring).

    Parameters
    ----------
    study : UncertaintyStudy
        The study.
    results : Sequence[SampleResult]
        Its samples' results (any order; those of the Sobol design too).

    Returns
    -------
    dict
        ``samples``, ``metrics``, ``stable_share``, ``indices``, ``uncertainty_model``, and
        ``designs`` (each design's own, a comparison), ``differences``, ``leave_one_out`` …
    """
    from auvsim_core.uncertainty.model import leave_one_out

    by_index = {r.index: r for r in results}
    lhs = [by_index[k] for k in range(study.samples) if k in by_index]
    sobol = [by_index[k] for k in sorted(by_index) if by_index[k].block < 0]
    per_design = [_design(study, d, lhs, sobol) for d in range(len(study.designs))]
    out: dict[str, Any] = {
        "name": study.name,
        "samples": len(lhs),
        "samples_asked": study.samples,
        "seed": study.seed,
        **per_design[0],
        "indices_method": study.indices,
        "uncertainty_model": study.models[0].table(),
        "leave_one_out": leave_one_out(),
        "failed": [
            {"index": r.index, "design": study.labels[d], "error": o.error}
            for r in lhs
            for d, o in enumerate(r.outcomes)
            if not o.ok
        ][:20],
    }
    if len(study.designs) > 1:
        out["designs"] = [
            {"label": label, **doc} for label, doc in zip(study.labels, per_design, strict=True)
        ]
        out["differences"] = [_difference(study, d, lhs) for d in range(1, len(study.designs))]
    return out


def _values(results: Sequence[SampleResult], design: int, metric: str) -> list[float | None]:
    return [r.outcomes[design].metrics.get(metric) for r in results]


def _metric_names(results: Sequence[SampleResult], design: int) -> list[str]:
    return list(dict.fromkeys(k for r in results for k in r.outcomes[design].metrics))


def _design(
    study: UncertaintyStudy, design: int, lhs: Sequence[SampleResult], sobol: Sequence[SampleResult]
) -> dict[str, Any]:
    blocks = [r.block for r in lhs]
    names = _metric_names(lhs, design)
    metrics = {name: interval(_values(lhs, design, name), blocks) for name in names}
    share = {
        plane: sum(1 for r in lhs if r.outcomes[design].stable.get(plane)) / max(1, len(lhs))
        for plane in ("horizontal", "vertical")
    }
    indices: dict[str, Any] = {}
    skipped: dict[str, str] = {}
    wanted = study.varied_groups
    if study.indices != "none" and wanted:
        for name in names:
            rows, why = _indices(study, design, name, lhs, sobol, wanted)
            if rows is None:
                skipped[name] = why
            else:
                indices[name] = rows
    return {
        "metrics": metrics,
        "fan": fan([r.outcomes[design] for r in lhs]),
        "units": {name: metric_unit(name) for name in names},
        "stable_share": share,
        "stable_count": {p: round(share[p] * len(lhs)) for p in share},
        "runs_failed": sum(1 for r in lhs if not r.outcomes[design].ok),
        "indices": indices,
        "indices_skipped": skipped,
    }


def fan(outcomes: Sequence[Outcome]) -> dict[str, Any] | None:
    """The percentile bands of the finished runs' series (module docstring).

    Parameters
    ----------
    outcomes : Sequence[Outcome]
        One design's outcomes.

    Returns
    -------
    dict or None
        ``runs``, ``t_s`` and per series ``p05``, ``p50``, ``p95`` [m, deg/s]; None without a
        finished run.
    """
    done = [o.series for o in outcomes if o.ok and o.series]
    if not done:
        return None
    size = min(len(s["t_s"]) for s in done)
    out: dict[str, Any] = {"runs": len(done), "t_s": done[0]["t_s"][:size]}
    for name in FAN_COLUMNS[1:]:
        bands = np.percentile(np.array([s[name][:size] for s in done]), PERCENTILES, axis=0)
        out[name] = {
            key: [round(float(v), 4) for v in band]
            for key, band in zip(("p05", "p50", "p95"), bands, strict=True)
        }
    return out


def _indices(
    study: UncertaintyStudy,
    design: int,
    name: str,
    lhs: Sequence[SampleResult],
    sobol: Sequence[SampleResult],
    wanted: Sequence[str],
) -> tuple[list[dict[str, Any]] | None, str]:
    """A metric's indices, or None and why there are none."""
    groups = study.groups
    if study.indices == "sobol":
        y = np.array([np.nan if v is None else v for v in _values(sobol, design, name)], dtype=float)
        if len(y) == 0 or not np.all(np.isfinite(y)):
            return None, "undefined on some run of the Sobol design (its estimator needs every run)"
        if np.ptp(y) == 0:
            return None, "the same on every run"
        return sobol_indices(y, groups, wanted), ""
    values = _values(lhs, design, name)
    keep = [k for k, v in enumerate(values) if v is not None and math.isfinite(v)]
    if len(keep) < 2 * RBD_HARMONICS + 1:
        return None, f"defined on {len(keep)} samples, RBD-FAST needs {2 * RBD_HARMONICS + 1}"
    y = np.array([values[k] for k in keep], dtype=float)
    if np.ptp(y) == 0:
        return None, "the same on every sample"
    z = np.array([lhs[k].z for k in keep])
    return rbd_fast_indices(z, y, groups, wanted, study.seed), ""


def _difference(study: UncertaintyStudy, design: int, lhs: Sequence[SampleResult]) -> dict[str, Any]:
    blocks = [r.block for r in lhs]
    out: dict[str, Any] = {}
    for name in _metric_names(lhs, design):
        a, b = _values(lhs, design, name), _values(lhs, 0, name)
        diff = [None if x is None or y is None else x - y for x, y in zip(a, b, strict=True)]
        row = interval(diff, blocks)
        row["resolved"] = row["p05"] is not None and (row["p05"] > 0 or row["p95"] < 0)
        out[name] = row
    return {"label": study.labels[design], "against": study.labels[0], "metrics": out}
