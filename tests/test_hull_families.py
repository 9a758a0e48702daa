"""Hull families: ends, maximum radius, smooth joins, and integrals against independent quadrature."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

from auvsim_core.hull import (
    DrdcHull,
    Hull,
    MyringHull,
    OffsetsHull,
    Series58Hull,
    SuboffHull,
    hull_from_document,
    hull_geometry,
)
from auvsim_core.hull.series58 import series58_coefficients, series58_square_radius

HULLS: dict[str, Hull] = {
    "myring": MyringHull(1.6, 0.19, nose_length_m=0.2, tail_length_m=0.5, n=2.0, tail_half_angle_deg=20.0),
    "myring-blunt": MyringHull(
        1.33,
        0.191,
        nose_length_m=0.191,
        tail_length_m=0.541,
        n=2.0,
        tail_half_angle_deg=25.0,
        nose_offset_m=0.0165,
        tail_offset_m=0.0368,
    ),
    "suboff": SuboffHull(4.356, 0.508),
    "drdc": DrdcHull(1.6, 0.19),
    "series58": Series58Hull(1.6, 0.19, m=0.4, r0=0.5, r1=0.1, cp=0.65),
    "offsets": OffsetsHull(
        1.5, 0.2, x_m=(0.0, 0.05, 0.2, 1.2, 1.4, 1.5), r_m=(0.0, 0.06, 0.1, 0.1, 0.05, 0.0)
    ),
}


def _slope(hull: Hull, x: float, h: float) -> float:
    return float((hull.radius(x + h) - hull.radius(x - h)) / (2.0 * h))


@pytest.mark.parametrize("name", HULLS)
def test_ends_and_maximum_radius(name: str) -> None:
    hull = HULLS[name]
    x = np.linspace(0.0, hull.length_m, 20001)
    r = hull.radius(x)
    # the maximum radius is D/2 (to 1e-9 of D) and never exceeded
    assert np.max(r) == pytest.approx(hull.diameter_m / 2, abs=1e-9 * hull.diameter_m)
    assert np.all(r >= 0.0)
    # outside [0, L] there is no hull
    assert float(hull.radius(-1e-6)) == 0.0 and float(hull.radius(hull.length_m + 1e-6)) == 0.0
    if name == "myring-blunt":
        # offsets cut the virtual tips: blunt ends with r > 0 (the REMUS-like hull)
        assert float(hull.radius(0.0)) > 0.02 * hull.diameter_m
        assert float(hull.radius(hull.length_m)) > 0.02 * hull.diameter_m
    elif name == "suboff":
        assert float(hull.radius(0.0)) == pytest.approx(0.0, abs=1e-9)
        assert float(hull.radius(hull.length_m)) == pytest.approx(0.0, abs=1e-6)
    else:
        assert float(hull.radius(0.0)) == pytest.approx(0.0, abs=1e-12)
        assert float(hull.radius(hull.length_m)) == pytest.approx(0.0, abs=1e-6 * hull.diameter_m)


@pytest.mark.parametrize("name", ["myring", "myring-blunt", "suboff", "drdc"])
def test_radius_and_slope_continuous_at_joins(name: str) -> None:
    hull = HULLS[name]
    joins = hull.joins_m()
    assert joins, "each piecewise family reports its joins"
    eps = 1e-9 * hull.length_m
    h = 1e-5 * hull.length_m
    for xj in joins[:2]:  # nose/mid-body and mid-body/tail joins
        left, right = float(hull.radius(xj - eps)), float(hull.radius(xj + eps))
        assert left == pytest.approx(right, abs=1e-6 * hull.diameter_m)
        s_left = float((hull.radius(xj - eps) - hull.radius(xj - eps - h)) / h)
        s_right = float((hull.radius(xj + eps + h) - hull.radius(xj + eps)) / h)
        assert s_left == pytest.approx(s_right, abs=2e-3)


def test_suboff_afterbody_meets_cap_continuously() -> None:
    hull = HULLS["suboff"]
    x_cap = hull.joins_m()[2]
    eps = 1e-9
    assert float(hull.radius(x_cap - eps)) == pytest.approx(float(hull.radius(x_cap + eps)), abs=1e-5)


@pytest.mark.parametrize("name", HULLS)
def test_volume_area_cb_against_quadrature(name: str) -> None:
    """Frustum sums of hull_geometry vs scipy.integrate.quad of π r², x π r² and 2π r √(1 + r'²)."""
    hull = HULLS[name]
    g = hull_geometry(hull)
    length = hull.length_m
    points = [p for p in hull.joins_m() if 0 < p < length]
    r = lambda x: float(hull.radius(x))  # noqa: E731
    vol, _ = integrate.quad(lambda x: math.pi * r(x) ** 2, 0, length, points=points or None, limit=400)
    mom, _ = integrate.quad(lambda x: x * math.pi * r(x) ** 2, 0, length, points=points or None, limit=400)
    h = 1e-7 * length

    def ds(x: float) -> float:
        lo, hi = max(x - h, 0.0), min(x + h, length)
        slope = (r(hi) - r(lo)) / (hi - lo)
        return 2 * math.pi * r(x) * math.sqrt(1 + slope * slope)

    area, _ = integrate.quad(ds, 0, length, points=points or None, limit=800)
    assert g.volume_m3 == pytest.approx(vol, rel=1e-5)
    assert g.cb_from_nose_m == pytest.approx(mom / vol, rel=1e-5)
    assert g.wetted_area_m2 == pytest.approx(area, rel=2e-3)


def test_myring_volume_closed_form() -> None:
    """n = 2 nose is half an ellipsoid, (2/3)π a R²; the cubic tail integrates exactly."""
    hull = HULLS["myring"]
    a, c, d = hull.nose_length_m, hull.tail_length_m, hull.diameter_m
    big_r = d / 2
    tan_t = math.tan(math.radians(hull.tail_half_angle_deg))
    tail = np.polynomial.Polynomial([big_r, 0.0, -(1.5 * d / c**2 - tan_t / c), d / c**3 - tan_t / c**2])
    tail_volume = math.pi * float((tail**2).integ()(c))
    expected = 2 / 3 * math.pi * a * big_r**2 + math.pi * big_r**2 * hull.midbody_length_m + tail_volume
    assert hull_geometry(hull).volume_m3 == pytest.approx(expected, rel=1e-6)


def test_myring_tail_ends_at_its_half_angle() -> None:
    hull = HULLS["myring"]
    h = 1e-6
    slope = float((hull.radius(hull.length_m) - hull.radius(hull.length_m - h)) / h)
    assert slope == pytest.approx(-math.tan(math.radians(20.0)), rel=1e-4)


def test_suboff_wetted_area_published() -> None:
    # Groves, Huang & Chang (1989): bare hull wetted area 5.988 m² at model scale (L 4.356 m, D 0.508 m)
    assert hull_geometry(HULLS["suboff"]).wetted_area_m2 == pytest.approx(5.988, rel=0.005)


def test_suboff_scales_with_length_and_diameter() -> None:
    g0 = hull_geometry(SuboffHull(4.356, 0.508))
    g1 = hull_geometry(SuboffHull(2 * 4.356, 3 * 0.508))
    assert g1.volume_m3 == pytest.approx(2 * 9 * g0.volume_m3, rel=1e-9)
    assert g1.cb_from_nose_m == pytest.approx(2 * g0.cb_from_nose_m, rel=1e-9)


def test_series58_conditions_and_prismatic_coefficient() -> None:
    m, r0, r1, cp = 0.4, 0.5, 0.1, 0.65
    a = series58_coefficients(m, r0, r1, cp)
    poly = np.polynomial.Polynomial(np.concatenate(([0.0], a)))
    # Gertler (1950): a1 = 2 r0, f(1) = 0, f(m) = 1/4, f'(m) = 0, f'(1) = −2 r1, ∫ f = Cp/4
    assert a[0] == pytest.approx(2 * r0)
    assert poly(1.0) == pytest.approx(0.0, abs=1e-12)
    assert poly(m) == pytest.approx(0.25, abs=1e-12)
    assert poly.deriv()(m) == pytest.approx(0.0, abs=1e-12)
    assert poly.deriv()(1.0) == pytest.approx(-2 * r1, abs=1e-12)
    assert float(poly.integ()(1.0)) == pytest.approx(cp / 4, abs=1e-12)
    assert float(series58_square_radius(a, np.array(m))) == pytest.approx(0.25)
    # the geometry's prismatic coefficient is the Cp the polynomial was solved for
    assert hull_geometry(HULLS["series58"]).prismatic_coefficient == pytest.approx(cp, rel=1e-5)


def test_offsets_interpolation_does_not_overshoot() -> None:
    hull = HULLS["offsets"]
    xs, rs = np.array(hull.x_m), np.array(hull.r_m)
    for i in range(len(xs) - 1):
        x = np.linspace(xs[i], xs[i + 1], 101)
        r = hull.radius(x)
        assert r.min() >= min(rs[i], rs[i + 1]) - 1e-12
        assert r.max() <= max(rs[i], rs[i + 1]) + 1e-12


def test_geometry_coefficients_are_consistent() -> None:
    g = hull_geometry(HULLS["drdc"])
    assert g.frontal_area_m2 == pytest.approx(math.pi * 0.19**2 / 4)
    assert g.prismatic_coefficient == pytest.approx(g.volume_m3 / (g.frontal_area_m2 * 1.6))
    assert g.block_coefficient == pytest.approx(g.prismatic_coefficient * math.pi / 4)
    assert g.length_to_diameter == pytest.approx(1.6 / 0.19)
    # DRDC: nose 2D and tail 3D, so the CB lies between 0.4 L and 0.5 L
    assert 0.4 * 1.6 < g.cb_from_nose_m < 0.5 * 1.6


def test_the_drdc_nose_is_held_at_its_peak_and_meets_the_cylinder_smoothly() -> None:
    from scipy.optimize import brentq

    from auvsim_core.hull import drdc

    # the published nose (paper Table 4) peaks at x/D = 1.749 (the module's note); brentq as a check
    assert pytest.approx(brentq(drdc._nose_slope, 1.0, 2.0), abs=1e-12) == drdc.NOSE_PEAK
    assert pytest.approx(1.749, abs=5e-4) == drdc.NOSE_PEAK
    hull, d = HULLS["drdc"], 0.19
    x = np.array([drdc.NOSE_PEAK * d, 1.9 * d, 2.0 * d, 2.1 * d])
    assert hull.radius(x) == pytest.approx([d / 2] * 4, abs=1e-12)  # flat from the peak into the cylinder


def test_hull_document_defaults_match_the_catalog() -> None:
    hull = hull_from_document({"family": "myring", "length_m": 1.6, "diameter_m": 0.19})
    assert isinstance(hull, MyringHull)
    assert (hull.nose_length_m, hull.tail_length_m, hull.n, hull.tail_half_angle_deg) == (0.2, 0.5, 2.0, 25.0)
