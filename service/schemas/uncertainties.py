"""An uncertainty study's bodies: the submission and the public view (docs/uncertainty.md)."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, Field

from service.problems import ProblemDocument
from service.schemas.jobs import JobStatusName, strict_with_example

_SHORT_TURN: dict[str, Any] = {
    "duration_s": 30.0,
    "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 1.0, "hold_depth": True},
}


class UncertaintyCreate(BaseModel):
    """One design (``design``), or several compared on the same samples (``designs``), through one
    scenario; ``samples`` Latin-hypercube samples of the model's inputs from ``seed``."""

    model_config = strict_with_example(
        {"design": "fig5-myring", "scenario": _SHORT_TURN, "samples": 16, "seed": 0, "indices": "none"}
    )
    name: str | None = Field(default=None, description="the study's name (default: from its designs)")
    design: dict[str, Any] | str | None = Field(
        default=None, description="a design document or a shipped design's name"
    )
    designs: list[dict[str, Any] | str] | None = Field(
        default=None, description="2 to 20 designs compared on the same samples (instead of design)"
    )
    labels: list[str] | None = Field(default=None, description="the designs' labels (default: their names)")
    scenario: dict[str, Any] | str = Field(
        description="a scenario document (its design is replaced by the study's) or a shipped scenario's name"
    )
    samples: int = Field(
        default=256,
        description="Latin-hypercube samples, in 4 independent blocks (AUVSIM_UNCERTAINTY_MAX_SAMPLES)",
    )
    seed: int = Field(default=0, description="the samples' seed: the same seed, the same samples")
    uncertainty: dict[str, Any] | None = Field(
        default=None,
        description='user spreads: {"families": {FAMILY: {"sigma"}}, "derivatives": {NAME: {"sigma"}} or '
        '[{"names", "standard_errors", "correlation"}], "inputs": {DESIGN_PATH: {"sigma"}}} (an overridden '
        "derivative without one is exact)",
    )
    indices: Literal["rbd_fast", "sobol", "none"] = Field(
        default="rbd_fast",
        description="sensitivity indices by family: rbd_fast on the samples (first order), sobol on "
        "SALib's own design (first order and total, N(g + 2) more runs), or none",
    )


class UncertaintyLimits(BaseModel):
    """What this service lets one uncertainty study ask for (the GUI's sample input is bounded by it)."""

    max_samples: int = Field(
        description="most samples of one study, its Sobol design's included (AUVSIM_UNCERTAINTY_MAX_SAMPLES)"
    )
    default_samples: int = Field(description="the samples of a request that gives none")
    indices_methods: list[str] = Field(
        description="the estimators of the indices by family, the default first"
    )


class UncertaintyLinks(BaseModel):
    self: str
    cancel: str
    events: str


class UncertaintySummary(BaseModel):
    """An uncertainty study in a list."""

    id: str
    name: str
    status: JobStatusName
    progress: float = Field(ge=0.0, le=1.0, description="samples stored / n_samples, within chunks too")
    n_samples: int = Field(description="the samples of its runs (the Sobol design's included)")
    n_done: int = Field(description="samples stored")
    n_failed: int = Field(description="stored samples of which some design's run failed")
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    attempts: int = Field(description="runs started (a run interrupted by a restart resumes it)")
    cancel_requested: bool
    error: ProblemDocument | None = Field(description="why the study failed, as a problem document")


class UncertaintyPublic(UncertaintySummary):
    """An uncertainty study with its links and, once it has ended, its result."""

    links: UncertaintyLinks
    result: dict[str, Any] | None = Field(
        description='once it has ended: {"samples", "metrics": {NAME: {"median", "p05", "p95", '
        '"mc_error", "undefined"}}, "stable_share", "indices", "uncertainty_model", …} '
        "(a comparison: designs and differences with resolved)"
    )


class UncertaintyPage(BaseModel):
    items: list[UncertaintySummary]
    next_cursor: str | None
