"""How big a study's points are: the integration steps and trajectory rows of each, before any runs.

A point's steps are ``round(duration_s / dt_s)`` and its rows ``steps // output_every + 1`` (the
core's ``Scenario.n_steps`` and ``n_rows``), with the point's own ``duration_s``, ``dt_s`` and
``output_every`` when it sets them, else the base scenario's. An optimisation's points are not known
before it runs: its one planned point has each of those variables at the bound that makes a run
longest. The routes bound a submission by these sizes (the step limit per point, the kept rows); the
runner sizes the chunks of a study that keeps its trajectories by them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, cast

from auvsim_core import api

LONGEST = {"duration_s": "upper", "dt_s": "lower", "output_every": "lower"}
"""The fields that set a run's steps and rows, and the bound of a variable that makes it longest."""


@dataclass(frozen=True)
class Size:
    """One planned point: its position, what it sets of :data:`LONGEST`, its steps and rows."""

    index: int
    fields: dict[str, Any]
    steps: int
    rows: int


def planned_points(study: api.Study) -> list[dict[str, Any]]:
    """What each point sets (an optimisation: its variables at the bounds that make runs longest)."""
    if study.kind != "optimization":
        return [p.assignments for p in study.points()]
    variables = study.document.get("variables", [])
    return [{v["path"]: v[LONGEST[v["path"]]] for v in variables if v["path"] in LONGEST}]


def sizes(study: api.Study) -> list[Size]:
    """The size of each planned point (those whose dt_s or output_every is invalid left out: they
    fail, naming the value)."""
    scenario = study.scenario
    if study.kind == "comparison":  # its scenario has no design: the first design's
        scenario = study.scenario_document(study.points()[0].assignments)
    base = api.parse_scenario(scenario)
    found = []
    for i, assignments in enumerate(planned_points(study)):
        duration = assignments.get("duration_s", base.duration_s)
        dt = assignments.get("dt_s", base.dt_s)
        every = assignments.get("output_every", base.output_every)
        if dt <= 0 or every < 1:
            continue
        steps = max(1, round(duration / dt))
        fields = {k: v for k, v in assignments.items() if k in LONGEST}
        found.append(Size(i, fields, steps, steps // int(every) + 1))
    return found


def n_points(study: api.Study) -> int:
    """The points of the study; an optimisation's budget of whole generations."""
    if study.kind != "optimization":
        return len(study.points())
    spec = cast(Any, study.spec)  # the core's Optimization (not a name of the facade)
    return int(spec.max_evaluations // spec.population * spec.population)
