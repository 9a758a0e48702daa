"""Evaluating points: a sweep in this process and on a pool, failed points, cancel, the results' forms."""

from __future__ import annotations

import csv
import io
import json
from typing import Any

import numpy as np
import pytest

from auvsim_core import api
from auvsim_core.explore.evaluate import PROPERTY_UNITS


def scenario(**extra: Any) -> dict[str, Any]:
    return {
        "design": "fig5-myring",
        "duration_s": 90.0,  # a 5 deg turn passes 180 deg of heading in about 62 s (40 s before issue 17)
        "initial_depth_m": 5.0,
        "maneuver": {"type": "turning", "rudder_deg": 15.0, "hold_depth": True},
    } | extra


GRID = [
    {"path": "design.fins.rudder.area_m2", "values": [0.006, 0.0084, 0.012]},
    {"path": "maneuver.rudder_deg", "start": 5, "stop": 15, "num": 3},
]


def grid(**extra: Any) -> api.Study:
    return api.parse_study({"scenario": scenario(), "axes": GRID, **extra}, "sweep")


def test_a_3x3_grid_in_process_gives_9_csv_rows_with_the_columns() -> None:
    result = api.run_study(grid(), workers=1)
    assert result.workers == 1 and result.n_failed == 0 and not result.cancelled
    rows = list(csv.DictReader(io.StringIO(api.formatted(result, "csv"))))
    assert len(rows) == 9
    columns = list(rows[0])
    assert columns[:3] == ["index", "design.fins.rudder.area_m2", "maneuver.rudder_deg"]
    assert columns[-2:] == ["status", "error"]
    for name in (
        "tactical_diameter_m",
        "advance_m",
        "transfer_m",
        "steady_turning_diameter_m",
        *PROPERTY_UNITS,
    ):
        assert name in columns
    assert [float(r["maneuver.rudder_deg"]) for r in rows[:3]] == [5.0, 10.0, 15.0]
    assert {r["status"] for r in rows} == {"ok"}
    # the fin area column follows the axis: 2 rudders and 2 stern planes (0.007 m² each)
    assert float(rows[8]["fin_area_m2"]) == pytest.approx(2 * 0.012 + 2 * 0.007, rel=1e-12)
    # a larger rudder angle turns tighter, whatever the area (physics, not a tolerance)
    for a in range(3):
        diameters = [float(rows[3 * a + k]["tactical_diameter_m"]) for k in range(3)]
        assert diameters[0] > diameters[1] > diameters[2]


@pytest.mark.parametrize("keep", [False, True], ids=["columns-read-by-the-metrics", "trajectory-kept"])
def test_a_sweep_point_equals_a_single_simulate_of_its_scenario(keep: bool) -> None:
    # a point whose run is not kept has its metrics read only their columns from the kernel's rows
    # (the trajectory never built); a kept one builds the whole table: both are a single job's
    study = grid(keep_trajectories=keep)
    point = study.points()[4]
    (result,) = api.evaluate_points(study, [point])
    by_hand = scenario()
    by_hand["design"] = api.library.load("designs", "fig5-myring")
    by_hand["design"]["fins"]["rudder"]["area_m2"] = 0.0084
    by_hand["maneuver"]["rudder_deg"] = 10.0
    single = api.simulate(api.parse_scenario(by_hand))
    # exact (stronger than 1e-12): the same model, the same kernel, the same rows, the same formulas
    assert result.metrics == dict(single.metrics)
    if keep:
        kept = api.load_trajectory(result.trajectory or b"")
        assert kept.columns == single.trajectory.columns
        np.testing.assert_array_equal(kept.data, single.trajectory.data)
    else:
        assert result.trajectory is None


def test_failed_points_are_recorded_without_failing_the_study() -> None:
    doc = {
        "scenario": scenario(),
        "axes": [{"path": "design.fins.rudder.position_from_nose_m", "values": [1.45, 1.59]}],
    }
    result = api.run_study(api.parse_study(doc, "sweep"), workers=1)
    ok, bad = result.points
    assert ok.ok and bad.status == "failed"
    assert bad.error is not None and bad.error.startswith(
        "design.fins.rudder.position_from_nose_m = 1.59: must be within"
    )
    assert bad.metrics == {} and bad.properties == {}
    # a vehicle much lighter than its buoyancy broaches: a failed point with the time it surfaced
    light = {
        "scenario": scenario(initial_depth_m=1.0),
        "axes": [{"path": "design.mass.mass_kg", "values": [30.0, 37.0]}],
    }
    broached, fine = api.run_study(api.parse_study(light, "sweep"), workers=1).points
    assert (
        broached.status == "failed" and broached.error is not None and broached.error.startswith("surfaced")
    )
    assert broached.properties["net_buoyancy_n"] == pytest.approx(362.328 - 30.0 * 9.81, abs=1e-3)
    assert fine.ok
    rows = api.run_study(api.parse_study(light, "sweep"), workers=1).rows()
    assert rows[0]["status"] == "failed" and rows[0]["tactical_diameter_m"] is None


def test_cancel_between_points_returns_those_finished() -> None:
    study = grid()
    asked = []

    def cancel_after_three() -> bool:
        asked.append(1)
        return len(asked) > 3

    results = api.evaluate_points(study, study.points(), should_cancel=cancel_after_three)
    assert [r.index for r in results] == [0, 1, 2]
    result = api.run_study(study, workers=1, should_cancel=cancel_after_three)
    assert result.cancelled and len(result.points) == 0


def test_progress_counts_the_points() -> None:
    study = grid()
    seen: list[tuple[int, int]] = []
    api.evaluate_points(study, study.points()[:4], progress=lambda done, total: seen.append((done, total)))
    assert seen == [(1, 4), (2, 4), (3, 4), (4, 4)]


def test_two_workers_give_what_one_gives() -> None:
    study = grid()
    one = api.run_study(study, workers=1)
    two = api.run_study(study, workers=2, chunk_size=2)
    assert two.workers == 2
    assert [p.index for p in two.points] == list(range(9))
    assert [(p.values, p.metrics, p.properties) for p in two.points] == [
        (p.values, p.metrics, p.properties) for p in one.points
    ]


def test_cancel_stops_the_workers_between_points() -> None:
    study = grid()
    finished: list[int] = []
    result = api.run_study(
        study,
        workers=2,
        chunk_size=1,
        progress=lambda done, total: finished.append(done),
        should_cancel=lambda: bool(finished),  # cancel once a first point is back
    )
    assert result.cancelled
    assert 1 <= len(result.points) < 9  # the points running when cancelled finish; the rest never start
    assert [p.index for p in result.points] == sorted(p.index for p in result.points)


def test_point_results_are_json_with_units_and_come_back() -> None:
    axes = [{"path": "maneuver.rudder_deg", "values": [15.0]}]
    doc = {"scenario": scenario(), "axes": axes, "stability": True, "keep_trajectories": True}
    study = api.parse_study(doc, "sweep")
    (result,) = api.evaluate_points(study, study.points())
    doc = json.loads(json.dumps(result.to_dict(), allow_nan=False))
    assert set(doc) == {"index", "values", "status", "metrics", "units", "error", "stability", "properties",
                        "trajectory", "plot_data", "elapsed_s"}  # fmt: skip
    assert doc["units"]["tactical_diameter_m"] == "m" and doc["units"]["net_buoyancy_n"] == "N"
    verdict = api.stability(api.load_design(api.library.load("designs", "fig5-myring")), 1.0)
    assert doc["stability"]["horizontal"]["stable"] is verdict.horizontal.stable is True
    slowest = verdict.vertical.eigenvalues[np.argmax(verdict.vertical.eigenvalues.real)]
    assert doc["stability"]["vertical"]["slowest_root_per_s"] == {"re": slowest.real, "im": slowest.imag}
    back = api.PointResult.from_dict(doc)
    assert back == result
    traj = api.load_trajectory(back.trajectory or b"")
    assert traj["t_s"][-1] == pytest.approx(90.0) and len(traj) == 9001
    row = api.run_study(study, workers=1).rows()[0]
    assert row["horizontal_stable"] is True and row["vertical_slowest_root_re_per_s"] == slowest.real


def test_a_comparison_sets_the_metrics_side_by_side_with_the_runs_overlaid() -> None:
    study = api.parse_study({"scenario": scenario(), "designs": ["fig5-myring", "remus100"]}, "comparison")
    result = api.run_study(study, workers=1)
    table = result.comparison()
    row = next(r for r in table.rows if r.metric == "tactical_diameter_m")
    assert row.unit == "m"
    assert row.values == tuple(p.metrics["tactical_diameter_m"] for p in result.points)
    assert set(table.plot_data) == {"fig5-myring", "remus100"}
    plot = table.plot_data["remus100"]
    assert plot["n_points"] == 500 and len(plot["series"]["x_m"]) == 500  # 6001 rows downsampled
    assert "fig5-myring" in api.formatted(table, "txt") and api.formatted(table, "csv").startswith(
        "metric,unit,fig5-myring,remus100\n"
    )
    doc = json.loads(api.formatted(result, "json"))
    assert doc["comparison"]["designs"] == ["fig5-myring", "remus100"]
    assert all(p["plot_data"] is None for p in doc["points"])  # drawn once, in the comparison


def test_plot_data_of_a_two_axis_grid_is_a_line_per_value_and_a_map() -> None:
    result = api.run_study(grid(), workers=1)
    data = result.plot_data("maneuver.rudder_deg", "tactical_diameter_m")
    assert [s["x"] for s in data["series"]] == [[5.0, 10.0, 15.0]] * 3
    assert data["series"][0]["label"] == "design.fins.rudder.area_m2 = 0.006"
    assert data["units"] == {"y": "m"}
    m = data["grid"]
    assert m["x"] == [5.0, 10.0, 15.0] and m["axis"] == "design.fins.rudder.area_m2"
    assert m["axis_values"] == [0.006, 0.0084, 0.012]
    assert m["values"][2][1] == result.points[7].metrics["tactical_diameter_m"]
    with pytest.raises(api.DesignError, match="one of the study's fields"):
        result.plot_data("speed_m_s", "tactical_diameter_m")
    with pytest.raises(api.DesignError, match="a metric of the runs"):
        result.plot_data("maneuver.rudder_deg", "tactical_diameter")
