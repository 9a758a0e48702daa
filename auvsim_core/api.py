"""The small facade that the service and the CLI call: documents in, value objects out.

Each function is one stage of the one-way flow (design → geometry → derivatives → simulation →
metrics → exports), or, for :func:`simulate`, the composition of a run and its metrics into a
:class:`SimulationResult`. The later stages are imported where they are used, so that reading a
design does not load the compiled simulator.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from auvsim_core import explore, library
from auvsim_core.design import MAX_SPEED_M_S, Design, parse_design
from auvsim_core.errors import (
    AuvsimError,
    BemUnavailableError,
    DesignError,
    SimulationCancelled,
    SimulationError,
)
from auvsim_core.explore import (  # no simulator at import: the studies' documents and results
    MAX_POINTS,
    ComparisonTable,
    OptimizationResult,
    Point,
    PointResult,
    Study,
    StudyResult,
    Tornado,
)
from auvsim_core.hull import FAMILIES, hull_geometry
from auvsim_core.hull.geometry import Geometry, profile_points
from auvsim_core.simulation.trajectory import Trajectory, plot_data  # numpy only

if TYPE_CHECKING:
    from auvsim_core.hydro.derivatives import Derivatives
    from auvsim_core.maneuvers.scenario import Scenario
    from auvsim_core.metrics import Metrics
    from auvsim_core.stability import Stability

from auvsim_core.stability import MIN_SPEED_M_S as MIN_STABILITY_SPEED_M_S  # numpy only

__all__ = [
    "MAX_POINTS",
    "MAX_SPEED_M_S",
    "MIN_STABILITY_SPEED_M_S",
    "AuvsimError",
    "BemUnavailableError",
    "ComparisonTable",
    "DesignError",
    "OptimizationResult",
    "Point",
    "PointResult",
    "SimulationCancelled",
    "SimulationError",
    "SimulationResult",
    "Study",
    "StudyResult",
    "Tornado",
    "Trajectory",
    "derivatives",
    "derivatives_table",
    "evaluate_points",
    "fin_sections",
    "geometry",
    "geometry_report",
    "hull_families",
    "library",
    "load_design",
    "load_study",
    "load_trajectory",
    "merge_patch",
    "optimize",
    "parse_scenario",
    "parse_study",
    "plot_trajectory",
    "read_trajectory_text",
    "run_study",
    "simulate",
    "stability",
    "study_names",
    "tornado",
    "trajectory_npz",
    "trajectory_text",
    "warm_up",
]


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """A finished simulation: the run's trajectory, its metrics and what was simulated.

    Parameters
    ----------
    scenario : Scenario
        The input.
    trajectory : Trajectory
        One row per kept step (columns of ``simulation.trajectory.COLUMNS``).
    metrics : Metrics
        Maneuver metrics (snake case with units; null with a reason when undefined).
    model : dict
        The vehicle model's numbers (``VehicleModel.summary()``) and the trim.
    elapsed_s : float
        Wall time of the run [s].
    stop_reason : str or None
        Why the run ended before ``duration_s`` (None: it did not).
    stop_time_s : float
        Simulated time at the end [s].
    """

    scenario: Scenario
    trajectory: Trajectory
    metrics: Metrics
    model: dict[str, Any] = field(default_factory=dict)
    elapsed_s: float = 0.0
    stop_reason: str | None = None
    stop_time_s: float = 0.0

    def plot_data(self, max_points: int = 2000) -> dict[str, Any]:
        """Every plotted series of the trajectory, downsampled (JSON-able).

        Parameters
        ----------
        max_points : int
            The most rows to keep (evenly spread, first and last included).

        Returns
        -------
        dict
            ``n_points``, ``maneuver``, ``units`` and ``series`` (``simulation.trajectory.plot_data``).
        """
        return plot_data(self.trajectory, max_points)

    def to_dict(self) -> dict[str, Any]:
        """Metrics, model, scenario and timing as JSON (not the rows: see ``trajectory``).

        Returns
        -------
        dict
            ``scenario``, ``metrics``, ``model``, ``n_rows``, ``elapsed_s``, ``stop_reason``,
            ``stop_time_s``.
        """
        return {
            "scenario": self.scenario.to_dict(),
            "metrics": self.metrics,
            "model": self.model,
            "n_rows": len(self.trajectory),
            "elapsed_s": self.elapsed_s,
            "stop_reason": self.stop_reason,
            "stop_time_s": self.stop_time_s,
        }


def load_design(doc: Any) -> Design:
    """Validate a design document.

    Parameters
    ----------
    doc : dict
        The design document (JSON), e.g. a shipped one from ``library.load("designs", name)``.

    Returns
    -------
    Design
        The validated design, every default filled in.

    Raises
    ------
    DesignError
        A field is missing or out of range (the error names it, its value and the allowed range).

    Examples
    --------
    >>> design = load_design(library.load("designs", "fig5-myring"))
    >>> design.name, design.hull.length_m
    ('fig5-myring', 1.6)
    """
    return parse_design(doc)


def geometry(design: Design) -> Geometry:
    """The hull's geometry (volume, areas, CB, coefficients) as its value object.

    Parameters
    ----------
    design : Design
        A validated design (:func:`load_design`).

    Returns
    -------
    Geometry
        Length, diameter, volume, wetted area, centre of buoyancy, form coefficients.

    Examples
    --------
    >>> g = geometry(load_design(library.load("designs", "fig5-myring")))
    >>> print(f"{g.volume_m3:.4f} m3, L/D {g.length_to_diameter:.2f}")
    0.0360 m3, L/D 8.51
    """
    return hull_geometry(design.hull)


def merge_patch(target: Any, patch: Any) -> Any:
    """JSON Merge Patch (RFC 7396) of a document, as scenarios apply ``design_patch``.

    Parameters
    ----------
    target : JSON value
        The document patched (not modified).
    patch : JSON value
        The patch: an object's members replace, a null member removes, anything else replaces.

    Returns
    -------
    JSON value
        The patched document.
    """
    from auvsim_core.maneuvers.scenario import merge_patch as merge

    return merge(target, patch)


def read_trajectory_text(text: str) -> Trajectory:
    """A trajectory from the paper's ``.txt`` table as ``auvsim simulate`` writes it.

    Parameters
    ----------
    text : str
        The table: the ``#`` header naming every column and unit, then the rows.

    Returns
    -------
    Trajectory
        Its columns, units, descriptions, rows and meta.

    Raises
    ------
    ValueError
        The text is not such a table.
    """
    from auvsim_core.export.trajectory import from_txt

    return from_txt(text)


def trajectory_text(trajectory: Trajectory, fmt: str) -> str:
    """``trajectory`` as the paper's ``txt`` table, ``csv`` or column-oriented ``json``.

    Parameters
    ----------
    trajectory : Trajectory
        A run's trajectory (``SimulationResult.trajectory``).
    fmt : str
        ``txt``, ``csv`` or ``json``.

    Returns
    -------
    str
        The text; a trajectory without rows gives its header alone (txt, csv) or a document with
        empty columns (json).
    """
    from auvsim_core.export.trajectory import to_csv, to_json, to_txt

    writers = {"txt": to_txt, "csv": to_csv, "json": to_json}
    if fmt not in writers:
        raise ValueError(f"format must be one of {', '.join(writers)}")
    return writers[fmt](trajectory)


def trajectory_npz(trajectory: Trajectory) -> bytes:
    """``trajectory`` in its compact, lossless form (compressed npz), read back by :func:`load_trajectory`.

    Parameters
    ----------
    trajectory : Trajectory
        A run's trajectory.

    Returns
    -------
    bytes
        The npz file's bytes.
    """
    from auvsim_core.export.trajectory import to_npz_bytes

    return to_npz_bytes(trajectory)


def load_trajectory(blob: bytes) -> Trajectory:
    """A trajectory stored in its compact form (:func:`trajectory_npz`), bit for bit.

    Parameters
    ----------
    blob : bytes
        The npz file's bytes.

    Returns
    -------
    Trajectory
        The trajectory as it was stored.
    """
    from auvsim_core.export.trajectory import from_npz_bytes

    return from_npz_bytes(blob)


def plot_trajectory(trajectory: Trajectory, out: str, title: str | None = None) -> None:
    """The paper's figure panels of ``trajectory``, written to an image file.

    Parameters
    ----------
    trajectory : Trajectory
        A run's trajectory (or one read back with :func:`read_trajectory_text`).
    out : str
        The image file; its suffix gives the format (``.png``, ``.svg``, ``.pdf``).
    title : str or None
        The figure's title (None: the scenario, maneuver and design of the trajectory's meta).
    """
    from auvsim_core.plot import plot_trajectory as plot

    plot(trajectory, out, title)


def geometry_report(design: Design, n_profile_points: int = 201) -> dict[str, Any]:
    """Hull geometry as JSON, with the profile points (x, r) for drawing.

    Parameters
    ----------
    design : Design
        A validated design.
    n_profile_points : int
        How many points of the profile, nose to tail.

    Returns
    -------
    dict
        ``Geometry.to_dict()`` and ``profile`` (the points x, r [m]).
    """
    report = hull_geometry(design.hull).to_dict()
    report["profile"] = profile_points(design.hull, n_profile_points)
    return report


def derivatives(design: Design) -> Derivatives:
    """The full derivative set of ``design`` (strip theory, the design's method, overrides applied).

    Parameters
    ----------
    design : Design
        A validated design.

    Returns
    -------
    Derivatives
        Every SNAME derivative, dimensional SI totals, with its parts, the added-mass matrix, the
        mass properties and the propeller's trim.

    Examples
    --------
    >>> result = derivatives(load_design(library.load("designs", "fig5-myring")))
    >>> print(f"Xuu = {result.values['Xuu']:.3f} kg/m")
    Xuu = -2.365 kg/m
    """
    from auvsim_core.hydro.derivatives import estimate_derivatives

    return estimate_derivatives(design)


def derivatives_table(result: Derivatives, fmt: str) -> str:
    """A derivative set as ``json``, ``txt`` or ``csv`` text.

    Parameters
    ----------
    result : Derivatives
        The set (:func:`derivatives`).
    fmt : str
        ``json``, ``txt`` or ``csv``.

    Returns
    -------
    str
        The text, every derivative with its unit.
    """
    from auvsim_core.hydro.tables import derivatives_to_csv, derivatives_to_json, derivatives_to_text

    writers = {"json": derivatives_to_json, "txt": derivatives_to_text, "csv": derivatives_to_csv}
    if fmt not in writers:
        raise ValueError(f"format must be one of {', '.join(writers)}")
    return writers[fmt](result)


def stability(design: Design, speed_m_s: float = 1.0) -> Stability:
    """Open-loop stability of the straight level run of ``design``.

    The linearised sway–yaw and heave–pitch models, their eigenvalues, the stability indices, the
    neutral points and a verdict per plane (``auvsim_core/stability.py``, docs/stability.md).

    Parameters
    ----------
    design : Design
        A validated design.
    speed_m_s : float
        Speed of the straight run [m/s], in (0, 20].

    Returns
    -------
    Stability
        The ``horizontal`` and ``vertical`` planes, each with its roots, indices and verdict.

    Raises
    ------
    DesignError
        A speed outside (0, 20] m/s.

    Examples
    --------
    >>> result = stability(load_design(library.load("designs", "fig5-myring")), speed_m_s=1.0)
    >>> len(result.horizontal.eigenvalues), len(result.vertical.eigenvalues)
    (2, 3)
    """
    from auvsim_core.stability import stability as analyse

    return analyse(derivatives(design), design, speed_m_s)


def parse_scenario(doc: Any) -> Scenario:
    """Validate a scenario document (its design included).

    Parameters
    ----------
    doc : dict
        The scenario document (JSON): ``design`` (a document or a shipped name), ``maneuver``,
        speeds, times, current, integrator.

    Returns
    -------
    Scenario
        The validated scenario, with its number of steps.

    Raises
    ------
    DesignError
        A field of the scenario or of its design is missing or out of range.

    Examples
    --------
    >>> doc = {"design": "fig5-myring", "maneuver": {"type": "turning"}, "duration_s": 30}
    >>> scenario = parse_scenario(doc)
    >>> scenario.name, scenario.n_steps
    ('fig5-myring-turning', 3000)
    """
    from auvsim_core.maneuvers.scenario import parse_scenario as parse

    return parse(doc)


def simulate(
    scenario: Scenario,
    progress: Callable[[float], None] | None = None,
    should_cancel: Callable[[], bool] | None = None,
) -> SimulationResult:
    """Run ``scenario`` and measure its maneuver: the run, then its metrics.

    Parameters
    ----------
    scenario : Scenario
        A validated scenario (:func:`parse_scenario`).
    progress : callable or None
        Told the fraction done [-], ``progress(fraction)``, about every 1 % of the run.
    should_cancel : callable or None
        Asked as often; returning True stops the run with SimulationCancelled.

    Returns
    -------
    SimulationResult
        The trajectory, the metrics, the model's numbers and how the run ended.

    Raises
    ------
    SimulationError
        The state diverged (the message names the time and the state).
    SimulationCancelled
        ``should_cancel()`` returned True.

    Examples
    --------
    >>> doc = {"design": "fig5-myring", "maneuver": {"type": "turning"}, "duration_s": 30}
    >>> scenario = parse_scenario(doc)
    >>> result = simulate(scenario)
    >>> len(result.trajectory), result.stop_reason
    (3001, None)
    >>> print(f"advance {result.metrics['advance_m']:.2f} m")
    advance 6.47 m
    """
    from auvsim_core.metrics import compute_metrics
    from auvsim_core.simulation.runner import run

    done = run(scenario, progress=progress, should_cancel=should_cancel)
    return SimulationResult(
        done.scenario,
        done.trajectory,
        compute_metrics(done),
        done.model,
        done.elapsed_s,
        done.stop_reason,
        done.stop_time_s,
    )


def warm_up() -> float:
    """Load (or, the first time after an install, compile) the simulator's kernels.

    numba caches the compiled kernels on disk (``cache=True``): the first call after an install
    compiles for several seconds, later processes load them in well under one.

    Returns
    -------
    float
        The seconds it took [s].
    """
    import time

    began = time.perf_counter()
    simulate(parse_scenario({"design": "fig5-myring", "maneuver": {"type": "straight"}, "duration_s": 0.05}))
    return time.perf_counter() - began


def hull_families() -> list[dict[str, object]]:
    """The hull-family catalog: each family with its parameters, units, defaults and ranges.

    Returns
    -------
    list of dict
        One document per family (``myring``, ``suboff``, …).
    """
    return [family.to_dict() for family in FAMILIES.values()]


def fin_sections() -> list[dict[str, object]]:
    """The fin-section catalog (thickness ratio, lift model, stall angle).

    Returns
    -------
    list of dict
        One document per section, with the lift models.
    """
    from auvsim_core.fins.sections import catalog

    return catalog()


# ------------------------------------------------------------------ design exploration (issue 11)


def parse_study(doc: Any, kind: str) -> Study:
    """Validate a study document of ``kind`` (sweep, sensitivity, comparison, optimization).

    Parameters
    ----------
    doc : Any
        The study document (docs/exploration.md); its ``scenario`` as :func:`parse_scenario` reads it.
    kind : str
        ``sweep``, ``sensitivity``, ``comparison`` or ``optimization``.

    Returns
    -------
    Study
        The study; ``Study.points()`` lists the points of the first three kinds. Raises DesignError
        naming the field of the study document (``axes[1].path``).
    """
    return explore.parse_study(doc, kind)


def evaluate_points(
    study: Study,
    points: Sequence[Point],
    should_cancel: Callable[[], bool] | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> list[PointResult]:
    """Evaluate a chunk of a study's points in this process (a failed point is a result, not a raise).

    Parameters
    ----------
    study : Study
        The study of the points.
    points : Sequence[Point]
        ``(index, assignments)`` pairs, e.g. a slice of ``study.points()``.
    should_cancel : Callable[[], bool] | None
        Asked between points; True stops.
    progress : Callable[[int, int], None] | None
        Told ``(done, len(points))`` after each point.

    Returns
    -------
    list[PointResult]
        One result per point in order; when cancelled, those finished.
    """
    return explore.evaluate_points(study, points, should_cancel, progress)


def run_study(
    study: Study,
    workers: int | None = None,
    chunk_size: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    should_cancel: Callable[[], bool] | None = None,
) -> StudyResult:
    """Run a whole study on a local process pool (``workers=1``: in this process).

    Parameters
    ----------
    study : Study
        A study of any kind.
    workers : int | None
        Worker processes (None: one per CPU, at most one per 25 points).
    chunk_size : int | None
        Points per task (None: about 4 tasks per worker, at most 50 points each).
    progress : Callable[[int, int], None] | None
        Told ``(done, total)`` as points finish.
    should_cancel : Callable[[], bool] | None
        True stops the study; the result holds the points finished.

    Returns
    -------
    StudyResult
        The points' results in order, with the kind's table (``tornado()``, ``comparison()``,
        ``optimization``).
    """
    return explore.run_study(study, workers, chunk_size, progress, should_cancel)


def tornado(
    base: Mapping[str, Any],
    low: Mapping[str, Mapping[str, Any]],
    high: Mapping[str, Mapping[str, Any]],
    step_percent: float,
    metrics: Sequence[str] | None = None,
    units: Mapping[str, str] | None = None,
    skipped: Mapping[str, str] | None = None,
) -> Tornado:
    """The ranked tornado table from metric values at the base and at each parameter × (1 ∓ p).

    Parameters
    ----------
    base : Mapping[str, Any]
        ``{metric: value}`` at the base point.
    low : Mapping[str, Mapping[str, Any]]
        ``{parameter: {metric: value}}`` at × (1 − p).
    high : Mapping[str, Mapping[str, Any]]
        ``{parameter: {metric: value}}`` at × (1 + p).
    step_percent : float
        p in percent [%].
    metrics : Sequence[str] | None
        The metrics to tabulate (None: those of ``base``).
    units : Mapping[str, str] | None
        Each metric's unit.
    skipped : Mapping[str, str] | None
        Parameters left out, with why.

    Returns
    -------
    Tornado
        Per metric: low, high, Δ = high − low and S = (Δ / base) / (2 p), ranked by |Δ|.
    """
    return explore.tornado(base, low, high, step_percent, metrics, units, skipped)


def optimize(
    study: Study, evaluate_batch: Callable[[list[Point]], Sequence[PointResult | Mapping[str, Any]]]
) -> OptimizationResult:
    """Solve an optimisation study by differential evolution, a generation per ``evaluate_batch`` call.

    Parameters
    ----------
    study : Study
        An optimisation study.
    evaluate_batch : Callable[[list[Point]], Sequence[PointResult | Mapping[str, Any]]]
        Given a generation's points, their results in order (``PointResult`` or its ``to_dict()``);
        e.g. ``lambda points: evaluate_points(study, points)``. Same seed and same results: same points.

    Returns
    -------
    OptimizationResult
        The history, the best feasible point, its metrics and its design document.
    """
    return explore.optimize(study, evaluate_batch)


def study_names() -> list[str]:
    """The names of the example studies shipped with the package.

    Returns
    -------
    list[str]
        Sorted names.
    """
    return explore.study_names()


def load_study(name: str) -> dict[str, Any]:
    """A shipped example study document (its ``kind`` says which).

    Parameters
    ----------
    name : str
        One of :func:`study_names`.

    Returns
    -------
    dict[str, Any]
        A fresh copy of the document.
    """
    return explore.load_study(name)
