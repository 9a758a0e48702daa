"""The tornado table: a linear toy against its analytic answer, the ranking, and a real sensitivity."""

from __future__ import annotations

import pytest

from auvsim_core import api


def test_a_linear_toy_gives_its_analytic_sensitivities_and_ranking() -> None:
    # y = c + Σ a_i x_i at x0: low/high at x_i0 (1 ∓ p) give Δ_i = 2 p a_i x_i0 and S_i = a_i x_i0 / y0
    a = {"x1": 3.0, "x2": -0.5, "x3": 1.25}
    x0 = {"x1": 2.0, "x2": 10.0, "x3": 3.0}
    c = 7.0
    p = 0.1

    def y(x: dict[str, float]) -> float:
        return c + sum(a[k] * x[k] for k in a)

    y0 = y(x0)
    low = {k: {"y": y(x0 | {k: x0[k] * (1 - p)})} for k in a}
    high = {k: {"y": y(x0 | {k: x0[k] * (1 + p)})} for k in a}
    table = api.tornado({"y": y0}, low, high, 100 * p, units={"y": "m"})
    (metric,) = table.metrics
    assert metric.base == y0 == 11.75 and metric.unit == "m"
    by_name = {bar.parameter: bar for bar in metric.bars}
    for k in a:
        assert by_name[k].delta == pytest.approx(2 * p * a[k] * x0[k], abs=1e-12)
        assert by_name[k].sensitivity == pytest.approx(a[k] * x0[k] / y0, abs=1e-12)
    # |Δ| = 2 p |a x0|: x1 1.2, x2 1.0, x3 0.75
    assert [bar.parameter for bar in metric.bars] == ["x1", "x2", "x3"]


def test_undefined_values_rank_last_and_a_zero_base_has_no_sensitivity() -> None:
    table = api.tornado(
        {"y": 0.0, "z": 2.0},
        {"a": {"y": 1.0, "z": None}, "b": {}},
        {"a": {"y": 3.0, "z": 4.0}, "b": {"y": 5.0, "z": 3.0}},
        step_percent=20,
    )
    y, z = table.metrics
    assert [(b.parameter, b.delta, b.sensitivity) for b in y.bars] == [("a", 2.0, None), ("b", None, None)]
    assert [(b.parameter, b.delta) for b in z.bars] == [("a", None), ("b", None)]
    assert "  a " in api.formatted(table, "txt") and table.plot_data()["y"]["parameters"] == ["a", "b"]
    with pytest.raises(api.DesignError, match="step_percent"):
        api.tornado({"y": 1.0}, {}, {}, step_percent=0)


def test_a_sensitivity_study_tabulates_its_runs() -> None:
    doc = {
        "scenario": {"design": "fig5-myring", "duration_s": 40.0, "initial_depth_m": 5.0,
                     "maneuver": {"type": "turning", "rudder_deg": 15.0, "hold_depth": True}},
        "parameters": ["design.fins.rudder.position_from_nose_m", "speed_m_s"],
        "step_percent": 5,
        "metrics": ["tactical_diameter_m", "advance_m"],
    }  # fmt: skip
    result = api.run_study(api.parse_study(doc, "sensitivity"), workers=1)
    table = result.tornado()
    assert [m.metric for m in table.metrics] == ["tactical_diameter_m", "advance_m"]
    base, lo, hi = (result.points[i].metrics["tactical_diameter_m"] for i in (0, 1, 2))
    bar = next(b for b in table.metrics[0].bars if b.parameter == "design.fins.rudder.position_from_nose_m")
    assert (bar.low, bar.high) == (lo, hi)
    assert bar.sensitivity == pytest.approx((hi - lo) / base / 0.1, rel=1e-12)
    # the fins aft: their yaw damping grows as x², the rudder's moment as x and the fins' weathercock
    # moment N_v as x; with the fins' lift on the hull (NACA 1307: ×1.8 at incidence, ×1.3 for a
    # deflection) the balance tips and the turn tightens as the rudder moves aft (> 0.3 before; −0.270
    # with the cross flow's c_d 1.1, −0.255 with Allen & Perkins' η c_d, −0.262 with the ring sources'
    # Xudot). A regression pin of this model, regenerated on purpose: the sign is the balance's, not a law.
    assert bar.delta is not None and bar.sensitivity == pytest.approx(-0.262, abs=0.005)
    rows = result.rows()
    position = "design.fins.rudder.position_from_nose_m"
    assert [r["parameter"] for r in rows] == ["base", position, position, "speed_m_s", "speed_m_s"]
    assert rows[1]["value"] == pytest.approx(1.45 * 0.95, rel=1e-15)
    with pytest.raises(  # refused before any run (issue 21, item 5)
        api.DesignError, match="metrics\\[0\\] = 'tactical_diameter': must be a metric of the turning"
    ):
        api.parse_study(doc | {"metrics": ["tactical_diameter"]}, "sensitivity")
