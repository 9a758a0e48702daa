"""The axial added mass by ring sources (hydro/ring_sources.py) against analytic and 3-D panel values.

References: Lamb (1932, §373), k1 of a prolate spheroid (``added_mass.lamb_coefficients``);
tests/data/bem_reference.json, our capytaine BEM of the shipped hulls (160 × 128 panels, converged
to 0.3 %; docs/bem.md).
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.special import ellipe, ellipk

from auvsim_core import library
from auvsim_core.design import parse_design
from auvsim_core.hydro.added_mass import lamb_coefficients
from auvsim_core.hydro.ring_sources import axial_added_mass, elliptic_ke, panel_added_mass, ring_influence

REFERENCE = json.loads((Path(__file__).parent / "data" / "bem_reference.json").read_text())["hulls"]
RHO = 1026.0


def test_the_agm_gives_the_complete_elliptic_integrals() -> None:
    # scipy's K(m), E(m) (Cephes), up to m near 1 where a band's own ring is log-singular
    m = np.array([0.0, 1e-6, 0.3, 0.9, 1.0 - 1e-6, 1.0 - 1e-12])
    k, e = elliptic_ke(m)
    np.testing.assert_allclose(k, ellipk(m), rtol=1e-13)
    np.testing.assert_allclose(e, ellipe(m), rtol=1e-13)


def test_the_ring_integrals_are_the_azimuthal_quadrature() -> None:
    # (1/4π) ∫ (P − Q)/|P − Q|³ a dθ and −(1/4π) ∫ a dθ/|P − Q| by the trapezoidal rule, exact to
    # rounding for a smooth periodic integrand, at a few points off the ring
    for x, r, xs, a in ((0.3, 0.7, -0.2, 0.5), (0.0, 0.1, 0.05, 0.4), (1.2, 0.02, 1.0, 0.03)):
        theta = np.linspace(0.0, 2.0 * math.pi, 20_001)[:-1]
        qy, qz = a * np.cos(theta), a * np.sin(theta)
        d = np.sqrt((x - xs) ** 2 + (r - qy) ** 2 + qz**2)
        ux = np.mean((x - xs) / d**3) * a / 2.0
        ur = np.mean((r - qy) / d**3) * a / 2.0
        phi = -np.mean(1.0 / d) * a / 2.0
        got = ring_influence(np.array(x), np.array(r), np.array(xs), np.array(a))
        assert float(got[0]) == pytest.approx(ux, rel=1e-9)
        assert float(got[1]) == pytest.approx(ur, rel=1e-9)
        assert float(got[2]) == pytest.approx(phi, rel=1e-9)


def _spheroid(length_to_diameter: float, n: int) -> float:
    theta = np.linspace(0.0, math.pi, n + 1)
    diameter = 1.0 / length_to_diameter
    return panel_added_mass(0.5 * (1.0 - np.cos(theta)), 0.5 * diameter * np.sin(theta), RHO)


@pytest.mark.parametrize("length_to_diameter", [1.0, 4.0, 8.0])
def test_a_spheroid_gets_lambs_axial_added_mass(length_to_diameter: float) -> None:
    # Lamb's k1 ρ∇ of the spheroid of length 1 m; the bands' error is first order (it halves when
    # they double) and Richardson's 2 m(2n) − m(n) removes it
    exact = lamb_coefficients(length_to_diameter)[0] * RHO * math.pi / 6.0 / length_to_diameter**2
    coarse, fine = _spheroid(length_to_diameter, 80), _spheroid(length_to_diameter, 160)
    assert (coarse - exact) / (fine - exact) == pytest.approx(2.0, abs=0.15)
    assert 2.0 * fine - coarse == pytest.approx(exact, rel=2e-3)


@pytest.mark.parametrize("name", sorted(REFERENCE))
def test_the_shipped_hulls_get_the_3d_panel_methods_axial_added_mass(name: str) -> None:
    entry = REFERENCE[name]
    design = parse_design(library.load("designs", entry["design"]))
    hull = design.hull
    if entry.get("hull_length_m") is not None:
        hull = dataclasses.replace(hull, length_m=entry["hull_length_m"])
    extrapolated, _, _ = axial_added_mass(hull, design.fluid.density_kg_m3)
    # BEM's own convergence is 0.3 % (docs/bem.md); the default mesh (20, 40 bands) is within 0.6 %
    # of it on these six hulls, the equivalent spheroid 11–23 % under it
    assert extrapolated == pytest.approx(-entry["bem"]["Xudot"], rel=0.01)


def test_a_join_that_meets_a_station_to_rounding_adds_no_band() -> None:
    # hull.joins_m() beside a cosine station 4e-16 m away (a drdc hull at L 6 m, D 1.2 m) made a band
    # with no direction: its normal was 0/0 and m11 NaN
    theta = np.linspace(0.0, math.pi, 41)
    x, r = 0.5 * (1.0 - np.cos(theta)), 0.0625 * np.sin(theta)
    x_dup, r_dup = np.insert(x, 20, x[20] + 4e-16), np.insert(r, 20, r[20])
    assert panel_added_mass(x_dup, r_dup, RHO) == pytest.approx(panel_added_mass(x, r, RHO), rel=1e-12)
