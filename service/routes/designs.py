"""``/designs``: a team's design documents, versioned (ETag / If-Match), with geometry and derivatives."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Annotated

from fastapi import APIRouter, Header, Query, Response
from sqlalchemy import delete, update
from sqlalchemy.exc import IntegrityError
from sqlmodel import Session, col, select

from auvsim_core import api
from service.auth import TeamRef
from service.deps import ServicesDep, TeamDep
from service.disposition import content_disposition
from service.documents import check_name, check_size, read_design
from service.limits import StrictJSONRoute
from service.models import Design, DesignDerivatives, as_utc, utcnow
from service.pagination import DEFAULT_PAGE, Cursor, Limit, decode, encode
from service.problems import Problem, links, not_found, problem_responses
from service.routes.stateless import EXPORT_RESPONSES, ExportSpeed, export_response
from service.schemas.designs import DesignCreate, DesignPage, DesignPublic, DesignSummary
from service.schemas.reports import Derivatives, DerivativesFormat, Geometry, StabilityPublic

if TYPE_CHECKING:
    from auvsim_core.design import Design as CoreDesign

router = APIRouter(
    prefix="/designs",
    tags=["designs"],
    route_class=StrictJSONRoute,
    responses=problem_responses(401, 404, 422, 507),
)
# Required (428 without it), but read as optional so that the 428 can name the current ETag;
# the OpenAPI document marks it required (service.app.contract).
IfMatch = Annotated[str | None, Header(description="required: the ETag of the version being changed")]
IfNoneMatch = Annotated[str | None, Header()]
BEM_STABILITY = (
    "the service does not compute the stability of a BEM design: the core cannot build its derivative set "
    "from the stored table, so it would solve the BEM again in the request; use `auvsim stability`"
)
MEDIA = {"json": "application/json", "txt": "text/plain; charset=utf-8", "csv": "text/csv; charset=utf-8"}


def etag(version: int) -> str:
    return f'"v{version}"'


def summary(row: Design) -> DesignSummary:
    doc = json.loads(row.document)
    return DesignSummary(
        id=row.id,
        name=row.name,
        version=row.version,
        etag=etag(row.version),
        hull_family=str(doc.get("hull", {}).get("family", "")),
        created_at=as_utc(row.created_at) or row.created_at,
        updated_at=as_utc(row.updated_at) or row.updated_at,
    )


def public_json(row: Design) -> bytes:
    """The :class:`DesignPublic` body of ``row``: its summary, then the stored document as stored.
    Not serialised again, so a document stored before the depth bound still reads back."""
    head = summary(row).model_dump_json()
    return f'{head[:-1]},"document":{row.document}}}'.encode()


def public(row: Design, status_code: int = 200, location: bool = False) -> Response:
    headers = {"ETag": etag(row.version)}
    if location:
        headers["Location"] = f"/designs/{row.id}"
    return Response(public_json(row), status_code=status_code, media_type="application/json", headers=headers)


def readable(row: Design) -> None:
    """Validate the whole response of ``row`` before its transaction commits: a document that
    could not be answered is never stored (the error rolls the write back)."""
    DesignPublic.model_validate_json(public_json(row))


def validated(body: DesignCreate, max_bytes: int) -> tuple[CoreDesign, str]:
    """The core's reading of the document (422 naming the field) and its stored JSON."""
    doc = body.model_dump()
    design = api.load_design(doc)
    check_name(design.name)
    document = json.dumps(doc, allow_nan=False, separators=(",", ":"))
    check_size(document, "body", max_bytes)
    return design, document


def find(session: Session, team: TeamRef, design_id: str) -> Design:
    """The team's design ``design_id``; 404 for a missing one and for another team's alike."""
    row = session.exec(select(Design).where(Design.id == design_id, Design.team_pk == team.pk)).first()
    if row is None:
        raise not_found("design", design_id)
    return row


def matches(header: str, version: int, *, weak: bool = False) -> bool:
    """``header`` (If-Match, or If-None-Match with ``weak``) names the current version."""
    tags = [tag.strip() for tag in header.split(",")]
    if weak:
        tags = [tag.removeprefix("W/") for tag in tags]
    return "*" in tags or etag(version) in tags


def precondition(header: str | None, row: Design) -> None:
    if header is None:
        raise Problem(
            428,
            "precondition-required",
            "Precondition Required",
            f"send If-Match with the design's ETag (now {etag(row.version)}) to change it",
            etag=etag(row.version),
        )
    if not matches(header, row.version):
        raise stale(header, row.version)


def stale(header: str, current: int) -> Problem:
    return Problem(
        412,
        "stale-version",
        "Precondition Failed",
        f"If-Match {header} does not match the current version {etag(current)}: reload and retry",
        etag=etag(current),
    )


@router.post(
    "",
    status_code=201,
    response_model=DesignPublic,
    responses={
        **problem_responses(400, 413),
        **links(
            201,
            "design_id",
            "get_design",
            "get_design_geometry",
            "get_design_derivatives",
            "create_derivative_job",
            preconditioned=("replace_design", "delete_design"),
        ),
    },
)
def create_design(body: DesignCreate, services: ServicesDep, team: TeamDep) -> Response:
    """Store a new design (validated by the core: a bad field is a 422 naming it)."""
    design, document = validated(body, services.settings.max_body_bytes)
    with services.db.write() as session:
        row = Design(team_pk=team.pk, name=design.name, document=document)
        session.add(row)
        session.flush()
        readable(row)
    return public(row, 201, location=True)


@router.get("", response_model=DesignPage)
def list_designs(
    services: ServicesDep, team: TeamDep, limit: Limit = DEFAULT_PAGE, cursor: Cursor = None
) -> DesignPage:
    """The team's designs, oldest first, ``limit`` per page."""
    after = decode(cursor)
    query = select(Design).where(Design.team_pk == team.pk)
    if after is not None:
        query = query.where(col(Design.pk) > after)
    with services.db.read() as session:
        rows = session.exec(query.order_by(col(Design.pk)).limit(limit + 1)).all()
    page = rows[:limit]
    more = len(rows) > limit and page[-1].pk is not None
    return DesignPage(
        items=[summary(r) for r in page], next_cursor=encode(page[-1].pk or 0) if more else None
    )


@router.get(
    "/{design_id}",
    response_model=DesignPublic,
    responses={304: {"description": "Not Modified"}},
)
def get_design(
    design_id: str,
    services: ServicesDep,
    team: TeamDep,
    if_none_match: IfNoneMatch = None,
) -> Response:
    """One design with its document; ``ETag`` is its version."""
    with services.db.read() as session:
        row = find(session, team, design_id)
    if if_none_match is not None and matches(if_none_match, row.version, weak=True):
        return Response(status_code=304, headers={"ETag": etag(row.version)})
    return public(row)


@router.put("/{design_id}", response_model=DesignPublic, responses=problem_responses(400, 412, 413, 428))
def replace_design(
    design_id: str,
    body: DesignCreate,
    services: ServicesDep,
    team: TeamDep,
    if_match: IfMatch = None,
) -> Response:
    """Replace the document; needs ``If-Match`` with the current ETag (412 when stale)."""
    design, document = validated(body, services.settings.max_body_bytes)
    with services.db.write() as session:
        row = find(session, team, design_id)
        precondition(if_match, row)
        changed = session.exec(
            update(Design)
            .where(col(Design.pk) == row.pk, col(Design.version) == row.version)
            .values(name=design.name, document=document, version=row.version + 1, updated_at=utcnow())
        )
        if changed.rowcount != 1:  # changed by another writer since it was read
            raise stale(if_match or "", row.version + 1)
        session.expire(row)
        row = find(session, team, design_id)
        readable(row)
    return public(row)


@router.delete("/{design_id}", status_code=204, responses=problem_responses(412, 428))
def delete_design(design_id: str, services: ServicesDep, team: TeamDep, if_match: IfMatch = None) -> Response:
    """Delete the design and its stored derivatives (jobs keep the copy they ran)."""
    with services.db.write() as session:
        row = find(session, team, design_id)
        precondition(if_match, row)
        session.exec(delete(DesignDerivatives).where(col(DesignDerivatives.design_pk) == row.pk))
        session.delete(row)
    return Response(status_code=204)


@router.get("/{design_id}/geometry", response_model=Geometry)
def get_design_geometry(
    design_id: str,
    services: ServicesDep,
    team: TeamDep,
    points: Annotated[int, Query(ge=11, le=2001, description="profile points (x, r) for drawing")] = 201,
) -> Geometry:
    """Volume, areas, CB, coefficients of the hull, and its profile points."""
    with services.db.read() as session:
        row = find(session, team, design_id)
    report = api.geometry_report(read_design(row.document).value, points)
    return Geometry.model_validate({"design_id": row.id, "version": row.version, **report})


@router.get(
    "/{design_id}/derivatives",
    response_model=Derivatives,
    responses={
        200: {"content": {"text/plain": {}, "text/csv": {}}, "description": "the derivative table"},
        **problem_responses(409),
    },
)
def get_design_derivatives(
    design_id: str, services: ServicesDep, team: TeamDep, format: DerivativesFormat = "json"
) -> Response:
    """The full derivative set of the current version, computed once and stored. A BEM design's
    (``hydro.added_mass = "bem"``) is computed by a derivative job, never here: 409 until one has."""
    with services.db.read() as session:
        row = find(session, team, design_id)
    stored = current_table(services, row)
    if stored is None:
        if uses_bem(row):
            raise derivatives_pending(row)
        stored = compute_derivatives(services, row)
    text = {"json": stored.json_text, "txt": stored.txt_text, "csv": stored.csv_text}[format]
    headers = {"ETag": f'"v{row.version}-m{api.model_version()}-{format}"'}
    if format != "json":
        headers["Content-Disposition"] = content_disposition(
            "inline", f"{row.name}-v{row.version}-derivatives.{format}"
        )
    return Response(text, media_type=MEDIA[format], headers=headers)


@router.get("/{design_id}/exports/{target}", response_class=Response, responses=EXPORT_RESPONSES)
def get_design_export(
    design_id: str, target: str, services: ServicesDep, team: TeamDep, speed_m_s: ExportSpeed = None
) -> Response:
    """The current version written for a simulator (``GET /catalog/export-targets``): a file the
    target reads as is, its header naming the design, the versions and what it drops. An unknown
    target is a 422 naming the targets; a BEM design is a 409 (its derivatives take minutes)."""
    with services.db.read() as session:
        row = find(session, team, design_id)
    if uses_bem(row):
        raise Problem(
            409,
            "bem-export-not-served",
            "Export of a BEM design is not served",
            f"design {row.id} uses hydro.added_mass = bem, minutes of a panel solver: export a copy with "
            "spheroid or strip added mass, or give the BEM values in derivatives_override",
            field="hydro.added_mass",
            allowed=["spheroid", "strip"],
        )
    done = api.export_design(read_design(row.document).value, target, speed_m_s)
    return export_response(done, "attachment")


@router.get("/{design_id}/stability", response_model=StabilityPublic, responses=problem_responses(409))
def get_design_stability(
    design_id: str,
    services: ServicesDep,
    team: TeamDep,
    speed_m_s: Annotated[
        float,
        Query(
            ge=api.MIN_STABILITY_SPEED_M_S,
            le=api.MAX_SPEED_M_S,
            description="speed of the straight run [m/s]",
        ),
    ] = 1.0,
) -> StabilityPublic:
    """Linearised sway–yaw and heave–pitch stability of the straight run: roots, indices, verdicts."""
    with services.db.read() as session:
        row = find(session, team, design_id)
    stored = current_table(services, row)
    if uses_bem(row):
        if stored is None:
            raise derivatives_pending(row, f" ({BEM_STABILITY})")
        raise Problem(
            409,
            "bem-stability-not-served",
            "Stability of a BEM design is not served",
            f"design {row.id} uses hydro.added_mass = bem: {BEM_STABILITY}",
        )
    result = api.stability(read_design(row.document).value, speed_m_s)
    return StabilityPublic(design_id=row.id, version=row.version, **result.to_dict())


def current_table(services: ServicesDep, row: Design) -> DesignDerivatives | None:
    """The stored table of ``row``'s version if the current model computed it; a table of an older
    model (``api.model_version``) is deleted, so that it is computed again and never served."""
    with services.db.read() as session:
        stored = session.get(DesignDerivatives, (row.pk, row.version))
    if stored is None or api.table_model_version(stored.json_text) == api.model_version():
        return stored
    with services.db.write() as session:
        session.exec(
            delete(DesignDerivatives).where(
                col(DesignDerivatives.design_pk) == row.pk, col(DesignDerivatives.version) == row.version
            )
        )
    return None


def uses_bem(row: Design) -> bool:
    """The stored document asks for the BEM added mass (seconds of capytaine: never in a request)."""
    return read_design(row.document).value.hydro.added_mass == "bem"


def derivatives_pending(row: Design, then: str = "") -> Problem:
    """409: the version's table of a BEM design is made by a derivative job, never in a request."""
    return Problem(
        409,
        "derivatives-pending",
        "Derivatives pending",
        f"design {row.id} version {row.version} uses hydro.added_mass = bem: its derivative table takes "
        "seconds of BEM and is made by a derivative job, never in a request; it is not stored yet: "
        f"POST /designs/{row.id}/derivative-jobs, then poll the job{then}",
        design_id=row.id,
        version=row.version,
        derivative_jobs=f"/designs/{row.id}/derivative-jobs",
    )


def compute_derivatives(services: ServicesDep, row: Design) -> DesignDerivatives:
    """Derivatives of ``row``'s version, stored; a concurrent computation of the same one wins alike."""
    result = api.derivatives(read_design(row.document).value)
    assert row.pk is not None
    stored = DesignDerivatives(
        design_pk=row.pk,
        version=row.version,
        json_text=api.derivatives_table(result, "json"),
        txt_text=api.derivatives_table(result, "txt"),
        csv_text=api.derivatives_table(result, "csv"),
    )
    try:
        with services.db.write() as session:
            if session.get(Design, row.pk) is not None:
                session.add(stored)
    except IntegrityError:
        pass
    return stored
