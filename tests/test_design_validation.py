"""Bad designs fail with one clear message naming the field, its value and the allowed range."""

from __future__ import annotations

import copy
import math
from typing import Any

import pytest
from conftest import design_doc, load_design

from auvsim_core import library
from auvsim_core.design import parse_design
from auvsim_core.errors import DesignError, UnknownFieldError


def _with(path: str, value: Any, base: str = "fig5-myring") -> dict[str, Any]:
    doc = copy.deepcopy(design_doc(base))
    node = doc
    keys = path.split(".")
    for key in keys[:-1]:
        node = node[key]
    node[keys[-1]] = value
    return doc


CASES = [
    # (field to set, value, base design, field named in the error, words in the message)
    ("hull.length_m", 0.1, "fig5-myring", "hull.length_m", "> diameter_m (0.188 m)"),
    ("hull.diameter_m", -0.2, "fig5-myring", "hull.diameter_m", "> 0"),
    ("hull.length_m", math.nan, "fig5-myring", "hull.length_m", "finite"),
    ("hull.length_m", "long", "fig5-myring", "hull.length_m", "a number"),
    (
        "hull.family",
        "torpedo",
        "fig5-myring",
        "hull.family",
        "one of myring, suboff, drdc, series58, offsets",
    ),
    (
        "hull.myring.tail_half_angle_deg",
        40.0,
        "fig5-myring",
        "hull.myring.tail_half_angle_deg",
        "<= 29.42 deg",  # atan(1.5 D / tail_length) with D 0.188 m, tail 0.5 m
    ),
    (
        "hull.myring.nose_length_m",
        1.5,
        "fig5-myring",
        "hull.myring.nose_length_m",
        "mid-body cannot be negative",
    ),
    ("hull.myring.nose_offset_m", 0.3, "fig5-myring", "hull.myring.nose_offset_m", "< nose_length_m"),
    ("hull.length_m", 0.9, "drdc-auv", "hull.length_m", ">= 5 diameter_m"),
    ("hull.series58.cp", 0.9, "series58-auv", "hull.series58.cp", "within [0.4867, 0.7273]"),
    ("hull.series58.r0", 3.0, "series58-auv", "hull.series58.cp", "for m=0.4, r0=3, r1=0.1"),
    ("hull.offsets.x_m", [0.0, 0.3, 0.2, 1.5], "offsets-demo", "hull.offsets.x_m[2]", "strictly increasing"),
    (
        "fins.rudder.position_from_nose_m",
        1.7,
        "fig5-myring",
        "fins.rudder.position_from_nose_m",
        "must lie on the hull",
    ),
    ("fins.stern_plane.area_m2", -0.007, "fig5-myring", "fins.stern_plane.area_m2", "> 0"),
    ("fins.section", "NACA2412", "fig5-myring", "fins.section", "NACA0009, NACA0012, NACA0015, ELLIPSE"),
    ("fins.rudder.taper_ratio", 1.5, "fig5-myring", "fins.rudder.taper_ratio", "<= 1"),
    ("propeller.kt", [0.28, -0.22], "fig5-myring", "propeller.kt", "[k0, k1, k2]"),
    ("propeller.kt", [-0.1, -0.22, 0.0], "fig5-myring", "propeller.kt[0]", "> 0"),
    ("method", "cfd", "fig5-myring", "method", "one of seed, prestero"),
    (
        "derivatives_override",
        {"Yvvv": 1.0},
        "fig5-myring",
        "derivatives_override.Yvvv",
        "known derivative name",
    ),
    ("derivatives_override", {"yvv": 1.0}, "fig5-myring", "derivatives_override.yvv", "did you mean Yvv?"),
    ("mass.mass_kg", 0.0, "fig5-myring", "mass.mass_kg", "> 0"),
]


@pytest.mark.parametrize(("path", "value", "base", "field", "words"), CASES)
def test_bad_design_names_field_and_range(path: str, value: Any, base: str, field: str, words: str) -> None:
    with pytest.raises(DesignError) as info:
        parse_design(_with(path, value, base))
    assert info.value.field == field
    assert words in str(info.value)
    assert str(info.value).startswith(f"{field} = ")


@pytest.mark.parametrize(
    ("parent", "key", "base", "suggested"),
    [
        ("", "speed_ms", "fig5-myring", "speed_m_s"),
        ("hull", "lenght_m", "fig5-myring", "length_m"),
        ("hull.myring", "nose_lenght_m", "fig5-myring", "nose_length_m"),
        ("hull", "suboff", "fig5-myring", None),  # another family's parameters: not read, refused
        ("hull.offsets", "r_mm", "offsets-demo", "r_m"),
        ("mass", "Mass_kg", "fig5-myring", "mass_kg"),
        ("fins", "max_deflection", "fig5-myring", "max_deflection_deg"),
        ("fins.rudder", "spn_m", "fig5-myring", "span_m"),
        ("propeller", "diamter_m", "fig5-myring", "diameter_m"),
        ("fluid", "density", "fig5-myring", "density_kg_m3"),
        ("hydro", "added_mas", "fig5-myring", "added_mass"),
        ("", "colour", "fig5-myring", None),
    ],
)
def test_an_unknown_key_is_refused_with_the_closest_known_one(
    parent: str, key: str, base: str, suggested: str | None
) -> None:
    # a key the reader does not read would be ignored silently (issue 21, item 2): a typo runs the default
    doc = copy.deepcopy(design_doc(base))
    node = doc
    for part in filter(None, parent.split(".")):
        node = node.setdefault(part, {})
    node[key] = 1.0
    with pytest.raises(UnknownFieldError) as info:
        parse_design(doc)
    field = f"{parent}.{key}" if parent else key
    assert info.value.field == field and info.value.suggestion == suggested
    hint = f"; did you mean `{suggested}`?" if suggested else ""
    assert str(info.value).startswith(f"{field}: unknown field{hint} (the keys: ")


def test_an_unknown_inertia_key_is_named_under_mass() -> None:
    doc = _with("mass.inertia_kg_m2", {"iyy": 5.0, "izz": 5.0, "Ixx": 1.0})
    refused = r"^mass\.inertia_kg_m2\.Ixx: unknown field; did you mean `ixx`\?"
    with pytest.raises(UnknownFieldError, match=refused):
        parse_design(doc)


def test_non_object_document_refused() -> None:
    with pytest.raises(DesignError, match="design = 'list': must be a JSON object"):
        parse_design([1, 2])


def test_demo_designs_parse(demo_name: str) -> None:
    design = load_design(demo_name)
    assert design.name == demo_name
    assert design.fins.rudder.root_chord_m > 0
    # every shipped fin lies on its hull
    assert design.fins.rudder.position_from_nose_m < design.hull.length_m


def test_fin_planform_chords() -> None:
    fin = load_design("fig5-myring").fins.rudder
    # trapezoid: S = b (c_r + c_t)/2 with c_t = λ c_r (S 0.0084 m², b 0.09 m, λ 0.5)
    assert fin.root_chord_m == pytest.approx(2 * 0.0084 / (0.09 * 1.5))
    assert fin.span_m * (fin.root_chord_m + fin.tip_chord_m) / 2 == pytest.approx(0.0084)
    assert fin.aspect_ratio == pytest.approx(0.09**2 / 0.0084)


def test_a_subnormal_number_is_refused_wherever_a_number_is_read() -> None:
    # schemathesis posted a stern plane of 5e-324 m² (its aspect ratio b²/S was inf) and a kinematic
    # viscosity of 5e-324 m²/s (the Reynolds number U L/ν was inf): each a 500
    doc = library.load("designs", "fig5-myring")
    doc["fins"]["stern_plane"]["area_m2"] = 5e-324
    with pytest.raises(DesignError, match=r"fins\.stern_plane\.area_m2.*normal float"):
        parse_design(doc)
    doc["fins"]["stern_plane"]["area_m2"] = 0.007
    doc["mass"]["zg_m"] = -5e-324  # a bound of ±1e3 m admits it: the guard is the reader's own
    with pytest.raises(DesignError, match=r"mass\.zg_m.*normal float"):
        parse_design(doc)
