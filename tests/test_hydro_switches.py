"""The modelling switches of a design's ``hydro`` section: hull-mounted fins, the paper preset, bare hulls."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path
from typing import Any

import pytest

from auvsim_core import library
from auvsim_core.design import PAPER_PRESET, SWITCHES, HydroOptions, hydro_switches, parse_design
from auvsim_core.errors import DesignError
from auvsim_core.fins.planform import FinPlanform
from auvsim_core.hydro.derivatives import Derivatives, estimate_derivatives
from auvsim_core.hydro.strips import lift_point_from_nose_m
from auvsim_core.maneuvers.scenario import merge_patch


def _estimate(name: str = "fig5-myring", **patch: Any) -> Derivatives:
    return estimate_derivatives(parse_design(merge_patch(library.load("designs", name), patch)))


# Today's figures (main at 587b7f0, before the physics issue) of the fig5-myring design, which the
# paper preset must still give: the paper's literal reading (free fin AR, strip added mass, Hoerner
# body lift, lift at the fin position).
PAPER_FIG5 = {
    "Xudot": -0.9824098714850692,
    "Yvdot": -37.81978235878618,
    "Nrdot": -5.91407924414292,
    "Yuv": -38.11142898618907,
    "Nuv": -19.850504845233125,
    "Yuudr": -11.587425021262462,
    "Nuudr": 8.471093204627426,
    "Yvv": -151.1019489431264,
    "Nrr": -15.075497882618034,
}


def test_the_paper_preset_reproduces_the_papers_reading() -> None:
    values = _estimate(hydro={"preset": "paper"}).values
    for name, value in PAPER_FIG5.items():
        assert values[name] == pytest.approx(value, rel=1e-12), name


def test_keys_beside_the_preset_override_it() -> None:
    d = _estimate(hydro={"preset": "paper", "fin_aspect_ratio_factor": 2.0})
    assert d.assumptions["hydro"]["added_mass"] == "strip"
    assert d.assumptions["hydro"]["fin_aspect_ratio_factor"] == 2.0
    assert d.values["Yuudr"] != pytest.approx(PAPER_FIG5["Yuudr"], rel=1e-3)


def test_every_output_states_the_switches() -> None:
    out = _estimate().to_dict()
    assert out["hydro"] == {
        "fin_aspect_ratio_factor": 2.0,
        "added_mass": "spheroid",
        "axial_added_mass": "ring_sources",
        "body_lift": "slender",
        "fin_lift_point": "quarter_chord",
        "cross_flow": "integrated",
        "cross_flow_drag": "allen_perkins",
        "linear_damping": "none",
        "fin_interference": "fin_body",
        "fin_roll_damping": "strip",
        "fin_coupling": "lift",
        "propeller_torque": "kq",
        "preset": None,
    }


# Xudot of the defaults before the ring sources (main at 23b5bf0): the equivalent spheroid's, which
# hydro.axial_added_mass = spheroid keeps
SPHEROID_XUDOT = {"fig5-myring": -1.1412939771932005, "remus100": -1.3790570199461953}


@pytest.mark.parametrize("name", sorted(SPHEROID_XUDOT))
def test_the_axial_switch_keeps_the_spheroids_xudot(name: str) -> None:
    spheroid = _estimate(name, hydro={"axial_added_mass": "spheroid"})
    assert spheroid.values["Xudot"] == pytest.approx(SPHEROID_XUDOT[name], rel=1e-12)
    # the default's ring sources: the 3-D panel method's (tests/data/bem_reference.json) within 1 %,
    # 12–25 % more than the spheroid's (docs/physics.md, Axial added mass)
    reference = json.loads((Path(__file__).parent / "data" / "bem_reference.json").read_text())
    rings = _estimate(name)
    assert rings.values["Xudot"] == pytest.approx(reference["hulls"][name]["bem"]["Xudot"], rel=0.01)
    assert rings.assumptions["hydro"]["axial_added_mass"] == "ring_sources"


def test_the_reflection_plane_doubles_the_effective_aspect_ratio() -> None:
    # fig5's rudder: AR 0.964. Eq. 27 at AR gives 1.344 /rad, at 2 AR 2.32 /rad.
    free = _estimate(hydro={"fin_aspect_ratio_factor": 1.0}).fins["rudder"]
    mounted = _estimate().fins["rudder"]
    assert free.aspect_ratio == pytest.approx(0.964, abs=5e-4)
    assert free.lift_slope_per_rad == pytest.approx(1.344, abs=5e-4)
    assert mounted.effective_aspect_ratio == pytest.approx(2.0 * 0.964, abs=1e-3)
    assert mounted.lift_slope_per_rad == pytest.approx(2.323, abs=5e-4)


@pytest.mark.parametrize(("method", "tolerance"), [("prestero", 0.06), ("seed", 0.20)])
def test_a_hull_mounted_fin_of_aspect_ratio_1_against_a_semispan_wing(method: str, tolerance: float) -> None:
    # Pelletier & Mueller (2000), J. Aircraft 37(5), "semiwing AR 1" (a semi-span model: the wall is
    # the reflection plane), Re 1.4e5: C_L 0.30 at 6 deg and 0.50 at 10 deg, a slope of 2.9 /rad, as
    # digitised in a secondary source (docs/physics.md has the caveat). The free-fin reading
    # (factor 1) is 40 % below it.
    doc = library.load("designs", "fig5-myring")
    doc["method"] = method
    doc["fins"]["rudder"] |= {"area_m2": 0.01, "span_m": 0.1, "taper_ratio": 1.0}  # AR 1
    design = parse_design(doc)
    slope = estimate_derivatives(design).fins["rudder"].lift_slope_per_rad
    assert slope == pytest.approx(2.9, rel=tolerance)
    doc["hydro"] = {"fin_aspect_ratio_factor": 1.0}
    free = estimate_derivatives(parse_design(doc)).fins["rudder"].lift_slope_per_rad
    assert free < 0.72 * 2.9


def test_the_lift_acts_at_the_quarter_chord_of_the_mean_aerodynamic_chord() -> None:
    # a rectangular unswept fin: MAC = chord, at mid span; its quarter chord is c/4 aft of the LE
    rect = FinPlanform(area_m2=0.01, span_m=0.1, taper_ratio=1.0, sweep_deg=0.0, position_from_nose_m=1.5)
    assert lift_point_from_nose_m(rect) == pytest.approx(1.5 - 0.5 * 0.1 + 0.25 * 0.1, rel=1e-12)
    # swept by 30 deg: the point moves aft by y_mac tan Ω, y_mac = b/2 for a rectangle
    swept = FinPlanform(area_m2=0.01, span_m=0.1, taper_ratio=1.0, sweep_deg=30.0, position_from_nose_m=1.5)
    shift = 0.05 * math.tan(math.radians(30.0))
    assert lift_point_from_nose_m(swept) == pytest.approx(lift_point_from_nose_m(rect) + shift, rel=1e-12)


def test_a_bare_hull_is_a_valid_design() -> None:
    doc = library.load("designs", "fig5-myring")
    doc["fins"] |= {"rudder": None, "stern_plane": None}
    d = estimate_derivatives(parse_design(doc))
    assert set(d.fins) == set()
    assert d.values["Yuudr"] == 0.0 and d.values["Muuds"] == 0.0
    assert all(value == 0.0 for value in d.components["rudders"].values())
    # the body alone: slender-body lift Yuv = −π ρ R(x₀)² at the separation station x₀
    x0 = d.assumptions["body_lift_separation_from_nose_m"]
    r0 = float(parse_design(doc).hull.radius(x0))
    assert d.values["Yuv"] == pytest.approx(-math.pi * 1026.0 * r0 * r0, rel=1e-5)  # strips interpolated
    assert d.values["Nuv"] == pytest.approx(d.components["body"]["Nuv"], rel=1e-12)


def test_unknown_switch_values_name_the_field() -> None:
    with pytest.raises(DesignError, match=r"hydro\.added_mass.*spheroid, strip, bem"):
        _estimate(hydro={"added_mass": "lamb"})
    with pytest.raises(DesignError, match=r"hydro\.fin_aspect_ratio_factor"):
        _estimate(hydro={"fin_aspect_ratio_factor": 3.0})


def test_the_bem_switch_takes_the_hulls_added_mass_from_capytaine() -> None:
    # the body part is BEM's 6×6 (tests/data/bem_reference.json, default mesh); the fins add theirs
    reference = json.loads((Path(__file__).parent / "data" / "bem_reference.json").read_text())
    bem = reference["hulls"]["fig5-myring"]["bem_default_mesh"]
    d = _estimate(hydro={"added_mass": "bem"})
    body = d.components["body"]
    for name in ("Xudot", "Yvdot", "Nrdot", "Yrdot", "Zqdot"):
        assert body[name] == pytest.approx(bem[name], rel=1e-6), name
    assert d.values["Yvdot"] == pytest.approx(body["Yvdot"] + d.components["rudders"]["Yvdot"], rel=1e-12)
    assert d.assumptions["hydro"]["added_mass"] == "bem"


def test_every_switch_of_the_hydro_options_is_registered_with_the_values_the_reader_takes() -> None:
    # SWITCHES (served at /catalog/hydro-switches, the GUI's selects) names each str option of
    # HydroOptions; each of its values reads, and any other is refused naming the allowed ones
    named = {f.name for f in dataclasses.fields(HydroOptions)} - {"fin_aspect_ratio_factor"}
    assert {s.key for s in SWITCHES} == named
    base = library.load("designs", "fig5-myring")
    for switch in SWITCHES:
        for value in switch.choices:
            hydro = parse_design(base | {"hydro": {switch.key: value}}).hydro
            assert getattr(hydro, switch.key) == value or switch.key == "preset", (switch.key, value)
        with pytest.raises(DesignError, match=f"hydro.{switch.key}") as refused:
            parse_design(base | {"hydro": {switch.key: "no-such-model"}})
        assert all(value in str(refused.value) for value in switch.choices), str(refused.value)
    served = {s["key"]: s for s in hydro_switches()}
    assert served["added_mass"]["default"] == HydroOptions().added_mass
    assert served["added_mass"]["paper"] == PAPER_PRESET.added_mass
