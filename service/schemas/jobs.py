"""A simulation job's and a derivative job's bodies: the submission and the public views, with the
run fields a job shares with a study (:class:`RunFields`)."""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, WithJsonSchema

from auvsim_core.api import library
from service.problems import ProblemDocument

JobStatusName = Literal["queued", "running", "succeeded", "failed", "cancelled"]


def _example_scenario() -> dict[str, Any]:
    if "turning" in library.names("scenarios"):
        doc = library.load("scenarios", "turning")
        doc.pop("design", None)
        return doc
    return {"maneuver": {"type": "turning", "rudder_deg": 15.0}, "duration_s": 20.0, "dt_s": 0.01}


SCENARIO_EXAMPLE = _example_scenario()
SCENARIO_REF = "#/components/schemas/Scenario"
"""The scenario document's schema, among those of ``api.scenario_schemas`` (``service.app.contract``)."""
SCENARIO_SCHEMA = {
    "allOf": [{"$ref": SCENARIO_REF}],  # a bare $ref would be resolved by pydantic, which has not got it
    "description": "the scenario document (auvsim scenarios show NAME), read and checked by the core",
}


def strict_with_example(example: dict[str, Any]) -> ConfigDict:
    """A body's config: a member it does not declare is refused (422); ``example`` is its schema's."""
    return ConfigDict(extra="forbid", json_schema_extra={"examples": [example]})


class JobCreate(BaseModel):
    """A simulation job: a scenario with its design inline (``scenario.design``) or by ``design_id``."""

    model_config = strict_with_example(
        {"design_id": "6f1c0e7e8a9b4c3d2e1f00112233aabb", "scenario": SCENARIO_EXAMPLE}
    )
    design_id: str | None = Field(
        default=None, description="a stored design of the team (its current version)"
    )
    scenario: Annotated[dict[str, Any], WithJsonSchema(SCENARIO_SCHEMA)]


class JobLinks(BaseModel):
    self: str
    scenario: str
    events: str
    trajectory: str | None = None
    metrics: str | None = None
    plot_data: str | None = None


class RunFields(BaseModel):
    """The members a job's and a study's summary share (``routes.runs.summary_of``): the stored design
    it runs, its times, attempts, cancel flag and error. A summary lists them after its own, which
    come from its second base (pydantic orders fields from the last base to the first)."""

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


class JobHead(BaseModel):
    """What a job's summary shows before its run fields."""

    id: str
    status: JobStatusName
    progress: float = Field(ge=0.0, le=1.0)
    maneuver: str
    n_steps: int


class JobSummary(RunFields, JobHead):
    """A job in a list."""


class JobPublic(JobSummary):
    """A job with its links (the scenario it runs is at ``links.scenario``)."""

    links: JobLinks


class JobPage(BaseModel):
    items: list[JobSummary]
    next_cursor: str | None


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
