"""The scenario's JSON Schema in the OpenAPI document (maneuvers/schema.py, service.app.contract):
generated from the declarations the core reads by, it admits every shipped scenario and design and
refuses what the core refuses by its declarations (an unknown key, a value out of range)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import jsonschema_rs
import pytest

from auvsim_core import api
from auvsim_core.errors import UnknownFieldError
from auvsim_core.maneuvers.catalog import MANEUVERS

OPENAPI = Path(__file__).resolve().parents[1] / "openapi" / "openapi.json"


def validator(component: str) -> Any:
    schemas = json.loads(OPENAPI.read_text())["components"]["schemas"]
    root = {"$ref": f"#/components/schemas/{component}", "components": {"schemas": schemas}}
    return jsonschema_rs.Draft202012Validator(root)


def test_every_shipped_scenario_and_design_is_valid() -> None:
    scenario, design = validator("Scenario"), validator("DesignCreate")
    for name in api.library.names("scenarios"):
        doc = api.library.load("scenarios", name)
        assert scenario.is_valid(doc), (name, [e.message for e in scenario.iter_errors(doc)])
        normalised = api.parse_scenario(doc).to_dict()  # every default spelled out, the design inline
        assert scenario.is_valid(normalised), (name, [e.message for e in scenario.iter_errors(normalised)])
    for name in api.library.names("designs"):
        assert design.is_valid(api.library.load("designs", name)), name


def test_the_maneuver_is_a_union_discriminated_by_type_with_units_and_bounds() -> None:
    schemas = json.loads(OPENAPI.read_text())["components"]["schemas"]
    union = schemas["Maneuver"]
    assert union["discriminator"]["propertyName"] == "type"
    assert sorted(union["discriminator"]["mapping"]) == sorted(MANEUVERS)
    turning = schemas["ManeuverTurning"]
    assert turning["properties"]["type"] == {"type": "string", "const": "turning"}
    rudder = turning["properties"]["rudder_deg"]
    # the reader's bound is the design's max deflection, at most 45 deg (design.py): the widest
    assert (rudder["x-unit"], rudder["default"], rudder["minimum"], rudder["maximum"]) == (
        "deg",
        15.0,
        -45.0,
        45.0,
    )
    switch = schemas["ManeuverZigzag"]["properties"]["switch_deg"]
    assert (switch["exclusiveMinimum"], switch["maximum"], "default" in switch) == (0.0, 60.0, False)
    assert "default: the deflection" in switch["description"]


@pytest.mark.parametrize(
    "maneuver",
    [
        {"type": "turning", "rudder": 15.0},  # a typo of rudder_deg
        {"type": "zigzag", "switch_deg": 61.0},
        {"type": "schedule"},  # points are required
        {"type": "depth_change", "schedule": [{"t_s": 0.0}]},  # a row without its depth
        {"type": "straight", "gains": {"pitch_kp": -1.0}},
    ],
)
def test_what_the_core_refuses_by_its_declarations_the_schema_refuses(maneuver: dict[str, Any]) -> None:
    doc = {"design": "fig5-myring", "maneuver": maneuver}
    assert not validator("Scenario").is_valid(doc)
    with pytest.raises(api.DesignError):
        api.parse_scenario(doc)


def test_an_unknown_scenario_key_is_refused_by_both_naming_it() -> None:
    doc = {"design": "fig5-myring", "maneuver": {"type": "turning"}, "duration": 10.0}
    assert not validator("Scenario").is_valid(doc)
    with pytest.raises(UnknownFieldError) as e:
        api.parse_scenario(doc)
    assert e.value.field == "duration" and "duration_s" in str(e.value)  # the closest known key


def test_a_hull_length_at_the_schemas_open_bound_is_refused_naming_it() -> None:
    # the typed design schema lets a client (schemathesis) send tail_length_m = 5e-324 (> 0): the
    # cubic tail (Table 4) divides by its cube, so the core refuses it instead of dividing by zero
    doc = api.library.load("designs", "fig5-myring")
    doc["hull"]["myring"]["tail_length_m"] = 5e-324
    assert validator("DesignCreate").is_valid(doc)
    with pytest.raises(api.DesignError) as e:
        api.load_design(doc)
    assert e.value.field == "hull.myring.tail_length_m" and "its cube is a normal float" in str(e.value)
