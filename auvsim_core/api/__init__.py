"""The small facade that the service and the CLI call: documents in, value objects out.

Each function is one stage of the one-way flow (design → geometry → derivatives → simulation →
metrics → exports), or, for :func:`simulate`, the composition of a run and its metrics into a
:class:`SimulationResult`. A module per stage: ``api/design.py`` (the design document, its hull's
geometry, the catalogs), ``api/hydrodynamics.py`` (the derivatives and the stability they give),
``api/simulation.py`` (scenarios, runs and their metrics), ``api/trajectories.py`` (a run's files
and figures), ``api/formats.py`` (every result as text, by the writers of ``export/``),
``api/exports.py`` (a design written for other simulators); the design exploration's studies are
``auvsim_core.explore``'s own functions, named here. The CLI and the service import this package,
never its modules (an import-linter contract in pyproject.toml). The later stages are imported where
they are used, so that reading a design does not load the compiled simulator.
"""

from __future__ import annotations

from auvsim_core import explore as explore  # api.explore: the studies' package, for its constants
from auvsim_core import library
from auvsim_core.api.design import fin_sections, geometry, geometry_report, hull_families, load_design
from auvsim_core.api.exports import Export, export_design, export_targets
from auvsim_core.api.formats import formatted
from auvsim_core.api.hydrodynamics import (
    derivatives,
    derivatives_table,
    model_version,
    stability,
    table_model_version,
)
from auvsim_core.api.simulation import (
    KernelCache,
    SimulationResult,
    kernel_cache,
    maneuvers,
    merge_patch,
    parse_scenario,
    scenario_schemas,
    scenario_settings,
    simulate,
    warm_up,
)
from auvsim_core.api.trajectories import (
    load_trajectory,
    plot_trajectory,
    read_trajectory_text,
    trajectory_columns,
    trajectory_npz,
    trajectory_text,
)
from auvsim_core.design import MAX_SPEED_M_S, design_fields, hydro_switches
from auvsim_core.design import section_schemas as design_schemas
from auvsim_core.design import shared_schemas as design_shared_schemas
from auvsim_core.errors import (
    AuvsimError,
    BemUnavailableError,
    DesignError,
    SimulationCancelled,
    SimulationError,
    UnknownFieldError,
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
    csv_cell,
    evaluate_points,
    load_study,
    parse_study,
    run_study,
    study_names,
    sweep_modes,
)
from auvsim_core.explore.optimize import optimize  # from its module of the same name: the package's
from auvsim_core.explore.tornado import tornado  # `optimize` and `tornado` read as the modules in the docs
from auvsim_core.export.uncertainty import uncertainty_text
from auvsim_core.hull.catalog import hull_schema
from auvsim_core.simulation.trajectory import Trajectory  # numpy only
from auvsim_core.stability import MIN_SPEED_M_S as MIN_STABILITY_SPEED_M_S  # numpy only
from auvsim_core.uncertainty import Outcome as SampleOutcome  # no simulator at import
from auvsim_core.uncertainty import (
    Sample,
    SampleResult,
    UncertaintyStudy,
    parse_uncertainty_study,
    run_uncertainty,
    summarize,
)
from auvsim_core.validate import Stored, read_stored

__all__ = [
    "MAX_POINTS",
    "MAX_SPEED_M_S",
    "MIN_STABILITY_SPEED_M_S",
    "AuvsimError",
    "BemUnavailableError",
    "ComparisonTable",
    "DesignError",
    "Export",
    "KernelCache",
    "OptimizationResult",
    "Point",
    "PointResult",
    "Sample",
    "SampleOutcome",
    "SampleResult",
    "SimulationCancelled",
    "SimulationError",
    "SimulationResult",
    "Stored",
    "Study",
    "StudyResult",
    "Tornado",
    "Trajectory",
    "UncertaintyStudy",
    "UnknownFieldError",
    "csv_cell",
    "derivatives",
    "derivatives_table",
    "design_fields",
    "design_schemas",
    "design_shared_schemas",
    "evaluate_points",
    "export_design",
    "export_targets",
    "fin_sections",
    "formatted",
    "geometry",
    "geometry_report",
    "hull_families",
    "hull_schema",
    "hydro_switches",
    "kernel_cache",
    "library",
    "load_design",
    "load_study",
    "load_trajectory",
    "maneuvers",
    "merge_patch",
    "model_version",
    "optimize",
    "parse_scenario",
    "parse_study",
    "parse_uncertainty_study",
    "plot_trajectory",
    "read_stored",
    "read_trajectory_text",
    "run_study",
    "run_uncertainty",
    "scenario_schemas",
    "scenario_settings",
    "simulate",
    "stability",
    "study_names",
    "summarize",
    "sweep_modes",
    "table_model_version",
    "tornado",
    "trajectory_columns",
    "trajectory_npz",
    "trajectory_text",
    "uncertainty_text",
    "warm_up",
]
