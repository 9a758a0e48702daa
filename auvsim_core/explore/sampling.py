"""The points of a sweep from its axes: a full grid, zipped lists, or a Latin hypercube.

``grid`` is the product of the axes (the last axis varies fastest, as ``itertools.product``);
``list`` zips axes of equal length; ``lhs`` draws ``samples`` points over the axes' ``[start, stop]``
ranges with one sample in each of ``samples`` equal strata per axis (McKay, Beckman & Conover 1979),
reproducible from ``seed`` (``scipy.stats.qmc.LatinHypercube``).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

MODE_DESCRIPTIONS = {
    "grid": "every combination of the axes' values",
    "list": "the axes' values zipped, one point per position",
    "lhs": "a Latin hypercube sample of the axes' ranges",
}
"""A sweep's modes (its ``mode``), each in a few words, the default first: the reader's choices and
the GUI's menu (``GET /catalog/sweep-modes``)."""
MODES = tuple(MODE_DESCRIPTIONS)


def sweep_modes() -> list[dict[str, str]]:
    """A sweep's modes, the default first (``GET /catalog/sweep-modes``).

    Returns
    -------
    list of dict
        Each mode's ``name`` and ``description``, as :data:`MODE_DESCRIPTIONS` declares them.

    Examples
    --------
    >>> [m["name"] for m in sweep_modes()]
    ['grid', 'list', 'lhs']
    """
    return [{"name": name, "description": text} for name, text in MODE_DESCRIPTIONS.items()]


MAX_POINTS = 10_000
"""The most points a sweep (or an optimisation's budget) may have."""


@dataclass(frozen=True)
class Axis:
    """One swept field: its path and its values, or the range an LHS samples.

    Parameters
    ----------
    path : str
        The field's dotted path in the scenario document (``explore/paths.py``).
    values : tuple[float, ...]
        The values of a grid or list axis (empty for an LHS axis).
    start, stop : float
        The range of an LHS axis, or the ends of a ``start/stop/num`` axis [the field's unit].
    """

    path: str
    values: tuple[float, ...] = ()
    start: float = math.nan
    stop: float = math.nan


def count(axes: Sequence[Axis], mode: str, samples: int) -> int:
    """How many points ``axes`` give in ``mode``.

    Parameters
    ----------
    axes : Sequence[Axis]
        The sweep's axes.
    mode : str
        ``grid``, ``list`` or ``lhs``.
    samples : int
        The number of LHS samples.

    Returns
    -------
    int
        The number of points.
    """
    if mode == "grid":
        return math.prod(len(a.values) for a in axes)
    if mode == "list":
        return len(axes[0].values)
    return samples


def sample(axes: Sequence[Axis], mode: str, samples: int, seed: int) -> list[tuple[float, ...]]:
    """The points' values, one tuple per point (in the order of ``axes``).

    Parameters
    ----------
    axes : Sequence[Axis]
        The sweep's axes.
    mode : str
        ``grid``, ``list`` or ``lhs``.
    samples : int
        The number of LHS samples.
    seed : int
        The LHS generator's seed.

    Returns
    -------
    list[tuple[float, ...]]
        The values of each point, in a fixed order.

    References
    ----------
    McKay, M. D., Beckman, R. J. & Conover, W. J. (1979). A comparison of three methods for
    selecting values of input variables in the analysis of output from a computer code.
    Technometrics 21(2), 239–245.
    """
    if mode == "grid":
        return list(itertools.product(*(a.values for a in axes)))
    if mode == "list":
        return list(zip(*(a.values for a in axes), strict=True))
    from scipy.stats import qmc

    unit = qmc.LatinHypercube(len(axes), rng=seed).random(samples)
    return [tuple(a.start + u * (a.stop - a.start) for a, u in zip(axes, row, strict=True)) for row in unit]


def linspace(start: float, stop: float, num: int) -> tuple[float, ...]:
    """``num`` evenly spaced values from ``start`` to ``stop`` inclusive (exact ends).

    Parameters
    ----------
    start : float
        First value [the field's unit].
    stop : float
        Last value [the field's unit].
    num : int
        Number of values (1: ``start`` alone).

    Returns
    -------
    tuple[float, ...]
        The values.
    """
    if num == 1:
        return (start,)
    step = (stop - start) / (num - 1)
    return tuple(stop if i == num - 1 else start + i * step for i in range(num))
