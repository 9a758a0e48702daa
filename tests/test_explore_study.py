"""Study documents: the four kinds' points, the paths and their error messages (no simulation here)."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest

from auvsim_core import api
from auvsim_core.explore.specs import Optimization, Sensitivity
from auvsim_core.maneuvers.catalog import MANEUVERS, metric_names


def scenario(**extra: Any) -> dict[str, Any]:
    return {
        "design": "fig5-myring",
        "duration_s": 40.0,
        "maneuver": {"type": "turning", "rudder_deg": 15.0},
    } | extra


def sweep(axes: list[dict[str, Any]], **extra: Any) -> api.Study:
    return api.parse_study({"scenario": scenario(), "axes": axes, **extra}, "sweep")


def error(doc: dict[str, Any], kind: str = "sweep") -> api.DesignError:
    with pytest.raises(api.DesignError) as info:
        api.parse_study(doc, kind)
    return info.value


def test_a_grid_is_the_product_of_its_axes_the_last_fastest() -> None:
    study = sweep([
        {"path": "design.fins.rudder.area_m2", "values": [0.006, 0.0084, 0.012]},
        {"path": "maneuver.rudder_deg", "start": 5, "stop": 15, "num": 3},
    ])  # fmt: skip
    points = study.points()
    assert [p.index for p in points] == list(range(9))
    assert points[1].assignments == {"design.fins.rudder.area_m2": 0.006, "maneuver.rudder_deg": 10.0}
    assert points[8].assignments == {"design.fins.rudder.area_m2": 0.012, "maneuver.rudder_deg": 15.0}
    doc = study.scenario_document(points[5].assignments)
    assert doc["design"]["fins"]["rudder"]["area_m2"] == 0.0084 and doc["maneuver"]["rudder_deg"] == 15.0
    assert study.scenario["design"]["fins"]["rudder"]["area_m2"] == 0.0084  # the base is not changed


def test_list_mode_zips_axes_of_equal_length() -> None:
    study = sweep(
        [
            {"path": "speed_m_s", "values": [0.8, 1.0, 1.2]},
            {"path": "maneuver.rudder_deg", "values": [5, 10, 15]},
        ],
        mode="list",
    )
    assert [p.assignments for p in study.points()] == [
        {"speed_m_s": 0.8, "maneuver.rudder_deg": 5.0},
        {"speed_m_s": 1.0, "maneuver.rudder_deg": 10.0},
        {"speed_m_s": 1.2, "maneuver.rudder_deg": 15.0},
    ]
    axes = [
        {"path": "speed_m_s", "values": [0.8, 1.0]},
        {"path": "maneuver.rudder_deg", "values": [5, 10, 15]},
    ]
    e = error({"scenario": scenario(), "mode": "list", "axes": axes})
    assert e.field == "axes[1].values"
    assert "as many values as axes[0] (2): list mode zips the axes" in str(e)


def test_lhs_is_reproducible_from_its_seed_and_stratified() -> None:
    axes = [
        {"path": "speed_m_s", "start": 0.5, "stop": 1.5},
        {"path": "maneuver.rudder_deg", "start": -10, "stop": 10},
    ]
    n = 40
    a = sweep(axes, mode="lhs", samples=n, seed=7).points()
    b = sweep(axes, mode="lhs", samples=n, seed=7).points()
    c = sweep(axes, mode="lhs", samples=n, seed=8).points()
    assert a == b
    assert a != c
    for path, (lo, hi) in (("speed_m_s", (0.5, 1.5)), ("maneuver.rudder_deg", (-10.0, 10.0))):
        values = np.array([p.assignments[path] for p in a])
        strata = np.floor((values - lo) / (hi - lo) * n).astype(int)
        assert sorted(strata) == list(range(n))  # one sample in each of the n equal strata


def test_an_unknown_path_is_refused_with_the_fields_allowed_nearby() -> None:
    axes = [{"path": "speed_m_s", "values": [1]}, {"path": "design.hull.lenght_m", "values": [1.5]}]
    e = error({"scenario": scenario(), "axes": axes})
    assert e.field == "axes[1].path"
    assert str(e) == (
        "axes[1].path = 'design.hull.lenght_m': must be a numeric field of the scenario document "
        "(design.hull has: length_m, diameter_m, myring)"
    )
    # a scenario field left to its default counts (the normalised scenario has it)
    assert sweep([{"path": "maneuver.gains.pitch_kp", "values": [1.0, 2.0]}]).points()[1].assignments == {
        "maneuver.gains.pitch_kp": 2.0
    }
    e = error({"scenario": scenario(), "axes": [{"path": "maneuver.rudder", "values": [1]}]})
    assert "(maneuver has: rudder_deg, start_s, stern_plane_deg, gains)" in str(e)


def test_a_non_numeric_field_is_refused() -> None:
    e = error({"scenario": scenario(), "axes": [{"path": "maneuver.hold_depth", "values": [1]}]})
    assert str(e) == (
        "axes[0].path = 'maneuver.hold_depth': must be a numeric field "
        "(maneuver.hold_depth is false, a boolean)"
    )
    e = error({"scenario": scenario(), "axes": [{"path": "design.hull", "values": [1]}]})
    assert "design.hull is an object with family, length_m, diameter_m, myring" in str(e)
    e = error({"scenario": scenario(), "axes": [{"path": "design.mass.inertia_kg_m2", "values": [1]}]})
    assert "is null in the document; give it a number there first" in str(e)


def test_derivative_overrides_are_paths_by_their_sname_names() -> None:
    study = sweep([{"path": "design.derivatives_override.Nuudr", "values": [1.0, 2.0]}])
    assert study.scenario_document({"design.derivatives_override.Nuudr": 2.0})["design"][
        "derivatives_override"
    ] == {"Nuudr": 2.0}
    e = error(
        {"scenario": scenario(), "axes": [{"path": "design.derivatives_override.nuudr", "values": [1]}]}
    )
    assert e.field == "axes[0].path" and "did you mean Nuudr?" in str(e)


def test_too_many_points_say_the_bound_and_the_count() -> None:
    e = error({"scenario": scenario(), "axes": [
        {"path": "speed_m_s", "start": 0.5, "stop": 1.5, "num": 200},
        {"path": "maneuver.rudder_deg", "start": 0, "stop": 15, "num": 51}]})  # fmt: skip
    assert str(e) == "axes = '10200 points': must be at most 10000 points (the grid is 200 × 51 = 10200)"
    assert api.MAX_POINTS == 10_000


SPEED = {"path": "speed_m_s", "values": [1]}


@pytest.mark.parametrize(
    ("doc", "field", "words"),
    [
        ({"axes": [SPEED], "sampels": 3}, "sampels", "did you mean `samples`?"),
        ({"axes": []}, "axes", "a list of 1 to 8 axes"),
        ({"axes": [SPEED, SPEED]}, "axes[1].path", "a path not given before"),
        ({"axes": [SPEED | {"num": 3}]}, "axes[0].num", "absent when values are given"),
        ({"axes": [SPEED], "mode": "lhs"}, "axes[0].values", "absent: an lhs axis is a range"),
        ({"axes": [SPEED], "kind": "sensitivity"}, "kind", "sweep (the document"),
        ({"axes": [SPEED | {"values": ["fast"]}]}, "axes[0].values[0]", "a number"),
    ],
)
def test_bad_sweep_documents_name_their_field(doc: dict[str, Any], field: str, words: str) -> None:
    e = error({"scenario": scenario(), **doc})
    assert e.field == field and words in str(e)


def test_an_invalid_base_scenario_names_the_field_from_the_study_root() -> None:
    bad = scenario() | {"design_patch": {"hull": {"length_m": -1.0}}}
    e = error({"scenario": bad, "axes": [{"path": "speed_m_s", "values": [1]}]})
    assert e.field == "scenario.design.hull.length_m"
    e = error({"scenario": "no-such-scenario", "axes": [{"path": "speed_m_s", "values": [1]}]})
    assert e.field == "scenario" and "a shipped scenario name" in str(e)


def test_a_sensitivity_has_the_base_then_each_parameter_low_and_high() -> None:
    study = api.parse_study(
        {"scenario": scenario(), "parameters": ["speed_m_s", "design.hull.length_m", "design.mass.xg_m"],
         "step_percent": 10},
        "sensitivity",
    )  # fmt: skip
    spec = study.spec
    assert isinstance(spec, Sensitivity)
    assert spec.metrics == MANEUVERS["turning"].SENSITIVITY_METRICS
    assert spec.skipped == {"design.mass.xg_m": "zero in the base: a relative step does not move it"}
    points = study.points()
    assert [p.assignments for p in points] == [
        {},
        {"speed_m_s": 1.0 * 0.9},
        {"speed_m_s": 1.0 * 1.1},
        {"design.hull.length_m": 1.6 * 0.9},
        {"design.hull.length_m": 1.6 * 1.1},
    ]


def test_a_derivatives_sensitivity_takes_every_derivative_the_model_uses() -> None:
    study = api.parse_study({"scenario": scenario(), "parameters": ["derivatives"]}, "sensitivity")
    spec = study.spec
    assert isinstance(spec, Sensitivity)
    values = api.derivatives(api.load_design(api.library.load("designs", "fig5-myring"))).values
    names = [p.path.rsplit(".", 1)[1] for p in spec.parameters]
    assert all(values[n] != 0.0 for n in names)
    assert {p.path.rsplit(".", 1)[1]: p.base_value for p in spec.parameters} == {n: values[n] for n in names}
    prefix = "design.derivatives_override."
    assert (
        "cross flow along the hull" in spec.skipped[prefix + "Nrr"]
    )  # the integrated cross flow does not use it
    assert "Yrdot" in spec.skipped[prefix + "Nvdot"]
    yrdot = next(p for p in spec.parameters if p.path == prefix + "Yrdot")
    assert yrdot.linked == (prefix + "Nvdot",)
    assert len(names) + len(spec.skipped) == len(values)
    assert len(study.points()) == 1 + 2 * len(names)
    split = api.parse_study(
        {"scenario": scenario(cross_flow="split"), "parameters": ["derivatives"]}, "sensitivity"
    )
    assert isinstance(split.spec, Sensitivity)
    assert prefix + "Nrr" in [p.path for p in split.spec.parameters]


def test_an_explicit_derivative_parameter_takes_its_estimate_and_its_mirror() -> None:
    prefix = "design.derivatives_override."
    doc = {"scenario": scenario(), "parameters": [prefix + "Yrdot", prefix + "Nuudr", prefix + "Nrr"]}
    study = api.parse_study(doc, "sensitivity")
    spec = study.spec
    assert isinstance(spec, Sensitivity)
    values = api.derivatives(api.load_design(api.library.load("designs", "fig5-myring"))).values
    yrdot, nuudr = spec.parameters
    assert (yrdot.base_value, yrdot.linked) == (values["Yrdot"], (prefix + "Nvdot",))
    assert nuudr.base_value == values["Nuudr"] and list(spec.skipped) == [prefix + "Nrr"]
    assert study.points()[1].assignments == {
        prefix + "Yrdot": values["Yrdot"] * 0.9,
        prefix + "Nvdot": values["Yrdot"] * 0.9,
    }
    e = error({"scenario": scenario(), "parameters": [prefix + "Nvdot"]}, "sensitivity")
    assert str(e) == (
        "parameters[0] = 'design.derivatives_override.Nvdot': must be "
        "design.derivatives_override.Yrdot (M_A is symmetric: Nvdot moves with it)"
    )


def test_a_comparison_has_a_point_per_design_and_unique_labels() -> None:
    doc = api.library.load("designs", "fig5-myring") | {"name": "fig5-myring"}
    study = api.parse_study(
        {"scenario": scenario(), "designs": ["fig5-myring", doc, "remus100"]}, "comparison"
    )
    assert [p.assignments for p in study.points()] == [
        {"design": "fig5-myring (1)"}, {"design": "fig5-myring (2)"}, {"design": "remus100"}]  # fmt: skip
    assert study.scenario_document({"design": "remus100"})["design"]["name"] == "remus100"
    e = error({"scenario": scenario(), "designs": ["fig5-myring", {"hull": {}}]}, "comparison")
    assert e.field.startswith("designs[1].")
    e = error({"scenario": scenario(), "designs": ["fig5-myring"]}, "comparison")
    assert e.field == "designs" and "a list of 2 to 20 designs" in str(e)
    # the scenario's design_patch applies to every design; its own design is replaced
    patched = scenario(design_patch={"mass": {"zg_m": 0.02}})
    study = api.parse_study({"scenario": patched, "designs": ["fig5-myring", "remus100"]}, "comparison")
    assert "design" not in study.scenario and "design_patch" not in study.scenario
    assert [study.scenario_document(p.assignments)["design"]["mass"]["zg_m"] for p in study.points()] == [
        0.02,
        0.02,
    ]


def test_an_optimisation_needs_a_budget_of_at_least_one_generation() -> None:
    doc = {
        "scenario": scenario(),
        "variables": [{"path": "design.fins.rudder.span_m", "lower": 0.06, "upper": 0.12},
                      {"path": "maneuver.rudder_deg", "lower": 5, "upper": 15}],
        "objective": {"metric": "tactical_diameter_m"},
        "constraints": [{"kind": "stable", "planes": ["horizontal"]}, {"kind": "buoyancy", "tolerance_n": 2}],
        "popsize": 10,
    }  # fmt: skip
    study = api.parse_study(doc, "optimization")
    spec = study.spec
    assert isinstance(spec, Optimization)
    assert spec.population == 20 and spec.x0 == (0.09, 15.0) and study.stability
    e = error(doc | {"max_evaluations": 19}, "optimization")
    assert (
        str(e) == "max_evaluations = 19: must be >= 20, one generation (popsize 10 × 2 variables, at least 5)"
    )
    e = error(doc | {"constraints": [{"kind": "metric", "metric": "advance_m"}]}, "optimization")
    assert e.field == "constraints[0].max"
    e = error(doc | {"constraints": [{"kind": "stiff"}]}, "optimization")
    assert e.field == "constraints[0].kind" and "stable, buoyancy, metric, fin_area" in str(e)
    with pytest.raises(ValueError, match="optimize"):
        study.points()


def test_every_shipped_study_parses_as_its_kind() -> None:
    names = api.study_names()
    assert {api.load_study(n)["kind"] for n in names} == set(api.explore.KINDS)
    for name in names:
        doc = api.load_study(name)
        study = api.parse_study(doc, doc["kind"])
        assert study.name == name
        json.dumps(study.scenario, allow_nan=False)


# -- checked before any run (issue 21, item 5) --------------------------------------------------------


def test_an_axis_value_outside_its_fields_fixed_range_is_refused_naming_it() -> None:
    # a mass of -5 kg: every point that takes it fails, whatever the other axes do
    e = error({"scenario": scenario(), "axes": [
        {"path": "maneuver.rudder_deg", "values": [5, 10]},
        {"path": "design.mass.mass_kg", "values": [37, -5, -6]},
    ]})  # fmt: skip
    assert isinstance(e, api.DesignError) and e.field == "axes[1].values[1]"
    assert str(e) == "axes[1].values[1] = -5.0: must be > 0 and <= 1e+07 (the range of design.mass.mass_kg)"
    ranged = error({"scenario": scenario(), "axes": [{"path": "design.fins.rudder.taper_ratio", "start": 0.5,
                                                     "stop": 1.5, "num": 3}]})  # fmt: skip
    assert ranged.field == "axes[0].stop" and "<= 1 (the range of design.fins.rudder.taper_ratio)" in str(
        ranged
    )
    lhs = error({"scenario": scenario(), "mode": "lhs", "samples": 4,
                 "axes": [{"path": "speed_m_s", "start": 0.0, "stop": 2.0}]})  # fmt: skip
    assert lhs.field == "axes[0].start" and "> 0" in str(lhs)


def test_a_value_that_another_axis_makes_valid_is_left_to_its_points() -> None:
    # fins at 2.8 m lie off the 1.6 m hull but on the 3 m one: only the points of the short hull fail
    study = sweep([
        {"path": "design.hull.length_m", "values": [1.6, 3.0]},
        {"path": "design.fins.rudder.position_from_nose_m", "values": [1.45, 2.8]},
    ])  # fmt: skip
    assert len(study.points()) == 4
    # a rudder beyond the fins' max deflection: a bound another field moves, so left to the points
    assert len(sweep([{"path": "maneuver.rudder_deg", "values": [40.0]}]).points()) == 1


def test_an_optimisation_variable_outside_its_fields_range_is_refused() -> None:
    doc = {
        "scenario": scenario(),
        "variables": [{"path": "design.mass.mass_kg", "lower": -5, "upper": 40}],
        "objective": {"metric": "tactical_diameter_m"},
    }
    e = error(doc, "optimization")
    assert e.field == "variables[0].lower" and "(the range of design.mass.mass_kg)" in str(e)


def test_the_metric_names_of_each_maneuver_are_those_its_runs_have() -> None:
    # each maneuver declares its metric names so that studies are checked before any run: they must
    # be what the runs give, every one of them (the shipped scenarios, in a current and cut short,
    # and a run that stops)
    given: dict[str, set[str]] = {kind: set() for kind in MANEUVERS}
    for name in library_names():
        doc = api.library.load("scenarios", name)
        for variant in (
            doc,
            doc | {"current": {"speed_m_s": 0.2, "direction_deg": 90.0}},
            doc | {"duration_s": 0.05},
        ):
            s = api.parse_scenario(variant)
            given[s.maneuver.kind] |= set(api.simulate(s).metrics) - {"maneuver", "undefined"}
    light = api.library.load("scenarios", "straight") | {"initial_depth_m": 0.5, "duration_s": 200.0}
    light["design_patch"] = {"mass": {"mass_kg": 35.0}}  # 2 kg light: it rises and stops at the surface
    stopped = set(api.simulate(api.parse_scenario(light)).metrics)
    assert {"stop_reason", "stop_time_s"} <= stopped <= {*metric_names("straight"), "maneuver", "undefined"}
    for kind, names in given.items():
        assert names | {"stop_reason", "stop_time_s"} == set(metric_names(kind)), kind


def library_names() -> list[str]:
    return list(api.library.names("scenarios"))
