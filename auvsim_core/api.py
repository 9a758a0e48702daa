"""The small facade that the service and the CLI call: documents in, value objects out.

Each function is one stage of the one-way flow (design → geometry → derivatives → simulation).
The later stages are imported where they are used, so that reading a design does not load the
compiled simulator.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from auvsim_core import explore, library
from auvsim_core.design import Design, parse_design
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
from auvsim_core.export.trajectory import Trajectory  # numpy only: the simulation's value object
from auvsim_core.hull import FAMILIES, hull_geometry
from auvsim_core.hull.geometry import Geometry, profile_points

if TYPE_CHECKING:
    from auvsim_core.hydro.derivatives import Derivatives
    from auvsim_core.maneuvers.scenario import Scenario
    from auvsim_core.simulation.runner import SimulationResult
    from auvsim_core.stability import Stability

__all__ = [
    "MAX_POINTS",
    "AuvsimError",
    "BemUnavailableError",
    "ComparisonTable",
    "DesignError",
    "OptimizationResult",
    "Point",
    "PointResult",
    "SimulationCancelled",
    "SimulationError",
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
    "warm_up",
]


def load_design(doc: Any) -> Design:
    """Validate a design document (raises DesignError naming the field)."""
    return parse_design(doc)


def geometry(design: Design) -> Geometry:
    """The hull's geometry (volume, areas, CB, coefficients) as its value object."""
    return hull_geometry(design.hull)


def merge_patch(target: Any, patch: Any) -> Any:
    """JSON Merge Patch (RFC 7396) of a document, as scenarios apply ``design_patch``."""
    from auvsim_core.maneuvers.scenario import merge_patch as merge

    return merge(target, patch)


def read_trajectory_text(text: str) -> Trajectory:
    """A trajectory from the paper's ``.txt`` table as ``auvsim simulate`` writes it (ValueError if not)."""
    return Trajectory.from_txt(text)


def plot_trajectory(trajectory: Trajectory, out: str, title: str | None = None) -> None:
    """The paper's figure panels of ``trajectory``, written to the image file ``out``."""
    from auvsim_core.plot import plot_trajectory as plot

    plot(trajectory, out, title)


def geometry_report(design: Design, n_profile_points: int = 201) -> dict[str, Any]:
    """Hull geometry as JSON, with the profile points (x, r) for drawing."""
    report = hull_geometry(design.hull).to_dict()
    report["profile"] = profile_points(design.hull, n_profile_points)
    return report


def derivatives(design: Design) -> Derivatives:
    """The full derivative set of ``design`` (strip theory, the design's method, overrides applied)."""
    from auvsim_core.hydro.derivatives import estimate_derivatives

    return estimate_derivatives(design)


def derivatives_table(result: Derivatives, fmt: str) -> str:
    """``result`` as ``json``, ``txt`` or ``csv`` text."""
    from auvsim_core.hydro.tables import derivatives_to_csv, derivatives_to_json, derivatives_to_text

    writers = {"json": derivatives_to_json, "txt": derivatives_to_text, "csv": derivatives_to_csv}
    if fmt not in writers:
        raise ValueError(f"format must be one of {', '.join(writers)}")
    return writers[fmt](result)


def stability(design: Design, speed_m_s: float = 1.0) -> Stability:
    """Open-loop stability of the straight level run of ``design`` at ``speed_m_s`` [m/s].

    The linearised sway–yaw and heave–pitch models, their eigenvalues, the stability indices, the
    neutral points and a verdict per plane (``auvsim_core/stability.py``, docs/stability.md).
    Raises DesignError for a speed outside (0, 20] m/s.
    """
    from auvsim_core.stability import stability as analyse

    return analyse(derivatives(design), design, speed_m_s)


def parse_scenario(doc: Any) -> Scenario:
    """Validate a scenario document (its design included)."""
    from auvsim_core.maneuvers.scenario import parse_scenario as parse

    return parse(doc)


def simulate(
    scenario: Scenario,
    progress: Callable[[float], None] | None = None,
    should_cancel: Callable[[], bool] | None = None,
) -> SimulationResult:
    """Run ``scenario``; ``progress(fraction)`` now and then, ``should_cancel()`` True stops it."""
    from auvsim_core.simulation.runner import simulate as run

    return run(scenario, progress=progress, should_cancel=should_cancel)


def warm_up() -> float:
    """Load (or, the first time after an install, compile) the simulator's kernels; seconds it took.

    numba caches the compiled kernels on disk (``cache=True``): the first call after an install
    compiles for several seconds, later processes load them in well under one.
    """
    import time

    began = time.perf_counter()
    simulate(parse_scenario({"design": "fig5-myring", "maneuver": {"type": "straight"}, "duration_s": 0.05}))
    return time.perf_counter() - began


def load_trajectory(blob: bytes) -> Trajectory:
    """A trajectory stored in its compact form, ``Trajectory.to_npz_bytes()`` (lossless)."""
    return Trajectory.from_npz_bytes(blob)


def hull_families() -> list[dict[str, object]]:
    """The hull-family catalog: each family with its parameters, units, defaults and ranges."""
    return [family.to_dict() for family in FAMILIES.values()]


def fin_sections() -> list[dict[str, object]]:
    """The fin-section catalog (thickness ratio, lift model, stall angle)."""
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
