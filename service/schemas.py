"""The API's bodies: what a client sends (create / update) and what it gets back (public views).

A design document is validated by the core (``auvsim_core.api.load_design``), not copied here
as a second schema: the body is a JSON object, documented by its example, and a bad field comes
back as a 422 problem naming it. ``PUT`` replaces the whole document, so it takes the same body
as ``POST``.
"""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from auvsim_core import api
from auvsim_core.api import library
from service.problems import ProblemDocument

MAX_PAGE = 200
DEFAULT_PAGE = 50
DESIGN_EXAMPLE: dict[str, Any] = library.load("designs", "fig5-myring")
JobStatusName = Literal["queued", "running", "succeeded", "failed", "cancelled"]
DerivativesFormat = Literal["json", "txt", "csv"]
TrajectoryFormat = Literal["txt", "csv", "json"]


def _example_scenario() -> dict[str, Any]:
    if "turning" in library.names("scenarios"):
        doc = library.load("scenarios", "turning")
        doc.pop("design", None)
        return doc
    return {"maneuver": {"type": "turning", "rudder_deg": 15.0}, "duration_s": 20.0, "dt_s": 0.01}


SCENARIO_EXAMPLE = _example_scenario()


NAME_PATTERN = "^[^\\u0000-\\u001f\\u007f-\\u009f\\u2028\\u2029]+$"  # no control characters
DESIGN_SCHEMA: dict[str, Any] = {
    "required": ["hull"],
    "properties": {
        "name": {
            "type": "string",
            "minLength": 1,
            "maxLength": 200,
            "pattern": NAME_PATTERN,
            "description": "one line of printable text, not blank (default 'unnamed')",
        },
        "hull": {
            "type": "object",
            "required": ["family"],
            "properties": {"family": {"type": "string", "enum": [f["name"] for f in api.hull_families()]}},
            "description": "the hull family and its parameters (GET /catalog/hull-families)",
        },
    },
    "examples": [DESIGN_EXAMPLE],
}


class DesignCreate(BaseModel):
    """The design document (docs/architecture.md), validated by the core: only its outline is in this schema
    (see the example and ``/catalog``); a bad field is a 422 naming it."""

    model_config = ConfigDict(extra="allow", json_schema_extra=DESIGN_SCHEMA)


class DesignSummary(BaseModel):
    """A design in a list."""

    id: str
    name: str
    version: int = Field(description="grows by one at every change; the ETag is its quoted form")
    etag: str
    hull_family: str
    created_at: datetime
    updated_at: datetime


class DesignPublic(DesignSummary):
    """A stored design with its document."""

    document: dict[str, Any]


class DesignPage(BaseModel):
    items: list[DesignSummary]
    next_cursor: str | None = Field(description="pass as ?cursor= for the next page; null on the last")


class JobCreate(BaseModel):
    """A simulation job: a scenario with its design inline (``scenario.design``) or by ``design_id``."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [{"design_id": "6f1c0e7e8a9b4c3d2e1f00112233aabb", "scenario": SCENARIO_EXAMPLE}]
        },
    )
    design_id: str | None = Field(
        default=None, description="a stored design of the team (its current version)"
    )
    scenario: dict[str, Any] = Field(description="the scenario document (auvsim scenarios show NAME)")


class JobLinks(BaseModel):
    self: str
    scenario: str
    events: str
    trajectory: str | None = None
    metrics: str | None = None
    plot_data: str | None = None


class JobSummary(BaseModel):
    """A job in a list."""

    id: str
    status: JobStatusName
    progress: float = Field(ge=0.0, le=1.0)
    maneuver: str
    n_steps: int
    design_id: str | None
    design_version: int | None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    queued_s: float | None = Field(description="time from submission to the start of the last run [s]")
    run_s: float | None = Field(description="duration of the last run, until now while it runs [s]")
    attempts: int = Field(description="runs started (a run interrupted by a restart is run again)")
    cancel_requested: bool
    error: ProblemDocument | None = Field(description="why the job failed, as a problem document")


class JobPublic(JobSummary):
    """A job with its links (the scenario it runs is at ``links.scenario``)."""

    links: JobLinks


class JobPage(BaseModel):
    items: list[JobSummary]
    next_cursor: str | None


class Health(BaseModel):
    status: Literal["ok"]
    database: str
    workers: int
    busy_workers: int


class Version(BaseModel):
    name: str
    version: str
    python: str
    numpy: str
    database: str
    schema_revision: str
    auth: Literal["local", "api-keys"]


class HullProfile(BaseModel):
    """Points (x, r) of the hull's outline, nose to tail, for drawing."""

    x_m: list[float] = Field(description="distance from the nose [m]")
    r_m: list[float] = Field(description="radius of the hull there [m]")


class GeometryReport(BaseModel):
    """Hull geometry of a design document (``POST /geometry``: inline, nothing stored)."""

    model_config = ConfigDict(extra="allow")
    family: str
    length_m: float
    diameter_m: float
    volume_m3: float
    wetted_area_m2: float
    cb_from_nose_m: float
    frontal_area_m2: float
    projected_area_m2: float
    prismatic_coefficient: float
    block_coefficient: float
    length_to_diameter: float
    parameters: dict[str, float] = Field(description="the family's shape parameters, units in the names")
    profile: HullProfile


class Geometry(GeometryReport):
    """Hull geometry of a design version (``GET /designs/{id}/geometry``)."""

    design_id: str
    version: int


class Derivatives(BaseModel):
    """The derivative set of a design version (``format=json``); names are SNAME's, units in ``units``."""

    model_config = ConfigDict(extra="allow")
    design: str
    method: str
    speed_m_s: float
    sign_convention: str
    derivatives: dict[str, float] = Field(description="dimensional values, SI, by name (Xudot, Yvv, …)")
    units: dict[str, str]
    user_given: list[str] = Field(description="names whose value the design gave (derivatives_override)")
    components: dict[str, dict[str, float]] = Field(description="parts by source: body, rudders, …")
    nondimensional: dict[str, float]
    nondimensional_scaling: dict[str, str]
    added_mass_matrix_6x6: list[list[float]]
    mass_properties: dict[str, Any]
    fins: dict[str, Any]
    propeller: dict[str, Any] | None
    propeller_trim: dict[str, Any] | None
    geometry: dict[str, Any]
    assumptions: dict[str, Any]


class Metrics(BaseModel):
    """The maneuver's metrics: the members depend on the maneuver, units in their names; a metric
    that the run cannot give is null and its reason is in ``undefined``."""

    model_config = ConfigDict(extra="allow")
    __pydantic_extra__: dict[str, float | list[float] | None] = Field(init=False)
    maneuver: str
    undefined: dict[str, str] = Field(description="metric name → why it is null")


class PlotData(BaseModel):
    """Every plotted series at the same (at most 2,000) instants, units by series."""

    n_points: int
    maneuver: str
    units: dict[str, str]
    series: dict[str, list[float | None]] = Field(description="t_s, x_m, …: one value per instant")


class Eigenvalue(BaseModel):
    re: float = Field(description="real part [1/s]: < 0 decays, > 0 grows")
    im: float = Field(description="imaginary part [1/s]: the angular frequency of an oscillatory pair")


class PlaneStability(BaseModel):
    """One plane's linear model M ẋ = A x about the straight run, its roots and indices."""

    model_config = ConfigDict(extra="allow")
    states: list[str] = Field(description="the state vector x, names with units")
    eigenvalues: list[Eigenvalue] = Field(description="roots of det(λM − A), sorted by real part")
    stable: bool = Field(description="every root's real part < 0 (beyond zero_root_tolerance_per_s)")
    marginal: bool = Field(description="no root in the right half plane but one at 0")
    zero_root_tolerance_per_s: float
    verdict: str = Field(description="the plain-language verdict")
    reason: str = Field(description="why: the index signs and the neutral point")
    index: float = Field(description="horizontal C_h, vertical C_v (dimensional, SI)")
    index_nondimensional: float
    hurwitz: dict[str, float] = Field(description="Routh–Hurwitz terms: all > 0 ⇔ stable")
    characteristic_polynomial: list[float] = Field(description="det(λM − A), highest power first")
    neutral_point_from_cb_m: float = Field(description="neutral point from the CB, positive forward [m]")
    neutral_point_fraction_of_length: float
    static_margin_m: float = Field(description="x_g − x_np, > 0 when the neutral point is aft of the CG [m]")
    static_margin_fraction_of_length: float
    coefficients: dict[str, float] = Field(
        description="linear coefficients at the speed (Y_v = Yv + Yuv U …)"
    )
    coefficient_units: dict[str, str]
    mass_matrix: list[list[float]]
    system_matrix: list[list[float]]
    state_matrix_per_s: list[list[float]]


class StabilityReport(BaseModel):
    """Open-loop stability of the straight level run of a design document (``POST /stability``)."""

    model_config = ConfigDict(extra="allow")
    design: str
    method: str
    speed_m_s: float
    derivatives_speed_m_s: float
    horizontal: PlaneStability = Field(description="sway–yaw (v, r)")
    vertical: PlaneStability = Field(description="heave–pitch (w, q, θ)")
    user_given: list[str] = Field(description="derivatives the design overrode")
    model: list[str] = Field(description="the model and its assumptions, one line each")


class StabilityPublic(StabilityReport):
    """Open-loop stability of the straight level run of a design version (docs/stability.md)."""

    design_id: str
    version: int


class DerivativeJobLinks(BaseModel):
    self: str
    design: str
    cancel: str
    result: str | None = Field(
        default=None, description="the derivative table (?format=json|txt|csv), once the job has succeeded"
    )


class DerivativeJobPublic(BaseModel):
    """A derivative estimation of one design version, run in the background (BEM takes seconds)."""

    id: str
    status: JobStatusName
    design_id: str
    design_version: int = Field(description="the version whose table the job estimates")
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    attempts: int = Field(description="runs started (a run interrupted by a restart is run again)")
    error: ProblemDocument | None = Field(description="why the job failed, as a problem document")
    links: DerivativeJobLinks


# -- studies (issue 11): sweeps, sensitivities, comparisons, optimisations ---------------------------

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

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "scenario": _SHORT_TURN,
                    "axes": [
                        {"path": "maneuver.rudder_deg", "values": [10.0, 15.0]},
                        {"path": "design.fins.rudder.area_m2", "start": 0.006, "stop": 0.01, "num": 2},
                    ],
                    "mode": "grid",
                }
            ]
        },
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

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "scenario": _SHORT_TURN,
                    "parameters": ["design.fins.rudder.area_m2", "speed_m_s"],
                    "step_percent": 10.0,
                    "metrics": ["advance_m", "transfer_m"],
                }
            ]
        },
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

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "scenario": {k: v for k, v in _SHORT_TURN.items() if k != "design"},
                    "designs": ["fig5-myring", "remus100"],
                }
            ]
        },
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

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "scenario": _SHORT_TURN,
                    "variables": [{"path": "design.fins.rudder.area_m2", "lower": 0.005, "upper": 0.012}],
                    "objective": {"metric": "advance_m", "sense": "min"},
                    "constraints": [{"kind": "fin_area", "max_m2": 0.04}],
                    "max_evaluations": 10,
                    "popsize": 5,
                    "seed": 1,
                }
            ]
        },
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


class StudySummary(BaseModel):
    """A study in a list."""

    id: str
    kind: StudyKind
    name: str
    status: JobStatusName
    progress: float = Field(ge=0.0, le=1.0, description="points done / n_points, within chunks too")
    n_points: int = Field(description="points of the study (an optimisation: its planned evaluations)")
    n_done: int = Field(description="points stored (evaluated), failed ones included")
    n_failed: int = Field(description="stored points that failed (each with its error in the results)")
    design_id: str | None
    design_version: int | None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    queued_s: float | None = Field(description="time from submission to the start of the last run [s]")
    run_s: float | None = Field(description="duration of the last run, until now while it runs [s]")
    attempts: int = Field(description="runs started (a run interrupted by a restart resumes it)")
    cancel_requested: bool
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
