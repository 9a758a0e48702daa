"""The scenario document: defaults, the design by name or inline, and errors that name the field."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from auvsim_core import library
from auvsim_core.control.controllers import actuate, schedule_value
from auvsim_core.control.plan import HOLD, LINEAR, M_RUDDER, M_STERN, initial_memory
from auvsim_core.errors import DesignError, UnknownFieldError
from auvsim_core.maneuvers.scenario import merge_patch, parse_scenario


def scenario(**changes: Any) -> dict[str, Any]:
    return merge_patch({"design": "fig5-myring", "maneuver": {"type": "turning"}}, changes)


def test_defaults_follow_the_issue() -> None:
    s = parse_scenario(scenario())
    assert (s.duration_s, s.dt_s, s.output_every, s.speed_m_s, s.initial_depth_m) == (
        250.0,
        0.01,
        1,
        1.0,
        1.0,
    )
    assert s.n_steps == 25_000 and s.n_rows == 25_001
    assert s.maneuver.to_dict()["rudder_deg"] == 15.0 and s.maneuver.start_s == 5.0
    assert s.current.is_zero


def test_an_inline_design_is_the_same_as_its_name() -> None:
    by_name = parse_scenario(scenario())
    inline = parse_scenario(scenario(design=library.load("designs", "fig5-myring")))
    assert by_name.design == inline.design


def test_depth_change_starts_at_the_first_scheduled_depth() -> None:
    s = parse_scenario(
        scenario(
            maneuver={
                "type": "depth_change",
                "schedule": [{"t_s": 0, "depth_m": 4}, {"t_s": 10, "depth_m": 6}],
            }
        )
    )
    assert s.initial_depth_m == 4.0 and s.maneuver.start_s == 10.0


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"dt_s": 0}, "dt_s"),
        ({"dt_s": "fast"}, "dt_s"),
        ({"duration_s": -1}, "duration_s"),
        ({"output_every": 0}, "output_every"),
        ({"speed_m_s": 0}, "speed_m_s"),
        ({"maneuver": {"type": "loop"}}, "maneuver.type"),
        ({"maneuver": {"rudder_deg": 30}}, "maneuver.rudder_deg"),
        ({"maneuver": {"gains": {"pitch_kp": -1}}}, "maneuver.gains.pitch_kp"),
        ({"design": "no-such-design"}, "design"),
        ({"design_patch": {"hull": {"length_m": 0.1}}}, "design.hull.length_m"),
        ({"current": {"speed_m_s": -0.1}}, "current.speed_m_s"),
        (
            {"current": {"profile": [{"depth_m": 5, "speed_m_s": 0.1}, {"depth_m": 2, "speed_m_s": 0.1}]}},
            "current.profile[1].depth_m",
        ),
        (
            {
                "maneuver": {
                    "type": "depth_change",
                    "schedule": [{"t_s": 5, "depth_m": 1}, {"t_s": 2, "depth_m": 3}],
                }
            },
            "maneuver.schedule[1].t_s",
        ),
        ({"maneuver": {"type": "zigzag", "plane": "diagonal"}}, "maneuver.plane"),
        ({"integrator": "euler"}, "integrator"),
        ({"integrator": "dopri5", "rtol": 0}, "rtol"),
        (
            {"maneuver": {"type": "schedule", "points": [{"t_s": 0, "rudder_deg": 40}]}},
            "maneuver.points[0].rudder_deg",
        ),
        (
            {"maneuver": {"type": "schedule", "points": [{"t_s": 3, "rudder_deg": 1}, {"t_s": 1}]}},
            "maneuver.points[1].t_s",
        ),
        ({"maneuver": {"type": "schedule", "points": [7]}}, "maneuver.points[0]"),
        ({"maneuver": {"type": "depth_change", "schedule": "deep"}}, "maneuver.schedule"),
        ({"dt_s": 1e-6, "duration_s": 1e6}, "dt_s"),
        ({"dt_s": 1e-4, "duration_s": 1e3}, "output_every"),
    ],
)
def test_bad_values_name_the_field(changes: dict[str, Any], field: str) -> None:
    with pytest.raises(DesignError) as info:
        parse_scenario(scenario(**changes))
    assert info.value.field == field
    assert str(info.value).startswith(f"{field} = ")


@pytest.mark.parametrize(
    ("changes", "field", "suggested"),
    [
        ({"maneuver": {"type": "turning", "ruder_deg": 5}}, "maneuver.ruder_deg", "rudder_deg"),
        ({"duraton_s": 10}, "duraton_s", "duration_s"),
        (
            {"maneuver": {"type": "turning", "gains": {"heading_k": 1}}},
            "maneuver.gains.heading_k",
            "heading_kp",
        ),
        ({"current": {"speed": 0.1}}, "current.speed", "speed_m_s"),
        (
            {"current": {"profile": [{"depth_m": 0, "speed_m_s": 0.1, "direction": 9}]}},
            "current.profile[0].direction",
            "direction_deg",
        ),
        (
            {"maneuver": {"type": "schedule", "points": [{"t_s": 0, "ruder_deg": 5}]}},
            "maneuver.points[0].ruder_deg",
            "rudder_deg",
        ),
        (
            {"maneuver": {"type": "depth_change", "schedule": [{"t_s": 0, "depth": 2}]}},
            "maneuver.schedule[0].depth",
            "depth_m",
        ),
        ({"maneuver": {"type": "straight", "start_s": 5}}, "maneuver.start_s", None),  # a turn's, not a run's
        ({"design": {"hull": {"family": "myring", "lenght_m": 1}}}, "design.hull.lenght_m", "length_m"),
    ],
)
def test_an_unknown_key_is_refused_with_the_closest_known_one(
    changes: dict[str, Any], field: str, suggested: str | None
) -> None:
    # issue 21, item 2: {"type": "turning", "ruder_deg": 5} ran the default 15 deg rudder
    if isinstance(changes.get("design"), dict):
        changes = {"design": library.load("designs", "fig5-myring") | changes["design"]}
    with pytest.raises(UnknownFieldError) as info:
        parse_scenario(scenario(**changes))
    assert info.value.field == field and info.value.suggestion == suggested
    assert str(info.value).startswith(f"{field}: unknown field")
    assert (f"did you mean `{suggested}`?" in str(info.value)) == (suggested is not None)


def test_a_normalised_scenario_reads_back() -> None:
    # to_dict() writes every key the reader reads, and only those
    for name in library.names("scenarios"):
        s = parse_scenario(library.load("scenarios", name))
        assert parse_scenario(s.to_dict()) == s


def test_schedule_interpolation() -> None:
    t, v = np.array([0.0, 10.0, 10.0, 20.0]), np.array([0.0, 1.0, 3.0, 5.0])
    assert schedule_value.py_func(t, v, 5.0, LINEAR) == pytest.approx(0.5)
    assert schedule_value.py_func(t, v, 5.0, HOLD) == 0.0
    assert schedule_value.py_func(t, v, 10.0, LINEAR) == 3.0  # a jump: the later point wins at its time
    assert schedule_value.py_func(t, v, 15.0, LINEAR) == pytest.approx(4.0)
    assert schedule_value.py_func(t, v, 99.0, LINEAR) == 5.0
    assert schedule_value(t, v, 15.0, LINEAR) == schedule_value.py_func(
        t, v, 15.0, LINEAR
    )  # compiled = Python


def test_actuator_saturates_then_rate_limits() -> None:
    mem = initial_memory()
    limit, step = math.radians(15.0), math.radians(30.0) * 0.01  # 30 deg/s at dt = 0.01 s
    for _ in range(10):
        actuate(mem, math.radians(40.0), -math.radians(40.0), limit, step)
    assert math.degrees(mem[M_RUDDER]) == pytest.approx(3.0) and math.degrees(mem[M_STERN]) == pytest.approx(
        -3.0
    )
    for _ in range(100):
        actuate(mem, math.radians(40.0), -math.radians(40.0), limit, step)
    assert mem[M_RUDDER] == pytest.approx(limit) and mem[M_STERN] == pytest.approx(-limit)
