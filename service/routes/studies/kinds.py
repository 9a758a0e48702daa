"""Each kind of study's own routes: its submission (with its body), a sweep's and a comparison's
plot data, an optimisation's ``save-design``; and the four routers for the app (:func:`routers`).

This module does not use ``from __future__ import annotations`` (see :mod:`.family_routes`)."""

import dataclasses
import json
from typing import Annotated, Any

from fastapi import APIRouter, Query, Response

from auvsim_core import api
from auvsim_core.api import DesignError
from service.deps import ServicesDep, TeamDep
from service.jobs import study_queue
from service.models import Design, JobStatus
from service.problems import design_problem, links, no_result, problem_responses
from service.routes import designs
from service.routes.studies.families import (
    COMPARISON,
    FAMILIES,
    OPTIMIZATION,
    SENSITIVITY,
    SWEEP,
    Family,
    load,
    parsed,
)
from service.routes.studies.family_routes import family_router
from service.routes.studies.results import stored_points
from service.routes.studies.submission import IdempotencyKey, submit
from service.schemas.designs import DesignCreate, DesignPublic
from service.schemas.studies import (
    ComparisonCreate,
    ComparisonPlotData,
    OptimizationCreate,
    SaveDesign,
    SensitivityCreate,
    StudyPublic,
    SweepCreate,
    SweepPlotData,
)

SWEEPS, SENSITIVITIES, COMPARISONS, OPTIMIZATIONS = (family_router(f) for f in FAMILIES)


def _create_links(family: Family) -> dict[int | str, dict[str, Any]]:
    one = family.one
    operations = [f"get_{one}", f"get_{one}_document", f"cancel_{one}", f"stream_{one}_events"]
    operations.append(f"get_{one}_results")
    if family.summary:
        operations.append(f"get_{one}_summary")
    if family.trajectories:
        operations.append(f"get_{one}_point_trajectory")
    if family.kind in ("sweep", "comparison"):
        operations.append(f"get_{one}_plot_data")
    if family.save_design:
        operations.append("save_optimization_design")
    return {**problem_responses(400, 413, 429), **links(202, "study_id", *operations)}


@SWEEPS.post("", status_code=202, name="create_sweep", responses=_create_links(SWEEP))
def create_sweep(
    body: SweepCreate,
    services: ServicesDep,
    team: TeamDep,
    response: Response,
    idempotency_key: IdempotencyKey = None,
) -> StudyPublic:
    """Queue a sweep: the scenario once per combination of the axes' values (grid), the axes zipped
    (list) or sampled (lhs); at most 10,000 points, each within the job step limit. 202 with its
    Location; follow ``/sweeps/{id}/events``, read ``/sweeps/{id}/results`` (also while it runs)."""
    return submit(SWEEP, body, services, team, response, idempotency_key)


@SWEEPS.get("/{study_id}/plot-data", name="get_sweep_plot_data", response_model=SweepPlotData)
def get_sweep_plot_data(
    study_id: str,
    services: ServicesDep,
    team: TeamDep,
    x: Annotated[str, Query(max_length=200, description="an axis's path")],
    y: Annotated[str, Query(max_length=200, description="a metric or design figure")],
) -> Any:
    """Metric ``y`` against axis ``x`` over the stored points: a series per value of the other axes
    (sorted by x; null where a point failed); a grid of two axes as a map too (``grid``)."""
    row = load(services, team, SWEEP, study_id)
    assert row.pk is not None
    study = parsed(row)
    kept: list[api.PointResult] = []  # each point with y alone of its metrics: 10,000 points are light
    known: dict[str, None] = {}
    for page in study_queue.pages(services.db, row.pk):
        for p in page:
            known |= dict.fromkeys([*p.figures, *p.properties])
            only_y = {k: v for k, v in p.metrics.items() if k in ("maneuver", y)}
            kept.append(dataclasses.replace(p, metrics=only_y, stability=None))
    if y not in known:  # the core's refusal, naming every metric the points have
        fields = dict.fromkeys(study.columns, 0.0)
        kept = [api.PointResult(-1, fields, "ok", {"maneuver": study.maneuver, **dict.fromkeys(known)})]
    try:
        return api.StudyResult(study, tuple(kept)).plot_data(x, y)
    except DesignError as exc:
        raise design_problem(exc, "query.") from exc


@SENSITIVITIES.post("", status_code=202, name="create_sensitivity", responses=_create_links(SENSITIVITY))
def create_sensitivity(
    body: SensitivityCreate,
    services: ServicesDep,
    team: TeamDep,
    response: Response,
    idempotency_key: IdempotencyKey = None,
) -> StudyPublic:
    """Queue a one-at-a-time sensitivity: the base scenario, then each parameter at × (1 − p) and
    × (1 + p); its summary is the tornado table. 202 with its Location."""
    return submit(SENSITIVITY, body, services, team, response, idempotency_key)


@COMPARISONS.post("", status_code=202, name="create_comparison", responses=_create_links(COMPARISON))
def create_comparison(
    body: ComparisonCreate,
    services: ServicesDep,
    team: TeamDep,
    response: Response,
    idempotency_key: IdempotencyKey = None,
) -> StudyPublic:
    """Queue a comparison: the same scenario for each of 2 to 20 designs (documents, shipped names or
    stored ``{"design_id": …}``); its summary is the table side by side, ``plot-data`` the runs."""
    return submit(COMPARISON, body, services, team, response, idempotency_key)


@COMPARISONS.get("/{study_id}/plot-data", name="get_comparison_plot_data", response_model=ComparisonPlotData)
def get_comparison_plot_data(study_id: str, services: ServicesDep, team: TeamDep) -> Any:
    """Each design's run, downsampled to at most 500 instants (the series of a job's plot data), to
    overlay; null for a design whose run failed or is not stored yet."""
    row = load(services, team, COMPARISON, study_id)
    table = api.StudyResult(parsed(row), stored_points(services, row, plot_data=True)).comparison()
    return {"designs": list(table.labels), "plot_data": table.plot_data}


@OPTIMIZATIONS.post("", status_code=202, name="create_optimization", responses=_create_links(OPTIMIZATION))
def create_optimization(
    body: OptimizationCreate,
    services: ServicesDep,
    team: TeamDep,
    response: Response,
    idempotency_key: IdempotencyKey = None,
) -> StudyPublic:
    """Queue an optimisation: differential evolution over the variables' bounds, generation by
    generation, minimising or maximising the objective metric under the constraints; its summary
    holds the best design. 202 with its Location."""
    return submit(OPTIMIZATION, body, services, team, response, idempotency_key)


@OPTIMIZATIONS.post(
    "/{study_id}/save-design",
    status_code=201,
    name="save_optimization_design",
    response_model=DesignPublic,
    responses=problem_responses(409),
)
def save_optimization_design(
    study_id: str, services: ServicesDep, team: TeamDep, body: SaveDesign | None = None
) -> Response:
    """Store the optimisation's best design as a new design of the team (201 + Location + ETag).
    To make it the next version of the stored design instead, PUT ``summary.best.design`` to
    ``/designs/{design_id}`` with its ``If-Match``."""
    row = load(services, team, OPTIMIZATION, study_id)
    best = json.loads(row.result or "{}").get("best")
    if row.status != JobStatus.succeeded.value or not best:
        why = "found no feasible design" if row.status == JobStatus.succeeded.value else f"is {row.status}"
        raise no_result(
            f"optimization {study_id} {why}: a best design exists once it has succeeded with a "
            "feasible point",
            row.status,
        )
    document = dict(best["design"])
    if body is not None and body.name is not None:
        document["name"] = body.name
    design, text = designs.validated(DesignCreate(**document), services.settings.max_body_bytes)
    with services.db.write() as session:
        stored = Design(team_pk=team.pk, name=design.name, document=text)
        session.add(stored)
        session.flush()
        designs.readable(stored)
    return designs.public(stored, 201, location=True)


def routers() -> list[APIRouter]:
    """The four families' routers, for the app."""
    return [SWEEPS, SENSITIVITIES, COMPARISONS, OPTIMIZATIONS]
