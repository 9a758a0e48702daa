"""Shared pieces of the maneuver metrics: a result set with reasons for undefined values, fits, crossings."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

STEADY_BAND = 0.05  # a signal is steady once it stays within 5 % of its final value
FINAL_WINDOW = 0.2  # the final value is the mean over the last 20 % of the maneuver


UNIT_SUFFIXES = (
    ("_deg_s", "deg/s"), ("_m_s", "m/s"), ("_L_per_10s", "L per 10 s"), ("_fraction", "-"), ("_deg", "deg"),
    ("_rpm", "rpm"), ("_kg", "kg"), ("_m", "m"), ("_L", "L (hull lengths)"), ("_s", "s"), ("_n", "N"),
)  # fmt: skip
"""A metric's unit, from the suffix of its snake-case name (longest suffixes first)."""


def unit_of(name: str) -> str:
    """The unit of a metric, from the suffix of its name.

    Parameters
    ----------
    name : str
        A metric's snake-case name (``tactical_diameter_m``).

    Returns
    -------
    str
        Its unit (``m``), ``-`` when its name carries none (e.g. ``turn_direction``).
    """
    return next((unit for suffix, unit in UNIT_SUFFIXES if name.endswith(suffix)), "-")


def label_of(name: str) -> str:
    """A metric's name without its unit's suffix, in words: what a table heads its row with.

    Parameters
    ----------
    name : str
        A metric's snake-case name (``tactical_diameter_m``).

    Returns
    -------
    str
        ``tactical diameter``; the name in words when it carries no unit (``turn direction``).
    """
    suffix = next((suffix for suffix, _ in UNIT_SUFFIXES if name.endswith(suffix)), "")
    return name[: len(name) - len(suffix)].replace("_", " ")


class Metrics(dict[str, Any]):
    """A run's maneuver metrics: a dict of ``name: value`` (null when undefined), as JSON has it,
    with the reasons and units beside (like python-control's response objects).

    Keys: ``maneuver``, every metric, and ``undefined`` (``name: reason``). ``figures`` are the metrics
    alone, ``reasons`` why those that are None are undefined, ``units`` each metric's unit.
    """

    @property
    def figures(self) -> dict[str, Any]:
        return {k: v for k, v in self.items() if k not in ("maneuver", "undefined")}

    @property
    def reasons(self) -> dict[str, str]:
        return dict(self.get("undefined", {}))

    @property
    def units(self) -> dict[str, str]:
        return {name: unit_of(name) for name in self.figures}

    def table(self) -> list[tuple[str, Any, str, str]]:
        """The metrics as rows, in order: what a report prints.

        Returns
        -------
        list of (str, value, str, str)
            (name, value, unit, reason) of each metric; the reason is empty unless it is undefined.
        """
        return [(k, v, unit_of(k), self.reasons.get(k, "")) for k, v in self.figures.items()]

    def to_dict(self) -> dict[str, Any]:
        """The plain JSON document.

        Returns
        -------
        dict
            ``maneuver``, every metric and ``undefined``, as they are.
        """
        return dict(self)


@dataclass
class MetricSet:
    """Snake-case metrics with units; an undefined metric is None with the reason in ``undefined``."""

    maneuver: str
    values: dict[str, Any] = field(default_factory=dict)
    undefined: dict[str, str] = field(default_factory=dict)

    def put(self, key: str, value: float | None, reason: str = "") -> None:
        """Set metric ``key``; a None or non-finite value is stored as None with its reason.

        Parameters
        ----------
        key : str
            The metric's snake-case name with its unit suffix.
        value : float or None
            Its value [the unit of its suffix]; None (or not finite) when undefined.
        reason : str
            Why it is undefined (``not finite`` if not given).
        """
        if value is None or not math.isfinite(float(value)):
            self.values[key] = None
            self.undefined[key] = reason or "not finite"
        else:
            self.values[key] = float(value)
            self.undefined.pop(key, None)

    def to_dict(self) -> Metrics:
        """The set as the run's metrics.

        Returns
        -------
        Metrics
            ``maneuver``, the values in the order they were put, and ``undefined``.
        """
        return Metrics({"maneuver": self.maneuver, **self.values, "undefined": dict(self.undefined)})


def crossing_time(t: FloatArray, s: FloatArray, level: float, start: int = 0) -> float | None:
    """First time from index ``start`` on where ``s`` reaches ``level`` (linearly interpolated).

    Parameters
    ----------
    t : (n,) float array
        Times [s].
    s : (n,) float array
        The signal [any unit].
    level : float
        The level to reach [the unit of ``s``].
    start : int
        The first index searched.

    Returns
    -------
    float or None
        The time of the first sample at or above ``level``, interpolated from the sample before
        [s]; None if it never gets there.
    """
    above = np.nonzero(s[start:] >= level)[0]
    if above.size == 0:
        return None
    j = start + int(above[0])
    if j == start or s[j] == level:
        return float(t[j])
    f = (level - s[j - 1]) / (s[j] - s[j - 1])
    return float(t[j - 1] + f * (t[j] - t[j - 1]))


def value_at(t: FloatArray, a: FloatArray, time: float) -> float:
    """The value of ``a`` at ``time``, linearly interpolated.

    Parameters
    ----------
    t : (n,) float array
        Increasing times [s].
    a : (n,) float array
        The signal [any unit].
    time : float
        When [s] (held at the end values outside ``t``).

    Returns
    -------
    float
        ``a`` at ``time`` [the unit of ``a``].
    """
    return float(np.interp(time, t, a))


def settle_index(s: FloatArray, final: float, band: float) -> int | None:
    """First index after which ``|s − final| <= band`` for good.

    Parameters
    ----------
    s : (n,) float array
        The signal [any unit].
    final : float
        Its final value [the unit of ``s``].
    band : float
        Half-width of the band around ``final`` [the unit of ``s``].

    Returns
    -------
    int or None
        The index; None if the last sample is outside the band.
    """
    outside = np.nonzero(np.abs(s - final) > band)[0]
    if outside.size == 0:
        return 0
    last = int(outside[-1])
    return None if last == s.size - 1 else last + 1


def fit_circle(x: FloatArray, y: FloatArray) -> tuple[float, float, float]:
    """Least-squares circle through the points (Kåsa 1976).

    Parameters
    ----------
    x, y : (n,) float array
        Coordinates of the points [m].

    Returns
    -------
    tuple of three float
        Centre x, centre y and radius [m].

    References
    ----------
    Kåsa, I. (1976). A circle fitting procedure and its error analysis. IEEE Transactions on
    Instrumentation and Measurement, IM-25(1), 8–14.
    """
    # Kåsa's linear least squares, x² + y² = 2 a u + 2 b v + c in coordinates about the points' mean
    # (u, v): its normal equations, 3 × 3, are then well conditioned, and a solve of them costs a
    # few sums over the points where a QR/SVD least squares of the n × 3 system costs the most. The
    # sums are numpy's own (np.sum of products), not BLAS dot products: OpenBLAS hands a dot of a
    # turn's ~20,000 points to its threads, which took about 25 ms of CPU a fit against 1 ms on one
    # thread on a loaded machine (timed apart; a sample's metrics 13.3 ms against 2.2 ms in
    # bench/uncertainty.py's breakdown), and make the last digit depend on the thread count.
    x0, y0 = float(np.mean(x)), float(np.mean(y))
    u, v = x - x0, y - y0
    w = u * u + v * v
    n = float(u.size)
    suu, suv, svv = float(np.sum(u * u)), float(np.sum(u * v)), float(np.sum(v * v))
    normal = np.array([[suu, suv, 0.0], [suv, svv, 0.0], [0.0, 0.0, n]])  # Σu = Σv = 0 about the mean
    rhs = np.array([float(np.sum(u * w)), float(np.sum(v * w)), float(np.sum(w))])
    sol = np.linalg.solve(normal, rhs)
    cu, cv = sol[0] / 2.0, sol[1] / 2.0
    return x0 + cu, y0 + cv, float(math.sqrt(sol[2] + cu * cu + cv * cv))


def steady_window(t: FloatArray, rate: FloatArray, i0: int) -> tuple[int | None, float, str]:
    """Where ``rate`` becomes steady after index ``i0``.

    The final value is the mean over the last 20 % of the samples from ``i0``; the signal is
    steady from the first index after which it stays within 5 % of it.

    Parameters
    ----------
    t : (n,) float array
        Times [s].
    rate : (n,) float array
        The signal, e.g. the yaw rate [deg/s].
    i0 : int
        Index of the start of the maneuver.

    Returns
    -------
    tuple
        (first steady index or None, final value [the unit of ``rate``], reason if not steady).
    """
    seg = rate[i0:]
    n_final = max(2, int(FINAL_WINDOW * seg.size))
    final = float(np.mean(seg[-n_final:]))
    if abs(final) < 1e-9:
        return None, final, "the signal settles at zero"
    j = settle_index(seg, final, STEADY_BAND * abs(final))
    if j is None or j >= seg.size - n_final // 2:
        return None, final, "not steady (within 5 %) by the end of the run; run longer"
    return i0 + j, final, ""
