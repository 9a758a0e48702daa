"""A study's stored points as results: one row per point, CSV or JSON, streamed a page at a time
(readable while the study runs)."""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Iterator

from auvsim_core import api
from service.deps import Services
from service.jobs import study_queue
from service.models import Study
from service.routes.studies.families import parsed
from service.schemas.studies import StudyResults

MEDIA = {"csv": "text/csv; charset=utf-8", "json": "application/json"}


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
            writer.writerow([api.csv_cell(r.get(c)) for c in columns])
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
