"""A study's bodies: the submission of each kind (sweep, sensitivity, comparison,
optimisation), the public views, the results and the kinds' tables."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from service.problems import ProblemDocument
from service.schemas.jobs import JobStatusName, RunFields, strict_with_example
from service.schemas.reports import PlotData

# -- studies: sweeps, sensitivities, comparisons, optimisations ---------------------------

StudyKind = Literal["sweep", "sensitivity", "comparison", "optimization"]
ResultsFormat = Literal["csv", "json"]
_SHORT_TURN: dict[str, Any] = {
    "design": "fig5-myring",
    "duration_s": 30.0,
    "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 1.0, "hold_depth": True},
}  # 3,000 steps a point: the examples run in moments
SCENARIO_FIELD = Field(
    description="the base scenario: a scenario document as in POST /jobs (its design inline, a shipped "
    "design's name, or left out with design_id), or a shipped scenario's name (auvsim scenarios list)"
)
DESIGN_ID_FIELD = Field(
    default=None,
    description="a stored design of the team (its current version), put inline as the scenario's design",
)
STABILITY_FIELD = Field(
    default=False, description="each point also carries the straight-run stability verdicts of its design"
)
KEEP_FIELD = Field(
    default=False,
    description="keep each point's trajectory (GET …/points/{index}/trajectory); the rows kept over "
    "all points are bounded (AUVSIM_STUDY_MAX_TRAJECTORY_ROWS)",
)


class StudyCreate(BaseModel):
    """What every study body has beside its kind's fields."""

    model_config = ConfigDict(extra="forbid")
    name: str | None = Field(default=None, description="the study's name (default: its kind)")
    description: str | None = None
    scenario: dict[str, Any] | str = SCENARIO_FIELD


class SweepCreate(StudyCreate):
    """A sweep: the scenario once per combination of the axes' values (docs/exploration-service.md)."""

    model_config = strict_with_example(
        {
            "scenario": _SHORT_TURN,
            "axes": [
                {"path": "maneuver.rudder_deg", "values": [10.0, 15.0]},
                {"path": "design.fins.rudder.area_m2", "start": 0.006, "stop": 0.01, "num": 2},
            ],
            "mode": "grid",
        }
    )
    design_id: str | None = DESIGN_ID_FIELD
    axes: list[dict[str, Any]] = Field(
        description='1 to 8 axes: {"path", "values": [...]} or {"path", "start", "stop", "num"} (grid, '
        'list), {"path", "start", "stop"} (lhs); a path names a numeric field of the scenario '
        "(maneuver.rudder_deg, speed_m_s) or of its design (design.fins.rudder.area_m2)"
    )
    mode: Literal["grid", "list", "lhs"] = Field(
        default="grid", description="grid: every combination; list: the axes zipped; lhs: Latin hypercube"
    )
    samples: int = Field(default=100, description="points of an lhs sweep")
    seed: int = Field(default=0, description="seed of an lhs sweep")
    stability: bool = STABILITY_FIELD
    keep_trajectories: bool = KEEP_FIELD


class SensitivityCreate(StudyCreate):
    """A one-at-a-time sensitivity: the base, then each parameter at × (1 − p) and × (1 + p)."""

    model_config = strict_with_example(
        {
            "scenario": _SHORT_TURN,
            "parameters": ["design.fins.rudder.area_m2", "speed_m_s"],
            "step_percent": 10.0,
            "metrics": ["advance_m", "transfer_m"],
        }
    )
    design_id: str | None = DESIGN_ID_FIELD
    parameters: list[str] = Field(
        description='paths of the fields to perturb, or "derivatives": every non-zero derivative of the '
        "base design (through design.derivatives_override.NAME)"
    )
    step_percent: float = Field(default=10.0, description="p in percent, 0 < p < 100 [%]")
    metrics: list[str] | None = Field(
        default=None, description="the metrics of the tornado table (default: the maneuver's main ones)"
    )
    stability: bool = STABILITY_FIELD
    keep_trajectories: bool = KEEP_FIELD


class ComparisonCreate(StudyCreate):
    """Designs side by side through the same scenario (the scenario's own design is replaced)."""

    model_config = strict_with_example(
        {
            "scenario": {k: v for k, v in _SHORT_TURN.items() if k != "design"},
            "designs": ["fig5-myring", "remus100"],
        }
    )
    designs: list[dict[str, Any] | str] = Field(
        description='2 to 20 designs, each a design document, a shipped design\'s name or {"design_id": '
        "ID} (a stored design of the team, its current version)"
    )
    labels: list[str] | None = Field(default=None, description="one unique label per design")
    stability: bool = STABILITY_FIELD
    keep_trajectories: bool = KEEP_FIELD


class OptimizationCreate(StudyCreate):
    """A bounded optimisation by differential evolution, with constraints (docs/exploration-service.md)."""

    model_config = strict_with_example(
        {
            "scenario": _SHORT_TURN,
            "variables": [{"path": "design.fins.rudder.area_m2", "lower": 0.005, "upper": 0.012}],
            "objective": {"metric": "advance_m", "sense": "min"},
            "constraints": [{"kind": "fin_area", "max_m2": 0.04}],
            "max_evaluations": 10,
            "popsize": 5,
            "seed": 1,
        }
    )
    design_id: str | None = DESIGN_ID_FIELD
    variables: list[dict[str, Any]] = Field(description='1 to 10 variables {"path", "lower", "upper"}')
    objective: dict[str, Any] = Field(description='{"metric": NAME, "sense": "min" | "max"}')
    constraints: list[dict[str, Any]] = Field(
        default_factory=list,
        description='{"kind": "stable", "planes": [...]}, {"kind": "buoyancy", "tolerance_n"}, '
        '{"kind": "metric", "metric", "min", "max"}, {"kind": "fin_area", "max_m2"}',
    )
    max_evaluations: int = Field(
        default=300, description="the budget of evaluated points (whole generations)"
    )
    popsize: int = Field(default=10, description="a generation has max(5, popsize × variables) points")
    seed: int = Field(default=0, description="the optimiser's seed (same seed, same points)")


class StudyLinks(BaseModel):
    self: str
    document: str = Field(description="the study document as it runs (its designs inline)")
    cancel: str
    events: str
    results: str = Field(description="one row per stored point (?format=csv|json), readable while it runs")
    plot_data: str | None = Field(
        default=None, description="a sweep: ?x=PATH&y=METRIC; a comparison: the runs"
    )
    summary: str | None = Field(
        default=None, description="the tornado table, the comparison table, or the optimisation's best"
    )
    save_design: str | None = Field(default=None, description="POST: store the best design as a new design")
    trajectory: str | None = Field(
        default=None, description="a point's kept trajectory ({index}: the point's index)"
    )


class StudyHead(BaseModel):
    """What a study's summary shows before its run fields."""

    id: str
    kind: StudyKind
    name: str
    status: JobStatusName
    progress: float = Field(ge=0.0, le=1.0, description="points done / n_points, within chunks too")
    n_points: int = Field(description="points of the study (an optimisation: its planned evaluations)")
    n_done: int = Field(description="points stored (evaluated), failed ones included")
    n_failed: int = Field(description="stored points that failed (each with its error in the results)")


class StudySummary(RunFields, StudyHead):
    """A study in a list."""

    attempts: int = Field(description="runs started (a run interrupted by a restart resumes it)")
    error: ProblemDocument | None = Field(description="why the study failed, as a problem document")


class StudyPublic(StudySummary):
    """A study with its links."""

    links: StudyLinks


class StudyPage(BaseModel):
    items: list[StudySummary]
    next_cursor: str | None


class StudyResults(BaseModel):
    """The stored points, one row each in index order (``format=json``)."""

    kind: StudyKind
    name: str
    status: JobStatusName
    n_points: int
    n_done: int
    n_failed: int
    columns: list[str] = Field(
        description="index, the fields the points set, the metrics, the design figures, the stability "
        "verdicts when asked, status, error"
    )
    units: dict[str, str] = Field(description="the unit of each metric and design figure")
    rows: list[dict[str, Any]] = Field(description="one object per point, keyed by columns")


class SweepPlotData(BaseModel):
    """A metric against an axis: a series per value of the other axes; a two-axis grid as a map too."""

    x: str
    y: str
    units: dict[str, str]
    series: list[dict[str, Any]] = Field(description="label, x, y (sorted by x; null where a point failed)")
    grid: dict[str, Any] | None = Field(
        default=None,
        description="two-axis grid: x, axis, axis_values, values[j][i] (y at axis_values[j], x[i])",
    )


class ComparisonPlotData(BaseModel):
    """Each design's run, downsampled (at most 500 instants), to overlay."""

    designs: list[str]
    plot_data: dict[str, PlotData | None] = Field(description="by label; null where the run failed")


class StudyOutcome(BaseModel):
    """The kind's table: a sensitivity's ``tornado`` and its ``plot_data``; a comparison's
    ``comparison``; an optimisation's ``best`` (with its ``design``), ``start``, ``history``,
    ``plot_data``. ``partial`` while it runs or when it was cancelled (a sensitivity, a comparison)."""

    model_config = ConfigDict(extra="allow")
    partial: bool


class SaveDesign(BaseModel):
    """How to name the stored best design (default: the base design's name + ``-optimized``)."""

    model_config = ConfigDict(extra="forbid")
    name: str | None = Field(default=None, max_length=200)
