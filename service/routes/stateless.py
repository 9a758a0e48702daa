"""``/geometry``, ``/derivatives``, ``/stability``, ``/exports/{target}``: a design document inline,
answered, nothing stored.

The browser GUI calls these while the user types (the live hull view, the derivative table, the
stability verdict); any client may. A bad field is a 422 naming it. The 3-D BEM added mass
(``hydro.added_mass: "bem"``) takes minutes, too long for a request: it is a 409 pointing to the
background derivative jobs of a stored design.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated

from fastapi import APIRouter, Query, Response

from auvsim_core import api
from service.deps import TeamDep
from service.disposition import content_disposition
from service.documents import check_name
from service.limits import StrictJSONRoute
from service.problems import Problem, problem_responses
from service.schemas.designs import DesignCreate
from service.schemas.reports import Derivatives, DerivativesFormat, GeometryReport, StabilityReport

if TYPE_CHECKING:
    from auvsim_core.design import Design as CoreDesign

router = APIRouter(
    tags=["stateless"],
    route_class=StrictJSONRoute,
    responses=problem_responses(400, 401, 413, 422),
)
MEDIA = {"json": "application/json", "txt": "text/plain; charset=utf-8", "csv": "text/csv; charset=utf-8"}
Points = Annotated[int, Query(ge=11, le=2001, description="profile points (x, r) for drawing")]
Speed = Annotated[
    float,
    Query(
        ge=api.MIN_STABILITY_SPEED_M_S, le=api.MAX_SPEED_M_S, description="speed of the straight run [m/s]"
    ),
]


def inline(body: DesignCreate, *, quick: bool = False) -> CoreDesign:
    """The core's reading of an inline design (422 naming the field); with ``quick``, 409 for a
    design whose derivatives need the BEM solver."""
    design = api.load_design(body.model_dump())
    check_name(design.name)
    if quick and design.hydro.added_mass == "bem":
        raise Problem(
            409,
            "bem-needs-a-job",
            "Conflict",
            'hydro.added_mass = "bem" runs a 3-D panel solver for minutes: store the design '
            "(POST /designs) and compute its derivatives in a background derivative job "
            "(POST /designs/{id}/derivative-jobs), or choose spheroid or strip here",
            field="hydro.added_mass",
            allowed=["spheroid", "strip"],
        )
    return design


@router.post("/geometry", response_model=GeometryReport)
def preview_geometry(body: DesignCreate, team: TeamDep, points: Points = 201) -> GeometryReport:
    """Volume, areas, CB, coefficients and profile points of an inline design's hull."""
    return GeometryReport.model_validate(api.geometry_report(inline(body), points))


@router.post(
    "/derivatives",
    response_model=Derivatives,
    responses={
        200: {"content": {"text/plain": {}, "text/csv": {}}, "description": "the derivative table"},
        **problem_responses(409),
    },
)
def preview_derivatives(body: DesignCreate, team: TeamDep, format: DerivativesFormat = "json") -> Response:
    """The full derivative set of an inline design: json (with the per-component parts and the
    prime form), or the txt / csv table."""
    design = inline(body, quick=True)
    text = api.derivatives_table(api.derivatives(design), format)
    headers = {}
    if format != "json":
        headers["Content-Disposition"] = f'inline; filename="derivatives.{format}"'
    return Response(text, media_type=MEDIA[format], headers=headers)


ExportSpeed = Annotated[
    float | None,
    Query(gt=0.0, le=api.MAX_SPEED_M_S, description="speed of the trim and the speed-dependent terms [m/s]"),
]
EXPORT_RESPONSES = {  # each target's media type, from the targets' registry
    200: {
        "content": {
            media: {"schema": {"type": "string"}}
            for media in sorted({t["media_type"] for t in api.export_targets()})
        },
        "description": "the file the simulator reads",
    },
    **problem_responses(409),
}


@router.post("/exports/{target}", response_class=Response, responses=EXPORT_RESPONSES)
def preview_export(body: DesignCreate, target: str, team: TeamDep, speed_m_s: ExportSpeed = None) -> Response:
    """An inline design written for a simulator (``GET /catalog/export-targets``); an unknown target
    is a 422 naming the targets."""
    return export_response(api.export_design(inline(body, quick=True), target, speed_m_s), "attachment")


def export_response(done: api.Export, disposition: str) -> Response:
    """The export as a download: its media type and file name."""
    headers = {"Content-Disposition": content_disposition(disposition, done.filename)}
    return Response(done.text, media_type=done.media_type, headers=headers)


@router.post("/stability", response_model=StabilityReport, responses=problem_responses(409))
def preview_stability(body: DesignCreate, team: TeamDep, speed_m_s: Speed = 1.0) -> StabilityReport:
    """Linearised sway–yaw and heave–pitch stability of an inline design's straight run."""
    result = api.stability(inline(body, quick=True), speed_m_s)
    return StabilityReport.model_validate(result.to_dict())
