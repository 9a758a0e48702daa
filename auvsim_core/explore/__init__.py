"""Design exploration: sweeps, sensitivities, comparisons and optimisations of a scenario.

One engine, four kinds of study. A study document is read by :func:`parse_study` into a
:class:`Study`; its points ``(index, {path: value})`` (``Study.points()``) are evaluated by
:func:`evaluate_points` in the calling process, or all together by :func:`run_study` on a local
process pool, into :class:`PointResult` values gathered in a :class:`StudyResult`. An optimisation's
points come generation by generation from :func:`optimize`, which hands each generation to the
caller's ``evaluate_batch``. docs/exploration.md has the documents and the figures.
"""

from auvsim_core.explore.catalog import load_study, study_names
from auvsim_core.explore.comparison import ComparisonTable
from auvsim_core.explore.evaluate import PointResult, evaluate_points
from auvsim_core.explore.optimize import Evaluation, OptimizationResult, optimize
from auvsim_core.explore.result import StudyResult
from auvsim_core.explore.run import run_study
from auvsim_core.explore.sampling import MAX_POINTS, sweep_modes
from auvsim_core.explore.specs import Point
from auvsim_core.explore.study import KINDS, Study, parse_study
from auvsim_core.explore.tornado import Tornado, tornado
from auvsim_core.export.study import csv_cell

__all__ = [
    "KINDS",
    "MAX_POINTS",
    "ComparisonTable",
    "Evaluation",
    "OptimizationResult",
    "Point",
    "PointResult",
    "Study",
    "StudyResult",
    "Tornado",
    "csv_cell",
    "evaluate_points",
    "load_study",
    "optimize",
    "parse_study",
    "run_study",
    "study_names",
    "sweep_modes",
    "tornado",
]
