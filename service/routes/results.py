"""Results of a succeeded job: the trajectory (txt, csv, json; streamed), metrics, plot data."""

from __future__ import annotations

import zlib

from fastapi import APIRouter, Response
from fastapi.responses import StreamingResponse
from sqlmodel import select

from auvsim_core import api
from service.deps import ServicesDep, TeamDep
from service.disposition import content_disposition
from service.downloads import WRITERS
from service.jobs.blocks import Head, InMemoryRows, Rows
from service.jobs.stored_rows import StoredRows
from service.models import Job, JobResult, JobStatus
from service.problems import no_result, problem_responses
from service.routes.jobs import find_job
from service.schemas.reports import Metrics, PlotData, TrajectoryFormat

router = APIRouter(prefix="/jobs", tags=["results"], responses=problem_responses(401, 404, 422))
MEDIA = {"txt": "text/plain; charset=utf-8", "csv": "text/csv; charset=utf-8", "json": "application/json"}


def load_result(services: ServicesDep, team: TeamDep, job_id: str) -> tuple[Job, JobResult]:
    """The job and its result; 409 while it has none (queued, running, failed, cancelled)."""
    with services.db.read() as session:
        job = find_job(session, team, job_id)
        result = session.exec(select(JobResult).where(JobResult.job_pk == job.pk)).first()
    if job.status != JobStatus.succeeded.value or result is None:
        raise no_result(f"job {job_id} is {job.status}: results exist once it has succeeded", job.status)
    return job, result


@router.get(
    "/{job_id}/trajectory",
    response_class=StreamingResponse,
    responses={
        200: {
            "content": {"text/plain": {}, "text/csv": {}, "application/json": {}},
            "description": "the trajectory",
        },
        **problem_responses(409),
    },
)
def get_job_trajectory(
    job_id: str, services: ServicesDep, team: TeamDep, format: TrajectoryFormat = "txt"
) -> StreamingResponse:
    """Every output time step: txt (the paper's file, ``numpy.loadtxt`` reads it), csv or json.
    Streamed block by block, made in a worker thread; memory per download is one block."""
    job, result = load_result(services, team, job_id)
    assert job.pk is not None
    stored: Rows
    if result.trajectory_head is not None:
        stored = StoredRows(services.db, job.pk, Head.from_json(result.trajectory_head))
    else:  # stored whole, before the blocks existed
        stored = InMemoryRows(api.load_trajectory(result.trajectory))
    return StreamingResponse(
        WRITERS[format](stored),
        media_type=MEDIA[format],
        headers={"Content-Disposition": content_disposition("attachment", f"job-{job.id}.{format}")},
    )


@router.get("/{job_id}/metrics", response_model=Metrics, responses=problem_responses(409))
def get_job_metrics(job_id: str, services: ServicesDep, team: TeamDep) -> Response:
    """The maneuver's metrics (tactical diameter, advance, overshoot, …), units in the names."""
    _, result = load_result(services, team, job_id)
    return Response(result.metrics, media_type="application/json")


@router.get("/{job_id}/plot-data", response_model=PlotData, responses=problem_responses(409))
def get_job_plot_data(job_id: str, services: ServicesDep, team: TeamDep) -> Response:
    """Every plotted series, at most 2,000 points each: enough to draw the figures without rerunning."""
    _, result = load_result(services, team, job_id)
    return Response(zlib.decompress(result.plot_data), media_type="application/json")
