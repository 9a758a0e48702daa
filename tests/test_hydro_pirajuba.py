"""Pirajuba (paper Table 6): the added-mass terms within 15 % of the paper's own "present value" column.

Source: Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering 26(12),
Table 6 "Calculated coefficients by GUI and [22]", column "Present value": m − Xudot 74.45 kg,
m − Yvdot 145.72 kg, Yrdot 5.47 kg m, Nvdot 5.47 kg m, Izz − Nrdot 39.48 kg m². The Pirajuba
hull shape is not published; the demo design assumes one (docs/pirajuba.md says which and why).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from auvsim_core import library
from auvsim_core.design import parse_design
from auvsim_core.hydro.derivatives import Derivatives, estimate_derivatives

TOLERANCE = 0.15


def _estimate(method: str) -> Derivatives:
    # Table 6 holds the paper's own strip-theory values: compare them under its literal reading
    doc = library.load("designs", "pirajuba")
    doc["method"] = method
    doc["hydro"] = {"preset": "paper"}
    return estimate_derivatives(parse_design(doc))


def _table6(d: Derivatives) -> dict[str, float]:
    m, v = d.mass_properties.mass_kg, d.values
    return {
        "m - Xudot": m - v["Xudot"],
        "m - Yvdot": m - v["Yvdot"],
        "Yrdot": v["Yrdot"],
        "Nvdot": v["Nvdot"],
        "Izz - Nrdot": d.mass_properties.izz_kg_m2 - v["Nrdot"],
    }


def test_pirajuba_main_dimensions_are_the_papers() -> None:
    # paper §5-1: L 1.88 m, D 0.234 m, m 72.8 kg
    d = _estimate("seed")
    assert d.geometry.length_m == 1.88 and d.geometry.diameter_m == 0.234
    assert d.mass_properties.mass_kg == 72.8


@pytest.mark.parametrize(
    ("entry", "paper"), [("m - Xudot", 74.45), ("m - Yvdot", 145.72), ("Izz - Nrdot", 39.48)]
)
def test_seed_method_matches_table6_diagonal_terms(entry: str, paper: float) -> None:
    assert _table6(_estimate("seed"))[entry] == pytest.approx(paper, rel=TOLERANCE)


@pytest.mark.parametrize(
    ("entry", "paper"),
    [("m - Xudot", 74.45), ("m - Yvdot", 145.72), ("Yrdot", 5.47), ("Nvdot", 5.47), ("Izz - Nrdot", 39.48)],
)
def test_prestero_method_matches_table6(entry: str, paper: float) -> None:
    assert _table6(_estimate("prestero"))[entry] == pytest.approx(paper, rel=TOLERANCE)


def test_seed_coupling_is_the_fins_alone_about_the_cb() -> None:
    # About the CB the body's ∫ x π ρ R² dx vanishes (the CB is the centroid of π R²), so the seed
    # method's Yrdot is the flat fins' k_tr π ρ c² b/4 lumped at x_f: well under Table 6's 5.47
    # (docs/pirajuba.md explains the gap; the prestero fin–body section closes it).
    d = _estimate("seed")
    body = d.components["body"]["Yrdot"]
    assert abs(body) < 1e-5 * d.mass_properties.mass_kg * d.geometry.length_m
    assert d.values["Yrdot"] == pytest.approx(d.components["rudders"]["Yrdot"], rel=1e-5)


def test_the_pirajuba_page_is_what_its_script_prints(capsys: pytest.CaptureFixture[str]) -> None:
    """docs/pirajuba.md is generated (``python bench/pirajuba_table.py > docs/pirajuba.md``): a change of
    the model that moves its figures must regenerate it."""
    root = Path(__file__).resolve().parents[1]
    spec = importlib.util.spec_from_file_location("pirajuba_table", root / "bench" / "pirajuba_table.py")
    assert spec is not None and spec.loader is not None
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    script.main()
    assert capsys.readouterr().out == (root / "docs" / "pirajuba.md").read_text()
