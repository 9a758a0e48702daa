"""One result of a simulation (simulation/result.py), made in one place (simulation.measure): the
facade's simulate and a study's point measure a run the same way, and the trajectory is built only
when it is read."""

from __future__ import annotations

import numpy as np

from auvsim_core import api
from auvsim_core.explore import evaluate_points, parse_study

SCENARIO = {"design": "fig5-myring", "maneuver": {"type": "turning", "rudder_deg": 12}, "duration_s": 40}


def test_the_trajectory_is_built_when_first_read_and_carries_the_switches() -> None:
    result = api.simulate(api.parse_scenario(SCENARIO))
    assert "trajectory" not in vars(result.run)  # the metrics read their columns only
    traj = result.trajectory
    assert "trajectory" in vars(result.run) and result.trajectory is traj
    assert len(traj) == result.to_dict()["n_rows"] == 4001
    assert result.settings["hydro"] == result.scenario.design.hydro.to_dict() == traj.meta["hydro"]
    assert set(result.settings["cross_flow"]) == {"horizontal", "vertical"}


def test_to_pandas_is_the_trajectory_with_its_metadata_and_metrics() -> None:
    result = api.simulate(api.parse_scenario(SCENARIO))
    frame = result.to_pandas()
    assert list(frame.columns) == list(result.trajectory.columns)
    np.testing.assert_array_equal(frame.to_numpy(), result.trajectory.data)
    assert frame.attrs["metrics"] == dict(result.metrics)
    assert frame.attrs["meta"]["scenario"] == result.scenario.name


def test_a_study_point_measures_its_run_as_simulate_does() -> None:
    study = parse_study(
        {"scenario": SCENARIO, "axes": [{"path": "maneuver.rudder_deg", "values": [12]}]}, "sweep"
    )
    (point,) = evaluate_points(study, study.points())
    assert point.metrics == dict(api.simulate(api.parse_scenario(SCENARIO)).metrics)
