"""Prolate spheroid: Lamb's exact added mass against strip theory, which must approach it as L/D grows."""

from __future__ import annotations

import dataclasses
import math

import pytest
from conftest import load_design

from auvsim_core.design import Design, HydroOptions
from auvsim_core.hull.geometry import hull_geometry
from auvsim_core.hull.spheroid import ProlateSpheroid
from auvsim_core.hydro.added_mass import lamb_coefficients
from auvsim_core.hydro.derivatives import estimate_derivatives

RHO = 1026.0


def spheroid_design(
    length_to_diameter: float, method: str = "seed", added_mass: str = "strip", axial: str = "spheroid"
) -> Design:
    base = load_design("fig5-myring")
    diameter = 0.2
    return dataclasses.replace(
        base,
        hull=ProlateSpheroid(length_to_diameter * diameter, diameter),
        method=method,
        hydro=HydroOptions(added_mass=added_mass, axial_added_mass=axial),
        document={},
    )


# Lamb (1932), Hydrodynamics, §373, table of k1, k2, k′ for prolate spheroids of axis ratio a/b.
LAMB_TABLE = [
    (1.50, 0.305, 0.621, 0.094),
    (3.99, 0.082, 0.860, 0.608),
    (6.01, 0.045, 0.918, 0.764),
    (9.97, 0.021, 0.960, 0.883),
]


@pytest.mark.parametrize(("ratio", "k1", "k2", "kprime"), LAMB_TABLE)
def test_lamb_coefficients_match_lambs_table(ratio: float, k1: float, k2: float, kprime: float) -> None:
    got = lamb_coefficients(ratio)
    # Lamb tabulates three decimals
    assert got == pytest.approx((k1, k2, kprime), abs=1.5e-3)


def _exact_and_strip(ratio: float) -> tuple[float, float, float, float]:
    """(exact −Yvdot, strip −Yvdot, exact −Nrdot, strip −Nrdot) of the bare spheroid [kg, kg m²]."""
    design = spheroid_design(ratio)
    geometry = hull_geometry(design.hull)
    body = estimate_derivatives(design, geometry=geometry).components["body"]
    a, b = 0.5 * design.hull.length_m, 0.5 * design.hull.diameter_m
    volume = 4.0 / 3.0 * math.pi * a * b * b
    _, k2, kprime = lamb_coefficients(ratio)
    # Lamb: m22 = k2 ρ∇; m66 = k′ I_z of the displaced fluid, I_z = ρ∇ (a² + b²)/5
    return k2 * RHO * volume, -body["Yvdot"], kprime * RHO * volume * (a * a + b * b) / 5.0, -body["Nrdot"]


def test_strip_theory_approaches_lamb_as_the_spheroid_gets_slender() -> None:
    errors_y, errors_n = [], []
    for ratio in (4.0, 8.0, 16.0):
        exact_y, strip_y, exact_n, strip_n = _exact_and_strip(ratio)
        errors_y.append(abs(strip_y - exact_y) / exact_y)
        errors_n.append(abs(strip_n - exact_n) / exact_n)
    assert errors_y[0] > errors_y[1] > errors_y[2]
    assert errors_n[0] > errors_n[1] > errors_n[2]
    # strip theory ignores the end effects only: (1 − k2)/k2 = 16 % at L/D 4, 1.6 % at L/D 16 (Lamb's k2)
    assert errors_y[0] == pytest.approx(0.163, abs=0.01)
    assert errors_y[2] < 0.02
    assert errors_n[2] < 0.06


def test_strip_integral_of_a_spheroid_is_its_displaced_mass() -> None:
    # ∫ π ρ R² dx = ρ∇ exactly, and ∫ x² π ρ R² dx = ρ∇ a²/5 for a spheroid (a = L/2)
    design = spheroid_design(8.0)
    body = estimate_derivatives(design).components["body"]
    a, b = 0.5 * design.hull.length_m, 0.5 * design.hull.diameter_m
    mass = RHO * 4.0 / 3.0 * math.pi * a * b * b
    assert -body["Yvdot"] == pytest.approx(mass, rel=1e-4)
    assert -body["Nrdot"] == pytest.approx(mass * a * a / 5.0, rel=1e-4)
    # about the CB (its centre) the coupling vanishes by symmetry
    assert abs(body["Yrdot"]) < 1e-6 * mass * a


def test_axial_added_mass_of_a_spheroid_is_lambs_k1() -> None:
    design = spheroid_design(6.01, added_mass="strip")
    d = estimate_derivatives(design)
    # Lamb's table at a/b = 6.01: k1 = 0.045; seed uses −k1 ρ∇ of the hull's own volume
    assert -d.values["Xudot"] == pytest.approx(0.045 * RHO * d.geometry.volume_m3, rel=0.02)


@pytest.mark.parametrize("ratio", [2.0, 4.0, 7.0, 12.0])
@pytest.mark.parametrize("method", ["seed", "prestero"])
def test_end_corrected_added_mass_of_a_spheroid_is_lambs(ratio: float, method: str) -> None:
    # The default (hydro.added_mass = spheroid) corrects the strip integrals by the equivalent
    # spheroid's exact / strip ratio: for a spheroid it must give Lamb's (1932, §373) values.
    design = spheroid_design(ratio, method, added_mass="spheroid")
    body = estimate_derivatives(design).components["body"]
    a, b = 0.5 * design.hull.length_m, 0.5 * design.hull.diameter_m
    mass = RHO * 4.0 / 3.0 * math.pi * a * b * b
    k1, k2, kprime = lamb_coefficients(ratio)
    assert -body["Xudot"] == pytest.approx(k1 * mass, rel=1e-3)
    assert -body["Yvdot"] == pytest.approx(k2 * mass, rel=1e-3)
    assert -body["Zwdot"] == pytest.approx(k2 * mass, rel=1e-3)
    moment = kprime * mass * (a * a + b * b) / 5.0
    assert -body["Nrdot"] == pytest.approx(moment, rel=1e-3)
    assert -body["Mqdot"] == pytest.approx(moment, rel=1e-3)


@pytest.mark.parametrize("ratio", [2.0, 4.0, 7.0, 12.0])
def test_the_ring_sources_give_a_spheroid_lambs_axial_added_mass(ratio: float) -> None:
    # hydro.axial_added_mass = ring_sources (the default): the axisymmetric panel method on the
    # spheroid's meridian, against Lamb's (1932, §373) k1 ρ∇; the default mesh (20, 40 bands
    # extrapolated) is within 0.2 % of it at these ratios
    design = spheroid_design(ratio, added_mass="spheroid", axial="ring_sources")
    body = estimate_derivatives(design).components["body"]
    a, b = 0.5 * design.hull.length_m, 0.5 * design.hull.diameter_m
    mass = RHO * 4.0 / 3.0 * math.pi * a * b * b
    assert -body["Xudot"] == pytest.approx(lamb_coefficients(ratio)[0] * mass, rel=5e-3)
