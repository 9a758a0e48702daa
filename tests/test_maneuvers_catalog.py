"""The maneuver registry (maneuvers/catalog.py): each maneuver one class, which the scenario reader,
the metrics, the studies and the catalog read; its settings' declarations are what the reader
enforces."""

from __future__ import annotations

from typing import Any

import pytest

from auvsim_core import api, library
from auvsim_core.errors import DesignError
from auvsim_core.maneuvers.catalog import MANEUVERS, metric_names
from auvsim_core.maneuvers.scenario import parse_scenario


def test_every_maneuver_has_a_shipped_scenario_and_its_catalog_entry_is_its_class() -> None:
    kinds = {library.load("scenarios", n)["maneuver"]["type"] for n in library.names("scenarios")}
    assert kinds == set(MANEUVERS)
    for entry in api.maneuvers():
        cls = MANEUVERS[entry["type"]]
        assert [s["name"] for s in entry["settings"]] == list(cls.keys())
        assert entry["duration_s"] == cls.DURATION_S > 0.0
        assert set(entry["sensitivity_metrics"]) <= set(entry["metrics"]) == set(metric_names(cls.kind))


def test_each_metric_is_served_with_the_unit_a_run_reports_and_its_name_in_words() -> None:
    run = api.simulate(
        parse_scenario({"design": "fig5-myring", "maneuver": {"type": "turning"}, "duration_s": 30.0})
    )
    entry = next(m for m in api.maneuvers() if m["type"] == "turning")
    assert set(entry["metric_units"]) == set(entry["metric_labels"]) == set(entry["metrics"])
    assert {name: entry["metric_units"][name] for name in run.metrics.figures} == run.metrics.units
    assert entry["metric_units"]["tactical_diameter_L"] == "L (hull lengths)"
    assert entry["metric_labels"]["tactical_diameter_L"] == "tactical diameter"
    assert entry["metric_units"]["steady_yaw_rate_deg_s"] == "deg/s"
    assert entry["metric_labels"]["steady_yaw_rate_deg_s"] == "steady yaw rate"
    assert (entry["metric_units"]["turn_direction"], entry["metric_labels"]["turn_direction"]) == (
        "-",
        "turn direction",
    )
    depth = next(m for m in api.maneuvers() if m["type"] == "depth_change")
    name = "depth_change_rate_L_per_10s"
    assert (depth["metric_units"][name], depth["metric_labels"][name]) == ("L per 10 s", "depth change rate")


@pytest.mark.parametrize("kind", list(MANEUVERS))
def test_the_catalog_defaults_are_those_the_reader_fills_in(kind: str) -> None:
    # a document of the catalog's defaults (the examples of required settings) reads to the
    # maneuver the reader makes of a document that leaves them out
    entry = next(m for m in api.maneuvers() if m["type"] == kind)
    given = {s["name"]: s["example"] for s in entry["settings"] if s["required"]}
    shown = {s["name"]: s["default"] for s in entry["settings"] if s["default"] is not None}
    base: dict[str, Any] = {"design": "fig5-myring"}
    left_out = parse_scenario(base | {"maneuver": {"type": kind, **given}}).maneuver
    spelled = parse_scenario(base | {"maneuver": {"type": kind, **given, **shown}}).maneuver
    assert spelled == left_out
    assert {k: v for k, v in left_out.to_dict().items() if k in shown} == shown


@pytest.mark.parametrize(
    ("maneuver", "field", "allowed"),
    [
        ({"type": "turning", "rudder_deg": 16.0}, "maneuver.rudder_deg", "within ±15 deg"),
        ({"type": "turning", "start_s": -1.0}, "maneuver.start_s", ">= 0"),
        ({"type": "zigzag", "deflection_deg": 0.0}, "maneuver.deflection_deg", "> 0"),
        ({"type": "zigzag", "switch_deg": 61.0}, "maneuver.switch_deg", "<= 60"),
        ({"type": "schedule"}, "maneuver.points", "a list of 1 to 100000"),
        ({"type": "schedule", "interpolation": "step"}, "maneuver.interpolation", "one of linear, hold"),
        ({"type": "depth_change", "schedule": [{"t_s": 0.0}]}, "maneuver.schedule[0].depth_m", "required"),
        ({"type": "straight", "hold_depth": 1}, "maneuver.hold_depth", "true or false"),
    ],
)
def test_a_setting_out_of_its_declared_range_is_refused_naming_it(
    maneuver: dict[str, Any], field: str, allowed: str
) -> None:
    with pytest.raises(DesignError) as e:
        parse_scenario({"design": "fig5-myring", "maneuver": maneuver})
    assert e.value.field == field and allowed in str(e.value)


def test_a_design_dependent_default_is_told_in_words_and_applied() -> None:
    # fig5-myring's fins deflect at most 15 deg: the zigzag's 20 deg default is capped, the switch follows
    entry = next(m for m in api.maneuvers() if m["type"] == "zigzag")
    rules = {s["name"]: s["default_rule"] for s in entry["settings"] if s["default_rule"]}
    assert rules == {
        "deflection_deg": "20 deg or the design's fins.max_deflection_deg, the smaller",
        "switch_deg": "the deflection",
    }
    z = parse_scenario({"design": "fig5-myring", "maneuver": {"type": "zigzag"}}).maneuver
    assert (z.to_dict()["deflection_deg"], z.to_dict()["switch_deg"]) == (15.0, 15.0)
