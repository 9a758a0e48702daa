"""A study's outcome, the kind's table built from its stored points when the study ends (and by
the routes while it runs): a sensitivity's tornado, a comparison's table, an optimisation's result."""

from __future__ import annotations

import json
from typing import Any

from auvsim_core import api
from service.db import Database
from service.jobs import study_queue


def finite_json(doc: Any) -> Any:
    """``doc`` with NaN and infinities as None (a summary the core built from the points)."""
    return json.loads(json.dumps(doc), parse_constant=lambda _: None)


def summary(
    db: Database, study_pk: int, study: api.Study, outcome: api.OptimizationResult | None
) -> dict[str, Any] | None:
    """The kind's table from the stored points: a sensitivity's tornado (with its plot data), a
    comparison's side-by-side table (the runs' plot data stay with the points), an optimisation's
    outcome; a sweep has none."""
    if study.kind == "optimization":
        return None if outcome is None else finite_json(outcome.to_dict())
    if study.kind not in ("sensitivity", "comparison"):
        return None
    points = tuple(p for page in study_queue.pages(db, study_pk) for p in page)
    result = api.StudyResult(study, points)
    if study.kind == "sensitivity":
        table = result.tornado()
        return finite_json({"tornado": table.to_dict(), "plot_data": table.plot_data()})
    doc = result.comparison().to_dict()
    doc.pop("plot_data")
    return finite_json({"comparison": doc})
