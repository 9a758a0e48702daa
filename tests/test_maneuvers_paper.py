"""The paper's maneuvers (§6) and the other demo scenarios run and do what they say."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from auvsim_core import library
from auvsim_core.api import SimulationResult, simulate
from auvsim_core.maneuvers.scenario import merge_patch, parse_scenario


def run(name: str, **patch: object) -> SimulationResult:
    return simulate(parse_scenario(merge_patch(library.load("scenarios", name), patch)))


# The shipped maneuvers' metrics as they come out of the physical defaults (bench/table7.py puts
# them beside the paper's Table 7 and gives the reasons of the differences, docs/physics.md). A
# change that moves one of them must fail here and explain itself.
PINNED = {
    "turning": {
        "tactical_diameter_L": 8.683487566522253,
        "steady_turning_diameter_L": 8.698347967645253,
        "advance_m": 8.020780673094944,
        "transfer_m": 6.2547474976323745,
        "speed_loss_fraction": 0.10327202422042614,
        "steady_time_s": 5.17,
    },
    "helical": {
        "helix_diameter_L": 6.152551251221167,
        "descent_rate_m_s": 0.49375302036347274,
        "helix_pitch_m": 23.384481638718032,
        "tactical_diameter_L": 6.961150458268986,
    },
    "depth-change": {
        "depth_change_rate_L_per_10s": 1.4037369407370754,
        "overshoot_m": 0.1287590603299047,
        "rise_time_s": 7.123841875066129,
        "max_pitch_deg": 17.206606721442505,
    },
    "zigzag-horizontal": {
        "first_overshoot_deg": 4.125429148351856,
        "second_overshoot_deg": 3.8888880144042943,
        "period_s": 10.603,
    },
    "zigzag-vertical": {
        "first_overshoot_deg": 1.6855333203583314,
        "second_overshoot_deg": 1.5340139463636024,
        "period_s": 9.063333333333334,
    },
}


@pytest.mark.parametrize("name", sorted(PINNED))
def test_the_paper_maneuvers_metrics_are_pinned(name: str) -> None:
    m = run(name).metrics
    for key, value in PINNED[name].items():
        assert m[key] == pytest.approx(value, rel=1e-3), key


def test_fig5_myring_turns_to_starboard_as_a_turning_circle() -> None:
    m = run("turning", duration_s=80.0).metrics
    assert m["turn_direction"] == 1.0  # δr > 0: starboard
    # geometry of a turning circle: advance and transfer at 90°, the tactical diameter at 180°
    assert 0.0 < m["transfer_m"] < m["tactical_diameter_m"]
    assert m["advance_m"] > 0.0
    assert 0.0 < m["speed_loss_fraction"] < 0.6


def test_depth_change_reaches_3_m_and_returns() -> None:
    traj = run("depth-change").trajectory
    t, z = traj["t_s"], traj["z_m"]
    hold = (t > 60.0) & (t <= 80.0)
    assert np.all(np.abs(z[hold] - 3.0) <= 0.3)  # within 10 % of the target before the return
    back = t > 140.0
    assert np.all(np.abs(z[back] - 1.0) <= 0.1)
    assert np.max(z) < 3.3
    m = run("depth-change").metrics
    assert m["settling_time_s"] is not None and m["return_settling_time_s"] is not None
    assert m["overshoot_m"] <= 0.3


def test_the_helix_descends() -> None:
    result = run("helical")
    traj, m = result.trajectory, result.metrics
    assert m["descent_rate_m_s"] > 0.02  # δs = +10° dives (docs/architecture.md)
    assert traj["z_m"][-1] > traj["z_m"][0] + 2.0
    assert traj["psi_deg"][-1] > 360.0  # and turns to starboard, more than a full turn
    # a helix: pitch per turn = descent rate × turn period
    period = 360.0 / m["steady_yaw_rate_deg_s"]
    assert m["helix_pitch_m"] == pytest.approx(m["descent_rate_m_s"] * period, rel=1e-9)


@pytest.mark.parametrize("name", ["zigzag-horizontal", "zigzag-vertical"])
def test_zigzags_reverse_at_the_switch_angle(name: str) -> None:
    result = run(name)
    traj, m = result.trajectory, result.metrics
    vertical = name.endswith("vertical")
    command = traj["stern_cmd_deg"] if vertical else traj["rudder_cmd_deg"]
    angle = -traj["theta_deg"] if vertical else traj["psi_deg"]
    after = traj["t_s"] >= 5.0
    switch = 10.0 if vertical else 15.0  # the scenario's deflection_deg = switch_deg
    np.testing.assert_allclose(np.abs(command[after]), switch, rtol=1e-12)
    flips = np.nonzero(np.diff(np.sign(command[after])) != 0)[0] + 1
    assert flips.size >= 4
    dev = angle[after] - angle[after][0]
    # each reversal happens when the angle has just passed ±switch (one output step late at most)
    np.testing.assert_allclose(np.abs(dev[flips - 1]), switch, atol=0.5)
    assert m["first_overshoot_deg"] > 0.0 and m["period_s"] > 0.0
    assert len(m["overshoot_angles_deg"]) >= 3


def test_the_schedule_is_followed_within_the_rate_limit() -> None:
    traj = run("schedule").trajectory
    t = traj["t_s"]
    # the command is the linear schedule; the fin follows at 30 deg/s at most
    assert traj["rudder_cmd_deg"][np.searchsorted(t, 6.5)] == pytest.approx(5.0, abs=1e-9)
    rate = np.abs(np.diff(traj["rudder_deg"])) / np.diff(t)
    assert rate.max() <= 30.0 + 1e-9
    assert traj["rudder_deg"][np.searchsorted(t, 20.0)] == pytest.approx(10.0, abs=1e-12)
    assert traj["stern_deg"][np.searchsorted(t, 50.0)] == pytest.approx(5.0, abs=1e-12)


def test_saturation_and_rate_limit_bound_the_autopilot() -> None:
    traj = run("depth-change").trajectory
    assert np.max(np.abs(traj["stern_cmd_deg"])) > 15.0  # the PD asks for more than the fins have
    assert np.max(np.abs(traj["stern_deg"])) <= 15.0 + 1e-12
    rate = np.abs(np.diff(traj["stern_deg"])) / np.diff(traj["t_s"])
    assert rate.max() <= 30.0 + 1e-9


def test_every_demo_scenario_parses_and_its_steps_are_counted() -> None:
    for name in library.names("scenarios"):
        s = parse_scenario(library.load("scenarios", name))
        assert s.n_steps == round(s.duration_s / s.dt_s)
        assert s.n_rows == s.n_steps // s.output_every + 1
        assert math.isfinite(s.speed_m_s)


@pytest.mark.parametrize("name", library.names("scenarios"))
def test_runs_too_short_for_their_metrics_give_reasons_not_nan(name: str) -> None:
    for patch in ({"duration_s": 3.0}, {"duration_s": 10.0, "output_every": 1000}):
        m = run(name, **patch).metrics
        text = json.dumps(m, allow_nan=False)  # raises on NaN
        nulls = {key for key, value in m.items() if value is None}
        assert nulls == set(m["undefined"]), text
        assert all(reason for reason in m["undefined"].values())


# The same maneuvers under the paper preset: the figures of the code before the physics issue
# (main at 587b7f0), which the preset must keep reproducing (the paper's literal reading).
PAPER_PRESET = {
    "turning": {"tactical_diameter_L": 3.4455824618623674, "steady_turning_diameter_L": 3.579611830756243},
    "helical": {"helix_diameter_L": 3.4935018458767657, "tactical_diameter_L": 3.136885862561156},
    "zigzag-horizontal": {
        "first_overshoot_deg": 27.721877750835965,
        "second_overshoot_deg": 48.350232459521294,
    },
}


@pytest.mark.parametrize("name", sorted(PAPER_PRESET))
def test_the_paper_preset_reproduces_the_earlier_maneuvers(name: str) -> None:
    m = run(name, design_patch={"hydro": {"preset": "paper"}}).metrics
    for key, value in PAPER_PRESET[name].items():
        assert m[key] == pytest.approx(value, rel=1e-9), key
