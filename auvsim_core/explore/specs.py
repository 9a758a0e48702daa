"""What varies in each kind of study: the specifications a study document is read into.

A sweep's axes (``explore/sampling.py``), a sensitivity's perturbed parameters, a comparison's
designs and an optimisation's variables, objective and constraints; each of the first three lists
its :class:`Point` values, ``(index, {path: value})``. ``explore/reading.py`` reads them from a
study document, ``explore/study.py`` holds them in a ``Study``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from auvsim_core.explore.sampling import Axis, sample

PLANES = ("horizontal", "vertical")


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
