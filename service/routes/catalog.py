"""``/catalog``: what a design can be made of (hull families with their parameters, fin sections,
the ``hydro`` switches), the maneuvers a scenario can run, the columns of a run's trajectory, and
the designs and scenarios shipped with the core, from the core's own registries: a client (the GUI)
builds its forms, defaults and axis labels from them and copies none."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter

from auvsim_core import api
from service.deps import TeamDep
from service.problems import problem_responses

router = APIRouter(prefix="/catalog", tags=["catalog"], responses=problem_responses(401))


@router.get("/hull-families")
def list_hull_families(team: TeamDep) -> list[dict[str, Any]]:
    """Each hull family with its parameters: unit, default, allowed range; and its constraints."""
    return api.hull_families()


@router.get("/fin-sections")
def list_fin_sections(team: TeamDep) -> list[dict[str, Any]]:
    """The fin sections: thickness ratio, lift model, stall angle."""
    return api.fin_sections()


@router.get("/hydro-switches")
def list_hydro_switches(team: TeamDep) -> list[dict[str, Any]]:
    """Each ``hydro`` switch of a design: key, label, allowed values, default, the paper preset's value."""
    return api.hydro_switches()


@router.get("/design-fields")
def list_design_fields(team: TeamDep) -> list[dict[str, Any]]:
    """Each field of a design's sections (``mass``, ``fins`` and its pairs, ``propeller``, ``fluid``,
    the method and speed): dotted path, kind, unit, default, bounds, the rule a bound follows."""
    return api.design_fields()


@router.get("/maneuvers")
def list_maneuvers(team: TeamDep) -> list[dict[str, Any]]:
    """Each maneuver type with its settings (kind, label, unit, default, range), metrics and duration."""
    return api.maneuvers()


@router.get("/scenario-settings")
def list_scenario_settings(team: TeamDep) -> dict[str, list[dict[str, Any]]]:
    """The scenario's own settings (time, step, integrator, start, …) and a constant current's: each
    one's kind, label, unit, default or the rule of one, range and choices."""
    return api.scenario_settings()


@router.get("/trajectory-columns")
def list_trajectory_columns(team: TeamDep) -> list[dict[str, Any]]:
    """Every column of a run's trajectory (its files, its plot data, a study's fan): name, unit,
    description."""
    return api.trajectory_columns()


@router.get("/sweep-modes")
def list_sweep_modes(team: TeamDep) -> list[dict[str, str]]:
    """A sweep's modes (its ``mode``), the default first: name and description."""
    return api.sweep_modes()


@router.get("/export-targets")
def list_export_targets(team: TeamDep) -> list[dict[str, Any]]:
    """The simulators a design exports to (``/designs/{id}/exports/{target}``): name, title, media
    type, extension, docs page, and what each target drops of the model."""
    return api.export_targets()


@router.get("/designs")
def list_shipped_designs(team: TeamDep) -> list[dict[str, Any]]:
    """The designs shipped with the core (``fig5-myring``, …): each ``name`` and its ``document``."""
    return [
        {"name": name, "document": api.library.load("designs", name)} for name in api.library.names("designs")
    ]


@router.get("/scenarios")
def list_shipped_scenarios(team: TeamDep) -> list[dict[str, Any]]:
    """The scenarios shipped with the core (``turning``, …): each ``name`` and its ``document``."""
    return [
        {"name": name, "document": api.library.load("scenarios", name)}
        for name in api.library.names("scenarios")
    ]
