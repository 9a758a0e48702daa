"""What the core computes for a design or a job, as the API shows it: geometry, derivatives,
metrics, plot data, open-loop stability."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

DerivativesFormat = Literal["json", "txt", "csv"]
TrajectoryFormat = Literal["txt", "csv", "json"]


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
    units: dict[str, str] = Field(description="the unit of each number above (m, m^2, m^3; - for none)")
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
