"""``/sweeps``, ``/sensitivities``, ``/comparisons``, ``/optimizations``: studies as durable jobs (issue 11).

One table (``study``), one runner (:mod:`service.jobs.study_runner`), four families of routes made
by one function (:func:`family_router`): submit (202 + Location, ``Idempotency-Key``), list, read,
the document as it runs, cancel, follow (server-sent events), the results (one row per stored point,
csv or json, streamed, readable while the study runs); then each kind's own: a sweep's plot data
(a metric against an axis), a sensitivity's tornado and a comparison's table (``summary``), a
comparison's overlaid runs, an optimisation's best design (``summary``, ``save-design``), a kept
trajectory of a point.

This module does not use ``from __future__ import annotations``: the routes are made in a function
for each family, and FastAPI reads their annotations (the family's dependencies) when they are made.
"""

import csv
import dataclasses
import hashlib
import io
import json
from collections.abc import AsyncIterator, Iterator
from dataclasses import dataclass
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Header, Query, Response
from fastapi.responses import StreamingResponse
from fastapi.sse import EventSourceResponse, ServerSentEvent
from pydantic import BaseModel
from sqlmodel import Session, col, select
from starlette.concurrency import run_in_threadpool

from auvsim_core import api
from auvsim_core.api import DesignError
from service.auth import TeamRef
from service.deps import Services, ServicesDep, TeamDep
from service.disposition import content_disposition
from service.documents import check_document, check_name, check_size
from service.downloads import WRITERS
from service.jobs import study_queue
from service.jobs.blocks import InMemoryRows
from service.jobs.feed import Subscription
from service.jobs.study_runner import summary as outcome_of
from service.jobs.study_sizes import n_points, sizes
from service.limits import StrictJSONRoute, add_within_team_bound
from service.models import Design, JobStatus, Study
from service.pagination import DEFAULT_PAGE, Cursor, Limit, decode, encode
from service.problems import Problem, design_problem, links, not_found, problem_responses
from service.routes import designs
from service.routes.jobs import run_fields
from service.routes.results import MEDIA as TRAJECTORY_MEDIA
from service.schemas import (
    ComparisonCreate,
    ComparisonPlotData,
    DesignCreate,
    DesignPublic,
    JobStatusName,
    OptimizationCreate,
    ResultsFormat,
    SaveDesign,
    SensitivityCreate,
    StudyLinks,
    StudyOutcome,
    StudyPage,
    StudyPublic,
    StudyResults,
    StudySummary,
    SweepCreate,
    SweepPlotData,
    TrajectoryFormat,
)

RETRY_MS = 2000  # the client's reconnection delay after a dropped stream
MEDIA = {"csv": "text/csv; charset=utf-8", "json": "application/json"}
IdempotencyKey = Annotated[
    str | None,
    Header(max_length=200, description="same key and same body: the same study; same key, other body: 422"),
]


@dataclass(frozen=True)
class Family:
    """One kind of study and its routes."""

    kind: str
    path: str  # /sweeps
    one: str  # sweep: the operation ids' noun
    many: str  # sweeps
    title: str  # a sweep
    summary: bool = False  # GET /{id}/summary: the kind's table
    trajectories: bool = True  # GET /{id}/points/{index}/trajectory
    save_design: bool = False  # POST /{id}/save-design


SWEEP = Family("sweep", "/sweeps", "sweep", "sweeps", "a sweep")
SENSITIVITY = Family(
    "sensitivity", "/sensitivities", "sensitivity", "sensitivities", "a sensitivity", summary=True
)
COMPARISON = Family("comparison", "/comparisons", "comparison", "comparisons", "a comparison", summary=True)
OPTIMIZATION = Family(
    "optimization",
    "/optimizations",
    "optimization",
    "optimizations",
    "an optimisation",
    summary=True,
    trajectories=False,
    save_design=True,
)
FAMILIES = (SWEEP, SENSITIVITY, COMPARISON, OPTIMIZATION)
BY_KIND = {f.kind: f for f in FAMILIES}


# -- reading ----------------------------------------------------------------------------------------


def find_study(session: Session, team: TeamRef, family: Family, study_id: str) -> Study:
    """The team's study ``study_id`` of the family's kind; 404 for a missing one, another team's,
    and another kind's alike."""
    row = session.exec(
        select(Study).where(Study.id == study_id, Study.team_pk == team.pk, Study.kind == family.kind)
    ).first()
    if row is None:
        raise not_found(family.one, study_id)
    return row


def load(services: Services, team: TeamRef, family: Family, study_id: str) -> Study:
    with services.db.read() as session:
        return find_study(session, team, family, study_id)


def summary(row: Study) -> StudySummary:
    return StudySummary(
        id=row.id,
        kind=row.kind,  # type: ignore[arg-type]
        name=row.name,
        status=row.status,  # type: ignore[arg-type]
        progress=row.progress,
        n_points=row.n_points,
        n_done=row.n_done,
        n_failed=row.n_failed,
        design_id=row.design_id,
        design_version=row.design_version,
        **run_fields(row, f"{BY_KIND[row.kind].path}/{row.id}"),
    )


def public(row: Study) -> StudyPublic:
    family = BY_KIND[row.kind]
    base = f"{family.path}/{row.id}"
    kept = family.trajectories and bool(json.loads(row.document).get("keep_trajectories"))
    plot = {"sweep": f"{base}/plot-data?x=AXIS&y=METRIC", "comparison": f"{base}/plot-data"}
    return StudyPublic(
        **summary(row).model_dump(),
        links=StudyLinks(
            self=base,
            document=f"{base}/document",
            cancel=f"{base}/cancel",
            events=f"{base}/events",
            results=f"{base}/results?format=csv",
            plot_data=plot.get(row.kind),
            summary=f"{base}/summary" if family.summary else None,
            save_design=f"{base}/save-design" if family.save_design else None,
            trajectory=f"{base}/points/{{index}}/trajectory?format=txt" if kept else None,
        ),
    )


def parsed(row: Study) -> api.Study:
    """The study of the row's stored (normalised) document."""
    return api.parse_study(json.loads(row.document), row.kind)


# -- submitting -------------------------------------------------------------------------------------


def _stored_design(services: Services, team: TeamRef, design_id: str, field: str) -> Design:
    with services.db.read() as session:
        design = session.exec(select(Design).where(Design.id == design_id, Design.team_pk == team.pk)).first()
    if design is None:
        raise Problem(
            422, "invalid-field", "Invalid field", f"{field}: no design with id {design_id!r}", field=field
        )
    return design


def compose(
    services: Services, team: TeamRef, family: Family, body: BaseModel
) -> tuple[dict[str, Any], Design | None]:
    """The study document of ``body`` with its stored designs inline, and the base's stored design."""
    doc = body.model_dump(exclude_unset=True, exclude_none=True)
    design_id = doc.pop("design_id", None)
    design: Design | None = None
    if design_id is not None:
        scenario = doc.get("scenario")
        if isinstance(scenario, str) and scenario in api.library.names("scenarios"):
            scenario = {k: v for k, v in api.library.load("scenarios", scenario).items() if k != "design"}
        if isinstance(scenario, dict):
            if "design" in scenario:
                raise Problem(
                    422,
                    "invalid-field",
                    "Invalid field",
                    "scenario.design: give the design inline or by design_id, not both",
                    field="scenario.design",
                )
            design = _stored_design(services, team, design_id, "design_id")
            doc["scenario"] = {**scenario, "design": json.loads(design.document)}
    if family.kind == "comparison":
        given = []
        for i, entry in enumerate(doc.get("designs", [])):
            if isinstance(entry, dict) and set(entry) == {"design_id"}:
                stored = _stored_design(services, team, str(entry["design_id"]), f"designs[{i}].design_id")
                entry = json.loads(stored.document)
            given.append(entry)
        doc["designs"] = given
    return doc, design


def too_many_points(exc: DesignError) -> Problem | None:
    """The core's refusal of a study above :data:`api.MAX_POINTS` points, as its own problem."""
    if f"at most {api.MAX_POINTS} points" not in exc.allowed:
        return None
    return Problem(
        422,
        "too-many-points",
        "Too many points",
        f"{exc.field} = {exc.value}: must be {exc.allowed}",
        field=exc.field,
        limit=api.MAX_POINTS,
    )


def normalised(study: api.Study, doc: dict[str, Any]) -> dict[str, Any]:
    """The document a run reads: the scenario with its design inline (a shipped name or a
    ``design_patch`` applied), a comparison's designs inline with their labels."""
    out = {**doc, "scenario": study.scenario}
    if study.kind == "comparison":
        out["designs"] = [study.scenario_document(p.assignments)["design"] for p in study.points()]
        out["labels"] = [p.assignments["design"] for p in study.points()]
    return out


def check_bounds(services: Services, study: api.Study) -> int:
    """422 when a point has more steps than a job may have or the kept trajectories too many rows;
    returns the number of points."""
    steps_limit = services.settings.max_steps_per_job
    rows_limit = services.settings.study_max_trajectory_rows
    planned = sizes(study)
    worst = max(planned, key=lambda size: size.steps, default=None)
    if worst is not None and worst.steps > steps_limit:
        fields = ", ".join(f"{k} = {v:g}" for k, v in worst.fields.items())
        where = (
            "the base scenario"
            if not fields
            else f"the variables at their bounds ({fields})"
            if study.kind == "optimization"
            else f"point {worst.index} ({fields})"
        )
        raise Problem(
            422,
            "too-many-steps",
            "Too many steps",
            f"scenario: {where} has {worst.steps} integration steps (duration / dt), more than the limit "
            f"of {steps_limit} steps per job (AUVSIM_MAX_STEPS_PER_JOB), which holds for each point of "
            f"the {study.kind}",
            field="scenario",
            limit=steps_limit,
        )
    count = n_points(study)
    rows = sum(size.rows for size in planned)
    if study.keep_trajectories and rows > rows_limit:
        raise Problem(
            422,
            "too-many-trajectory-rows",
            "Too many trajectory rows",
            f"keep_trajectories: the {count} points would keep {rows} trajectory rows, more than the "
            f"limit of {rows_limit} (AUVSIM_STUDY_MAX_TRAJECTORY_ROWS); sweep fewer points, raise "
            "output_every, or keep no trajectories",
            field="keep_trajectories",
            limit=rows_limit,
        )
    return count


def _replay(services: Services, team: TeamRef, key: str, request_hash: str) -> Study | None:
    with services.db.read() as session:
        row = session.exec(
            select(Study).where(Study.team_pk == team.pk, Study.idempotency_key == key)
        ).first()
    if row is not None and row.request_hash != request_hash:
        raise Problem(
            422,
            "idempotency-key-reused",
            "Idempotency-Key reused",
            f"Idempotency-Key {key!r} was used for {row.kind} {row.id} with a different body",
            field="header.idempotency-key",
        )
    return row


def submit(
    family: Family,
    body: BaseModel,
    services: Services,
    team: TeamRef,
    response: Response,
    idempotency_key: str | None,
) -> StudyPublic:
    """Validate, bound and queue a study of ``family``; 202 with its Location."""
    dumped = json.dumps({"kind": family.kind, **body.model_dump()}, sort_keys=True)
    request_hash = hashlib.sha256(dumped.encode()).hexdigest()
    row = _replay(services, team, idempotency_key, request_hash) if idempotency_key else None
    if row is not None:
        response.headers["Idempotent-Replayed"] = "true"
        response.headers["Location"] = f"{family.path}/{row.id}"
        return public(row)
    doc, design = compose(services, team, family, body)
    try:
        study = api.parse_study(doc, family.kind)
    except DesignError as exc:
        raise too_many_points(exc) or design_problem(exc) from exc
    check_name(study.name, "name")
    document = normalised(study, doc)
    check_document(document)
    text = json.dumps(document, allow_nan=False, separators=(",", ":"))
    check_size(text, "body", services.settings.max_body_bytes)
    row = Study(
        team_pk=team.pk,
        kind=family.kind,
        name=study.name,
        document=text,
        design_id=design.id if design else None,
        design_version=design.version if design else None,
        n_points=check_bounds(services, study),
        idempotency_key=idempotency_key,
        request_hash=request_hash,
    )
    assert team.pk is not None
    replayed = add_within_team_bound(
        services.db,
        services.settings.max_jobs_per_team,
        team.pk,
        row,
        lambda: _replay(services, team, idempotency_key or "", request_hash),
    )
    if replayed is not None:
        row = replayed
    else:
        services.study_runner.wake()
    response.headers["Location"] = f"{family.path}/{row.id}"
    return public(row)


# -- results ----------------------------------------------------------------------------------------


def _columns(study: api.Study, pages: Iterator[list[api.PointResult]]) -> tuple[list[str], dict[str, str]]:
    """The results' columns and units over every stored point, as the core orders them: one
    stand-in point per distinct set of metric and design-figure names, read a page at a time."""
    shapes: dict[tuple[str, tuple[str, ...], tuple[str, ...]], None] = {}
    for page in pages:
        for p in page:
            if p.ok:
                shapes[(str(p.metrics.get("maneuver", "")), tuple(p.figures), tuple(p.properties))] = None
    stand_ins = tuple(
        api.PointResult(
            -1, {}, "ok", {"maneuver": m, **dict.fromkeys(names)}, properties=dict.fromkeys(props, 0.0)
        )
        for m, names, props in shapes
    )
    units: dict[str, str] = {}
    for p in stand_ins:
        units |= p.units
    return api.StudyResult(study, stand_ins).columns(), units


def _cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    return value


def results_csv(services: Services, row: Study) -> Iterator[bytes]:
    """The results' CSV: a header of the columns (units in the names), a line per stored point."""
    assert row.pk is not None
    study = parsed(row)
    columns, _ = _columns(study, study_queue.pages(services.db, row.pk))
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(columns)
    yield buf.getvalue().encode()
    for page in study_queue.pages(services.db, row.pk):
        buf.seek(0)
        buf.truncate()
        for r in api.StudyResult(study, tuple(page)).rows():
            writer.writerow([_cell(r.get(c)) for c in columns])
        yield buf.getvalue().encode()


def results_json(services: Services, row: Study) -> Iterator[bytes]:
    """The :class:`StudyResults` document, a page of rows at a time."""
    assert row.pk is not None
    study = parsed(row)
    columns, units = _columns(study, study_queue.pages(services.db, row.pk))
    head = StudyResults(
        kind=row.kind,  # type: ignore[arg-type]
        name=row.name,
        status=row.status,  # type: ignore[arg-type]
        n_points=row.n_points,
        n_done=row.n_done,
        n_failed=row.n_failed,
        columns=columns,
        units=units,
        rows=[],
    ).model_dump_json()
    yield head[: -len("]}")].encode()  # the document up to its rows' opening bracket
    first = True
    for page in study_queue.pages(services.db, row.pk):
        rows = [{c: r.get(c) for c in columns} for r in api.StudyResult(study, tuple(page)).rows()]
        text = json.dumps(rows, allow_nan=False)[1:-1]
        if text:
            yield (text if first else "," + text).encode()
            first = False
    yield b"]}"


def stored_points(services: Services, row: Study, plot_data: bool = False) -> tuple[api.PointResult, ...]:
    assert row.pk is not None
    return tuple(p for page in study_queue.pages(services.db, row.pk, plot_data=plot_data) for p in page)


def _event(row: Study, retry_ms: int | None = None) -> ServerSentEvent:
    kind = "end" if JobStatus(row.status).is_final else "progress"
    data = summary(row).model_dump_json()
    ident = f"{row.status}-{row.progress:.4f}-{row.n_done}"
    return ServerSentEvent(raw_data=data, event=kind, id=ident, retry=retry_ms)


# -- the routes of a family -------------------------------------------------------------------------


def family_router(family: Family) -> APIRouter:
    """The routes every kind has (all but the submission, which each kind declares with its body)."""
    one, many, title = family.one, family.many, family.title
    router = APIRouter(
        prefix=family.path,
        tags=["studies"],
        route_class=StrictJSONRoute,
        responses=problem_responses(401, 404, 422, 507),
    )

    def get_study(study_id: str, services: ServicesDep, team: TeamDep) -> StudyPublic:
        return public(load(services, team, family, study_id))

    def list_studies(
        services: ServicesDep,
        team: TeamDep,
        status: JobStatusName | None = None,
        limit: Limit = DEFAULT_PAGE,
        cursor: Cursor = None,
    ) -> StudyPage:
        before = decode(cursor)
        query = select(Study).where(Study.team_pk == team.pk, Study.kind == family.kind)
        if status is not None:
            query = query.where(Study.status == status)
        if before is not None:
            query = query.where(col(Study.pk) < before)
        with services.db.read() as session:
            rows = session.exec(query.order_by(col(Study.pk).desc()).limit(limit + 1)).all()
        page = rows[:limit]
        more = len(rows) > limit
        return StudyPage(
            items=[summary(r) for r in page], next_cursor=encode(page[-1].pk or 0) if more else None
        )

    def get_document(study_id: str, services: ServicesDep, team: TeamDep) -> Response:
        return Response(load(services, team, family, study_id).document, media_type="application/json")

    def cancel(study_id: str, services: ServicesDep, team: TeamDep) -> StudyPublic:
        for _ in range(3):  # the study may change state between the read and the write
            row = load(services, team, family, study_id)
            if JobStatus(row.status).is_final:
                raise Problem(
                    409,
                    "job-finished",
                    "Conflict",
                    f"{one} {study_id} has already ended ({row.status})",
                    status_now=row.status,
                )
            assert row.pk is not None
            if study_queue.cancel_queued(services.db, row.pk) or study_queue.flag_cancel_running(
                services.db, row.pk
            ):
                services.study_runner.cancel(row.id)
                break
        return public(load(services, team, family, study_id))

    async def event_slot(
        study_id: str, services: ServicesDep, team: TeamDep
    ) -> AsyncIterator[tuple[Study, Subscription]]:
        first = await run_in_threadpool(load, services, team, family, study_id)
        subscription = services.feed.subscribe(first)
        try:
            yield first, subscription
        finally:
            services.feed.unsubscribe(subscription)

    async def stream_events(
        slot: Annotated[tuple[Study, Subscription], Depends(event_slot)],
    ) -> AsyncIterator[ServerSentEvent]:
        row, subscription = slot
        yield _event(row, retry_ms=RETRY_MS)
        while not JobStatus(row.status).is_final:
            update = await subscription.updates.get()
            if update is None:  # the service is stopping
                return
            row = update
            yield _event(row)

    def get_results(
        study_id: str, services: ServicesDep, team: TeamDep, format: ResultsFormat = "csv"
    ) -> StreamingResponse:
        row = load(services, team, family, study_id)
        writer = results_csv if format == "csv" else results_json
        return StreamingResponse(
            writer(services, row),
            media_type=MEDIA[format],
            headers={"Content-Disposition": content_disposition("attachment", f"{one}-{row.id}.{format}")},
        )

    router.add_api_route(
        "",
        list_studies,
        methods=["GET"],
        name=f"list_{many}",
        response_model=StudyPage,
        description=f"The team's {many}, newest first, optionally of one status.",
    )
    router.add_api_route(
        "/{study_id}",
        get_study,
        methods=["GET"],
        name=f"get_{one}",
        response_model=StudyPublic,
        description=f"Status, progress (stored points / n_points), counts, timings, the error of {title} "
        "that failed, links.",
    )
    router.add_api_route(
        "/{study_id}/document",
        get_document,
        methods=["GET"],
        name=f"get_{one}_document",
        response_model=dict[str, Any],
        description=f"The document of {title} as it runs: its designs inline (a stored design at its "
        "version then, a shipped one as shipped).",
    )
    router.add_api_route(
        "/{study_id}/cancel",
        cancel,
        methods=["POST"],
        status_code=202,
        name=f"cancel_{one}",
        response_model=StudyPublic,
        responses=problem_responses(409),
        description=f"Cancel {title}: a queued one at once, a running one within about a second (its "
        "points done so far are kept).",
    )
    router.add_api_route(
        "/{study_id}/events",
        stream_events,
        methods=["GET"],
        name=f"stream_{one}_events",
        response_class=EventSourceResponse,
        responses={
            200: {"description": "progress events (status, progress, counts), then an end event"},
            **problem_responses(429, 503),
        },
        description="Server-sent events: `progress` at each change of status, progress or stored "
        "points, then one `end`.",
    )
    router.add_api_route(
        "/{study_id}/results",
        get_results,
        methods=["GET"],
        name=f"get_{one}_results",
        response_model=StudyResults,
        responses={200: {"content": {"text/csv": {}}, "description": "the rows (csv or json)"}},
        description="One row per stored point in index order: the point's fields, every metric (its "
        "unit in its name), the design figures, the stability verdicts when asked, status and "
        "error. Readable while it runs (the points stored so far); streamed a page at a time.",
    )
    if family.trajectories:
        router.add_api_route(
            "/{study_id}/points/{index}/trajectory",
            point_trajectory(family),
            methods=["GET"],
            name=f"get_{one}_point_trajectory",
            response_class=StreamingResponse,
            responses={
                200: {
                    "content": {"text/plain": {}, "text/csv": {}, "application/json": {}},
                    "description": "the trajectory",
                },
                **problem_responses(409),
            },
            description=f"The trajectory of point `index` of {title} that keeps them "
            "(`keep_trajectories`): txt, csv or json, as a job's.",
        )
    if family.summary:
        router.add_api_route(
            "/{study_id}/summary",
            outcome(family),
            methods=["GET"],
            name=f"get_{one}_summary",
            response_model=StudyOutcome,
            responses=problem_responses(409),
            description=SUMMARIES[family.kind],
        )
    return router


SUMMARIES = {
    "sensitivity": "The tornado table (per metric, the bars ranked by |high − low|, with S = (Δ / base) / "
    "(2 p)) and its plot data; `partial` (from the points stored so far) until it has succeeded.",
    "comparison": "The designs side by side: a row per metric (with its unit), a column per design, and "
    "why a design's run failed; `partial` until it has succeeded. The runs: `plot-data`.",
    "optimization": "The optimisation's outcome once it has ended: `best` (variables, objective, metrics, "
    "design figures and the design document, ready for POST /designs or `save-design`), `start`, "
    "`history` (each evaluation's objective, feasibility, violations), `plot_data` (objective and best "
    "so far per evaluation). 409 before it has ended.",
}


def point_trajectory(family: Family) -> Any:
    def get_point_trajectory(
        study_id: str,
        index: int,
        services: ServicesDep,
        team: TeamDep,
        format: TrajectoryFormat = "txt",
    ) -> StreamingResponse:
        row = load(services, team, family, study_id)
        if not json.loads(row.document).get("keep_trajectories"):
            raise Problem(
                409,
                "no-trajectory",
                "No trajectory",
                f"{family.one} {study_id} keeps no trajectories (keep_trajectories: false)",
                status_now=row.status,
            )
        assert row.pk is not None
        stored, blob = study_queue.trajectory(services.db, row.pk, index)
        if not stored:
            raise Problem(
                404, "not-found", "Not found", f"{family.one} {study_id} has no stored point {index} (yet)"
            )
        if blob is None:
            raise Problem(
                409, "no-trajectory", "No trajectory", f"point {index} of {family.one} {study_id} failed"
            )
        rows = InMemoryRows(api.load_trajectory(blob))
        return StreamingResponse(
            WRITERS[format](rows),
            media_type=TRAJECTORY_MEDIA[format],
            headers={
                "Content-Disposition": content_disposition(
                    "attachment", f"{family.one}-{row.id}-{index}.{format}"
                )
            },
        )

    return get_point_trajectory


def outcome(family: Family) -> Any:
    def get_summary(study_id: str, services: ServicesDep, team: TeamDep) -> Response:
        row = load(services, team, family, study_id)
        partial = "true" if row.status != JobStatus.succeeded.value else "false"
        if row.result is not None:
            return Response(f'{{"partial":{partial},{row.result[1:]}', media_type="application/json")
        if family.kind == "optimization":
            raise Problem(
                409,
                "no-result",
                "No result",
                f"optimization {study_id} is {row.status}: its outcome exists once it has ended "
                "(a cancelled or failed one has none: its evaluations are in the results)",
                status_now=row.status,
            )
        assert row.pk is not None
        doc = outcome_of(services.db, row.pk, parsed(row), None)
        return Response(json.dumps({"partial": True, **(doc or {})}), media_type="application/json")

    return get_summary


# -- the families -----------------------------------------------------------------------------------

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
        raise Problem(
            409,
            "no-result",
            "No result",
            f"optimization {study_id} {why}: a best design exists once it has succeeded with a "
            "feasible point",
            status_now=row.status,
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
