"""The uncertainty study's core (issue 19): the model, its sampling and propagation, the summary.

Short scenarios and few samples: each property here holds for any run length (docs/uncertainty.md).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from auvsim_core import library
from auvsim_core.design import parse_design
from auvsim_core.errors import DesignError
from auvsim_core.hydro.derivatives import EstimationBasis, estimate_derivatives
from auvsim_core.hydro.factors import InputFactors
from auvsim_core.uncertainty import (
    interval,
    leave_one_out,
    lhs_samples,
    parse_uncertainty_study,
    rbd_fast_indices,
    run_uncertainty,
    sobol_indices,
)
from auvsim_core.uncertainty.model import Z95
from auvsim_core.uncertainty.sampling import sobol_samples

STRAIGHT = {"maneuver": {"type": "straight"}, "duration_s": 0.5}
TURN = {
    "maneuver": {"type": "turning", "rudder_deg": 15, "start_s": 1.0, "hold_depth": True},
    "duration_s": 30.0,
}


def fig5() -> dict:
    return library.load("designs", "fig5-myring")


def nominal() -> dict[str, float]:
    return estimate_derivatives(parse_design(fig5())).values


def run(doc: dict) -> dict:
    return run_uncertainty(parse_uncertainty_study(doc), workers=1)


def test_nominal_factors_give_the_estimate_bit_for_bit() -> None:
    design = parse_design(fig5())
    plain, nominal_factors = (
        estimate_derivatives(design),
        estimate_derivatives(design, factors=InputFactors()),
    )
    assert plain.values == nominal_factors.values
    assert np.array_equal(plain.cross_flow_stations, nominal_factors.cross_flow_stations)
    assert plain.fins == nominal_factors.fins
    doubled = estimate_derivatives(design, factors=InputFactors(hull_lift=2.0))
    body = plain.components["body"]
    # the hull's lift doubles: Yuv's total moves by the hull's lift part (its whole body part here)
    assert doubled.values["Yuv"] - plain.values["Yuv"] == pytest.approx(body["Yuv"], rel=1e-9)
    assert doubled.values["Yuudr"] == plain.values["Yuudr"]  # the fins' control term does not move


@pytest.mark.parametrize(
    ("name", "hydro"),
    [
        ("fig5-myring", {}),
        ("remus100", {}),
        ("suboff-auv", {"added_mass": "strip", "body_lift": "hoerner", "cross_flow_drag": "constant"}),
        ("pirajuba", {"linear_damping": "eq25", "fin_interference": "fin", "fin_coupling": "added_mass"}),
    ],
)
def test_one_basis_gives_the_direct_estimate_for_random_factors(name: str, hydro: dict) -> None:
    # An uncertainty study makes a design's basis once and estimates every sample from it: each
    # estimate must be the direct one, exactly, and the basis must come out of them unchanged
    doc = library.load("designs", name)
    design = parse_design({**doc, "hydro": {**doc.get("hydro", {}), **hydro}})
    basis = EstimationBasis.of(design)
    before = repr(basis)
    rng = np.random.default_rng(19)
    for _ in range(5):
        factors = InputFactors(*np.exp(rng.normal(0.0, 0.5, len(InputFactors.names()))))
        direct = estimate_derivatives(design, factors=factors)
        fast = estimate_derivatives(design, factors=factors, basis=basis)
        assert fast.to_dict() == direct.to_dict()
        assert np.array_equal(fast.cross_flow_stations, direct.cross_flow_stations)
    assert repr(basis) == before
    # the basis holds no override: the design with one, estimated from it, is the direct estimate
    given = dataclasses.replace(design, derivatives_override={"Yuv": -50.0, "Xuu": -3.0})
    direct = estimate_derivatives(given, factors=factors)
    assert estimate_derivatives(given, factors=factors, basis=basis).to_dict() == direct.to_dict()
    assert direct.values["Yuv"] == -50.0


def test_linear_toy_model_intervals_within_their_monte_carlo_error() -> None:
    # y = 2 + 3 z on standard normal LHS rows: median 2, p05/p95 = 2 ∓ 3·Φ⁻¹(0.95) (closed form)
    samples = lhs_samples(400, 2, seed=7)
    got = interval([2.0 + 3.0 * s.z[0] for s in samples], [s.block for s in samples])
    assert got["mc_error"] > 0
    for key, exact in (("median", 2.0), ("p05", 2.0 - 3.0 * Z95), ("p95", 2.0 + 3.0 * Z95)):
        assert abs(got[key] - exact) <= 3.0 * got["mc_error"], key


def test_overridden_xuu_with_sigma_gives_the_normal_thrust_interval() -> None:
    # the trim thrust is −Xuu u² at u = 1 m/s (propeller trim): linear in the overridden Xuu, so
    # with Xuu ~ N(x0, (0.05 x0)²) the thrust is normal with σ = 0.05 T0 (closed form)
    xuu = nominal()["Xuu"]
    design = fig5() | {"derivatives_override": {"Xuu": xuu}}
    result = run(
        {
            "design": design,
            "scenario": {**STRAIGHT, "design": "fig5-myring"},
            "samples": 64,
            "seed": 3,
            "uncertainty": {
                "families": {"hull_lift": {"sigma": 0.0}},
                "derivatives": {"Xuu": {"sigma": 0.05}},
            },
            "indices": "none",
        }
    )
    thrust = result["metrics"]["trim_thrust_n"]
    t0 = -xuu
    for key, exact in (("median", t0), ("p05", t0 * (1 - 0.05 * Z95)), ("p95", t0 * (1 + 0.05 * Z95))):
        assert abs(thrust[key] - exact) <= 3.0 * thrust["mc_error"] + 1e-12 * t0, key
    table = {row["name"]: row for row in result["uncertainty_model"]}
    assert table["Xuu"]["distribution"] == "normal" and table["Xuu"]["spread"] == pytest.approx(
        0.05 * abs(xuu)
    )


def test_same_seed_same_result_other_seed_other_result() -> None:
    doc = {
        "design": "fig5-myring",
        "scenario": {**TURN, "design": "fig5-myring"},
        "samples": 8,
        "indices": "none",
    }
    a, b, c = run(doc | {"seed": 11}), run(doc | {"seed": 11}), run(doc | {"seed": 12})
    assert a["metrics"] == b["metrics"]
    assert a["metrics"]["tactical_diameter_L"] != c["metrics"]["tactical_diameter_L"]


def test_exact_override_narrows_the_metric_it_determines_to_zero() -> None:
    # the straight run's sway–yaw root depends on these terms and the mass alone (stability/linear.py)
    names = ("Yv", "Yuv", "Yur", "Nuv", "Nr", "Nur", "Yvdot", "Yrdot", "Nrdot")
    v = nominal()
    doc = {"scenario": {**STRAIGHT, "design": "fig5-myring"}, "samples": 16, "indices": "none"}
    free = run(doc | {"design": "fig5-myring"})["metrics"]["horizontal_slowest_root_re_per_s"]
    fixed_result = run(doc | {"design": fig5() | {"derivatives_override": {n: v[n] for n in names}}})
    fixed = fixed_result["metrics"]["horizontal_slowest_root_re_per_s"]
    assert free["p95"] - free["p05"] > 1e-3 * abs(free["median"])
    assert fixed["p95"] == fixed["p05"] == fixed["median"]
    exact = {r["name"] for r in fixed_result["uncertainty_model"] if r["family"] == "derivatives_override"}
    assert exact >= set(names)
    assert all(
        r["distribution"] == "exact"
        for r in fixed_result["uncertainty_model"]
        if r["family"] == "derivatives_override"
    )


def test_comparison_resolved_and_not_resolved() -> None:
    def rudder(factor: float, position_m: float) -> dict:
        doc = fig5()
        doc["name"] = f"fig5 rudder x{factor:g}"
        doc["fins"]["rudder"] |= {
            "area_m2": doc["fins"]["rudder"]["area_m2"] * factor,
            "position_from_nose_m": position_m,
        }
        return doc

    result = run(
        {
            "designs": ["fig5-myring", rudder(1.5, 1.45), rudder(2.0, 1.35)],
            "scenario": {**TURN, "design": "fig5-myring"},
            "samples": 12,
            "indices": "none",
        }
    )
    half, double = (d["metrics"]["tactical_diameter_L"] for d in result["differences"])
    # 50 % more rudder: more control and more yaw damping; the difference changes sign across the
    # samples of the same inputs (this seed: -0.08 … +0.20 L), so it is not resolved
    assert half["p05"] < 0 < half["p95"] and not half["resolved"]
    # twice the rudder, further forward: tighter on the samples' 5–95 % (-0.32 … -0.12 L): resolved
    assert double["p95"] < 0 and double["resolved"]
    assert result["designs"][1]["label"] == "fig5 rudder x1.5"


def test_sobol_indices_of_an_additive_function_match_the_analytic_values() -> None:
    # y = Σ a_k z_k, z standard normal: V_k = a_k², a group's first-order = total = Σ_group a_k² / Σ a²
    a = np.array([1.0, 2.0, 3.0])
    groups = ["g1", "g1", "g2"]
    rows = sobol_samples(1024, groups, seed=5, first_index=0)
    y = np.array([float(np.dot(a, r.z)) for r in rows])
    got = {d["name"]: d for d in sobol_indices(y, groups, ["g1", "g2"])}
    total = float(np.sum(a * a))
    for name, exact in (("g1", 5.0 / total), ("g2", 9.0 / total)):
        assert got[name]["first_order"] == pytest.approx(exact, abs=0.05), name
        assert got[name]["total"] == pytest.approx(exact, abs=0.05), name


def test_leave_one_out_coverage_is_computed() -> None:
    loo = leave_one_out()
    # hull lift: σ fitted on Pirajuba's Y_uv (ln 0.71) holds 2 of SUBOFF's 4 rows (Nv' 0.75, Nr'
    # 1.65; not Yv' 2.75 nor Yr' 3.04); SUBOFF's σ holds Pirajuba's; the added mass 5 of 6 lateral
    # rows (SUBOFF's Mqdot 1.038 falls out) and 2 of 3 axial (the ring sources / BEM: SUBOFF's 1.0052
    # falls out of exp(±1.645 σ) fitted on 1.0031 and 1.0019); one-vehicle families are not checked
    hull = {c["vehicle"]: c for c in loo["families"]["hull_lift"]["checks"]}
    assert hull["SUBOFF AFF-1"]["sigma"] == pytest.approx(abs(math.log(0.71)))
    assert (hull["SUBOFF AFF-1"]["held"], hull["SUBOFF AFF-1"]["rows"]) == (2, 4)
    assert (hull["Pirajuba"]["held"], hull["Pirajuba"]["rows"]) == (1, 1)
    assert "one vehicle" in loo["families"]["fins"]["not_checked"]
    axial = {c["vehicle"]: c["held"] for c in loo["families"]["added_mass_axial"]["checks"]}
    assert axial == {"fig5-myring": 1, "suboff-auv": 0, "remus100": 1}
    assert (loo["held"], loo["rows"]) == (10, 14)
    assert loo["coverage"] == pytest.approx(10 / 14)


@pytest.mark.parametrize(
    ("uncertainty", "field", "says"),
    [
        ({"families": {"hull_lift": {"sigma": -0.1}}}, "uncertainty.families.hull_lift.sigma", "≥ 0"),
        ({"derivatives": {"Xuu": {"sigma": 0.05}}}, "uncertainty.derivatives.Xuu", "overrides"),
        ({"families": {"nonsense": {"sigma": 0.1}}}, "uncertainty.families.nonsense", "one of"),
    ],
)
def test_bad_uncertainty_names_the_field(uncertainty: dict, field: str, says: str) -> None:
    doc = {"design": "fig5-myring", "scenario": "turning", "samples": 8, "uncertainty": uncertainty}
    with pytest.raises(DesignError) as err:
        parse_uncertainty_study(doc)
    assert err.value.field == field and says in str(err.value)


def test_correlation_not_positive_semi_definite_is_refused() -> None:
    v = nominal()
    design = fig5() | {"derivatives_override": {"Yuv": v["Yuv"], "Nuv": v["Nuv"]}}
    spec = {"names": ["Yuv", "Nuv"], "standard_errors": [1.0, 1.0], "correlation": [[1.0, 1.5], [1.5, 1.0]]}
    doc = {"design": design, "scenario": "turning", "samples": 8, "uncertainty": {"derivatives": [spec]}}
    with pytest.raises(DesignError) as err:
        parse_uncertainty_study(doc)
    assert err.value.field == "uncertainty.derivatives[0].correlation"
    assert "positive semi-definite (its smallest eigenvalue is -0.5)" in str(err.value)
    spec["standard_errors"] = [1.0, -1.0]
    with pytest.raises(DesignError, match=r"standard_errors\[1\] = -1.0: must be ≥ 0"):
        parse_uncertainty_study(doc)


def test_rbd_fast_indices_of_an_additive_function_on_lhs_samples() -> None:
    # y = z0 + 0.5 z1 on LHS rows: S1 = 1 / 1.25 and 0.25 / 1.25; the third input does nothing
    rows = lhs_samples(500, 3, seed=2)
    z = np.array([r.z for r in rows])
    got = {
        d["name"]: d
        for d in rbd_fast_indices(z, z[:, 0] + 0.5 * z[:, 1], ["a", "b", "c"], ["a", "b", "c"], 1)
    }
    assert got["a"]["first_order"] == pytest.approx(0.8, abs=0.05)
    assert got["b"]["first_order"] == pytest.approx(0.2, abs=0.05)
    assert got["c"]["first_order"] == pytest.approx(0.0, abs=0.03)
    assert got["a"]["total"] is None  # RBD-FAST has no total index


def test_fan_collapses_onto_the_run_when_every_input_is_exact() -> None:
    # every σ 0: each sample is the estimate itself, so every band is the one run's trajectory
    from auvsim_core import api
    from auvsim_core.uncertainty.model import FAMILIES

    exact = {"families": {family: {"sigma": 0.0} for family in FAMILIES}}
    scenario = {**TURN, "design": "fig5-myring"}
    result = run(
        {"design": "fig5-myring", "scenario": scenario, "samples": 8, "indices": "none", "uncertainty": exact}
    )
    fan = result["fan"]
    assert fan["runs"] == 8 and len(fan["t_s"]) == 101 and fan["t_s"][-1] == pytest.approx(30.0)
    single = api.simulate(api.parse_scenario(scenario)).trajectory
    rows = np.linspace(0, len(single) - 1, 101).round().astype(int)
    for name in ("x_m", "y_m", "z_m", "r_deg_s"):
        assert fan[name]["p05"] == fan[name]["p95"] == fan[name]["p50"], name
        assert fan[name]["p50"] == pytest.approx(single[name][rows], abs=1e-4), name
    free = run({"design": "fig5-myring", "scenario": scenario, "samples": 8, "indices": "none"})["fan"]
    assert all(
        lo <= mid <= hi
        for lo, mid, hi in zip(free["y_m"]["p05"], free["y_m"]["p50"], free["y_m"]["p95"], strict=True)
    )
    assert free["y_m"]["p95"][-1] - free["y_m"]["p05"][-1] > 1.0  # the turn's spread, metres across


def test_a_design_input_with_sigma_alone_spreads_the_turn() -> None:
    from auvsim_core.uncertainty.model import FAMILIES

    exact = {family: {"sigma": 0.0} for family in FAMILIES}
    doc = {
        "design": "fig5-myring",
        "scenario": {**TURN, "design": "fig5-myring"},
        "samples": 8,
        "indices": "none",
    }
    fixed = run(doc | {"uncertainty": {"families": exact}})["metrics"]["advance_m"]
    where = "fins.rudder.position_from_nose_m"  # 1.45 m ± 2 %: the rudders' lever arm
    drawn = run(doc | {"uncertainty": {"families": exact, "inputs": {where: {"sigma": 0.02}}}})
    advance = drawn["metrics"]["advance_m"]
    assert fixed["p05"] == fixed["p95"]  # every input exact: one run, eight times
    assert advance["p95"] - advance["p05"] > 0.01 * fixed["median"]  # the lever arm moves the advance
    row = next(r for r in drawn["uncertainty_model"] if r["family"] == "design_inputs")
    assert (row["name"], row["distribution"], row["spread"]) == (where, "normal", 0.02)
    with pytest.raises(DesignError, match=r"uncertainty\.inputs\.fins\.rudder\.nonsense"):
        parse_uncertainty_study(doc | {"uncertainty": {"inputs": {"fins.rudder.nonsense": {"sigma": 0.1}}}})
