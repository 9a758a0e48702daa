"""The scenario's and the design's JSON Schemas in the OpenAPI document (maneuvers/schema.py,
design.section_schemas, service.app.contract):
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
    # (a subnormal number is refused by every reader; a normal one whose cube underflows by the family)
    doc = api.library.load("designs", "fig5-myring")
    for length, message in ((5e-324, "(a normal float)"), (1e-120, "its cube is a normal float")):
        doc["hull"]["myring"]["tail_length_m"] = length
        assert validator("DesignCreate").is_valid(doc)
        with pytest.raises(api.DesignError) as e:
            api.load_design(doc)
        assert e.value.field == "hull.myring.tail_length_m" and message in str(e.value), length


def test_an_offsets_table_shorter_than_the_reader_takes_is_refused_by_both() -> None:
    # the table's fewest points: the reader's (hull/offsets.py), which the schema's minItems is made from
    doc = {"name": "short", "hull": {"family": "offsets", "offsets": {"x_m": [0.0, 1.0], "r_m": [0.0, 0.1]}}}
    assert not validator("DesignCreate").is_valid(doc)
    with pytest.raises(api.DesignError) as e:
        api.load_design(doc)
    assert e.value.field == "hull.offsets.x_m" and "3" in str(e.value)
    doc["hull"]["offsets"] = {"x_m": [0.0, 0.5, 1.0], "r_m": [0.0, 0.1, 0.0]}
    assert validator("DesignCreate").is_valid(doc)


def _at(schemas: dict[str, Any], path: str) -> dict[str, Any]:
    """The schema of a design field at its dotted path (through a nullable object's ``anyOf`` and
    the references to the shared schemas)."""

    def resolved(node: dict[str, Any]) -> dict[str, Any]:
        return schemas[node["$ref"].rsplit("/", 1)[1]] if "$ref" in node else node

    node = schemas["DesignCreate"]
    for key in path.split("."):
        node = next(resolved(s) for s in node.get("anyOf", [node]) if resolved(s).get("type") == "object")
        node = node["properties"][key]
    return node


def test_every_declared_design_field_is_in_the_design_schema_with_its_unit_and_bounds() -> None:
    schemas = json.loads(OPENAPI.read_text())["components"]["schemas"]
    design = schemas["DesignCreate"]
    declared = api.design_fields()
    # method and speed, the hull's length and diameter, 3 mass, 3 inertia, 3 fins, 2 x 5 planform,
    # 6 propeller, 3 fluid, hydro's fin aspect-ratio factor
    assert len(declared) == 33
    for field in declared:
        schema = _at(schemas, field["path"])
        typed = next((s for s in schema.get("anyOf", [schema]) if s.get("type") != "null"), schema)
        if field["unit"] != "-":
            assert schema["x-unit"] == field["unit"], field["path"]
        for bound, name in (
            ("gt", "exclusiveMinimum"),
            ("ge", "minimum"),
            ("lt", "exclusiveMaximum"),
            ("le", "maximum"),
        ):
            assert typed.get(name) == field[bound], (field["path"], name)
        assert schema.get("default") == field["default"], field["path"]
    for section in ("Mass", "Fins", "Propeller", "Fluid", "Hydro"):  # closed, as the core reads them
        assert schemas[f"Design{section}"]["additionalProperties"] is False, section
    assert design["additionalProperties"] is False
    assert _at(schemas, "fluid.density_kg_m3") | {"description": ""} == {
        "type": "number", "exclusiveMinimum": 0.0, "maximum": 2e4, "x-unit": "kg/m^3", "default": 1026.0,
        "description": "",
    }  # fmt: skip


@pytest.mark.parametrize(
    ("path", "value"),
    [
        ("colour", "yellow"),  # an unknown key at the top
        ("mass.colour", 1.0),  # and in a section
        ("fluid.density_kg_m3", 0.0),
        ("fins.rudder.sweep_deg", 70.0),
        ("fins.stern_plane.spam_m", 0.1),  # a typo of span_m
        ("propeller.kt", [0.28, -0.22]),
        ("propeller.wake_fraction", 1.0),
        ("propeller.hand", "both"),
        ("mass.inertia_kg_m2", {"ixx": 1.0, "iyy": 1.0}),
        ("hydro.fin_aspect_ratio_factor", 3.0),
        ("method", "cfd"),
    ],
)
def test_what_the_core_refuses_in_a_design_the_schema_refuses(path: str, value: Any) -> None:
    doc = api.library.load("designs", "fig5-myring")
    *parents, key = path.split(".")
    node = doc
    for part in parents:
        node = node.setdefault(part, {})
    node[key] = value
    assert not validator("DesignCreate").is_valid(doc), path
    with pytest.raises(api.DesignError):
        api.load_design(doc)


@pytest.mark.parametrize("key", ["mass", "fluid", "hydro", "derivatives_override"])
def test_a_section_the_core_reads_as_left_out_when_null_the_schema_admits_null(key: str) -> None:
    doc = api.library.load("designs", "fig5-myring") | {key: None}
    assert validator("DesignCreate").is_valid(doc)
    assert api.load_design(doc) == api.load_design({k: v for k, v in doc.items() if k != key})


@pytest.mark.parametrize("value", [0, "", False, []])
def test_derivatives_override_is_an_object_or_null(value: Any) -> None:
    doc = api.library.load("designs", "fig5-myring") | {"derivatives_override": value}
    assert not validator("DesignCreate").is_valid(doc)
    with pytest.raises(api.DesignError, match="derivatives_override"):
        api.load_design(doc)
