"""The tornado table of a one-at-a-time sensitivity study: values in, ranked table out.

For a metric y with base value y₀ and a parameter x moved to x₀ (1 − p) and x₀ (1 + p):

    low = y(x₀ (1 − p)),  high = y(x₀ (1 + p)),  Δ = high − low,
    S = (Δ / y₀) / (2 p)   [-]

S is the central-difference estimate of the elasticity (x / y) ∂y/∂x at the base (exact for a
y linear in x). The bars of a metric are ranked by |Δ|, largest first; a bar whose low or high is
undefined (a failed point, an undefined metric) has Δ = None and comes last.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from auvsim_core.errors import DesignError
from auvsim_core.explore.paths import finite


@dataclass(frozen=True)
class TornadoBar:
    """One parameter's bar for one metric.

    Parameters
    ----------
    parameter : str
        The perturbed field's path.
    low : float | None
        The metric at the parameter × (1 − p) [the metric's unit].
    high : float | None
        The metric at the parameter × (1 + p) [the metric's unit].
    delta : float | None
        high − low [the metric's unit].
    sensitivity : float | None
        (Δ / base) / (2 p) [-]; None when the base is 0 or undefined.
    """

    parameter: str
    low: float | None
    high: float | None
    delta: float | None
    sensitivity: float | None


@dataclass(frozen=True)
class TornadoMetric:
    """The ranked bars of one metric.

    Parameters
    ----------
    metric : str
        The metric's name.
    unit : str
        Its unit.
    base : float | None
        Its value at the base point [the metric's unit].
    bars : tuple[TornadoBar, ...]
        Ranked by |Δ|, largest first.
    """

    metric: str
    unit: str
    base: float | None
    bars: tuple[TornadoBar, ...]


@dataclass(frozen=True)
class Tornado:
    """A sensitivity study's result: a ranked table per metric.

    Parameters
    ----------
    step_percent : float
        The relative step p [%].
    metrics : tuple[TornadoMetric, ...]
        One table per metric.
    skipped : dict[str, str]
        Parameters left out, with why.
    """

    step_percent: float
    metrics: tuple[TornadoMetric, ...]
    skipped: dict[str, str] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """The JSON of the table.

        Returns
        -------
        dict[str, Any]
            ``step_percent``, ``sensitivity_definition`` and ``sensitivity_unit`` (of S), ``metrics``
            (each with its ranked ``bars``) and ``skipped``.
        """
        return {
            "step_percent": self.step_percent,
            "sensitivity_definition": "(delta / base) / (2 p), delta = high - low, p = step_percent / 100",
            "sensitivity_unit": "-",  # a ratio of relative changes
            "metrics": [
                {"metric": m.metric, "unit": m.unit, "base": m.base, "bars": [vars(b) for b in m.bars]}
                for m in self.metrics
            ],
            "skipped": dict(self.skipped),
        }

    def plot_data(self) -> dict[str, Any]:
        """The bars as series a client draws (low and high about the base, ranked).

        Returns
        -------
        dict[str, Any]
            Per metric: ``parameters``, ``low``, ``high``, ``delta`` in rank order and ``base``.
        """
        return {
            m.metric: {
                "unit": m.unit,
                "base": m.base,
                "parameters": [b.parameter for b in m.bars],
                "low": [b.low for b in m.bars],
                "high": [b.high for b in m.bars],
                "delta": [b.delta for b in m.bars],
            }
            for m in self.metrics
        }


def tornado(
    base: Mapping[str, Any],
    low: Mapping[str, Mapping[str, Any]],
    high: Mapping[str, Mapping[str, Any]],
    step_percent: float,
    metrics: Sequence[str] | None = None,
    units: Mapping[str, str] | None = None,
    skipped: Mapping[str, str] | None = None,
) -> Tornado:
    """The ranked tornado table from metric values at the base and at each parameter × (1 ∓ p) (pure).

    Parameters
    ----------
    base : Mapping[str, Any]
        ``{metric: value}`` at the base point.
    low : Mapping[str, Mapping[str, Any]]
        ``{parameter: {metric: value}}`` at each parameter × (1 − p) (an empty mapping: a failed point).
    high : Mapping[str, Mapping[str, Any]]
        The same at × (1 + p); the parameters of ``low``, in their order, are the bars.
    step_percent : float
        p in percent [%], 0 < p < 100.
    metrics : Sequence[str] | None
        The metrics to tabulate (None: those of ``base``).
    units : Mapping[str, str] | None
        The unit of each metric (None: ``-``).
    skipped : Mapping[str, str] | None
        Parameters left out, with why (carried into the result).

    Returns
    -------
    Tornado
        Per metric: low, high, Δ = high − low and S = (Δ / base) / (2 p), ranked by |Δ|.

    Examples
    --------
    >>> t = tornado({"y": 8.0}, {"a": {"y": 7.0}, "b": {"y": 6.0}}, {"a": {"y": 9.0}, "b": {"y": 10.0}}, 25)
    >>> [(bar.parameter, bar.delta, bar.sensitivity) for bar in t.metrics[0].bars]
    [('b', 4.0, 1.0), ('a', 2.0, 0.5)]
    """
    if not 0.0 < step_percent < 100.0:
        raise DesignError("step_percent", step_percent, "> 0 and < 100")
    two_p = 2.0 * step_percent / 100.0
    names = list(base if metrics is None else metrics)
    tables = []
    for metric in names:
        y0 = finite(base.get(metric))
        bars = []
        for parameter in low:
            lo = finite(low[parameter].get(metric))
            hi = finite(high.get(parameter, {}).get(metric))
            delta = None if lo is None or hi is None else hi - lo
            s = None if delta is None or not y0 else (delta / y0) / two_p
            bars.append(TornadoBar(parameter, lo, hi, delta, s))
        ranked = sorted(bars, key=lambda b: (b.delta is None, -abs(b.delta or 0.0)))
        unit = (units or {}).get(metric, "-")
        tables.append(TornadoMetric(metric, unit, y0, tuple(ranked)))
    return Tornado(step_percent, tuple(tables), dict(skipped or {}))
