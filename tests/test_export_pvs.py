"""The Python Vehicle Simulator export imported and flown by PVS's own loop, its dynamics the round trip.

PVS's ``lib/mainLoop.py`` (cybergalactic/PythonVehicleSimulator) is transcribed here: each step of
``sampleTime`` the control method of the vehicle's ``controlMode`` gives ``u_control``,
``[nu, u_actual] = vehicle.dynamics(eta, nu, u_actual, u_control, sampleTime)`` advances ν and the
actuators, and ``attitudeEuler`` (``lib/gnc.py``: forward Euler of Fossen 2021, Eq. 2.18 and
2.29) advances η. The turn is the module's own ``stepInput``; the zigzag replays AUVSIM's rudder
commands (the module's actuator applies the saturation and rate limit).
"""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest
from test_export_gz_sim import (
    TURN,
    ZIGZAG,
    auvsim_run,
    euler_kinematics,
    overshoots,
    round_trip_design,
    tactical_diameter,
)

from auvsim_core.dynamics.rhs import reference_rhs
from auvsim_core.export.simulators import pvs
from auvsim_core.export.simulators.mss import function_name
from auvsim_core.export.simulators.vehicle import ExportVehicle, export_vehicle

DT = 0.01  # AUVSIM's step in tests/test_export_gz_sim.py's runs


def load(path: Path, text: str) -> ModuleType:
    path.write_text(text)
    spec = importlib.util.spec_from_file_location(path.stem, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def fig5(tmp_path_factory: pytest.TempPathFactory) -> tuple[ExportVehicle, str, Path]:
    design = round_trip_design("fig5-myring")
    vehicle = export_vehicle(design, 1.0, pvs.REDUCTIONS)
    return vehicle, pvs.write_py(vehicle), tmp_path_factory.mktemp("pvs")


def make(folder: Path, text: str, name: str = "fig5_myring") -> Any:
    return getattr(load(folder / f"{name}.py", text), name)("stepInput")


def simulate(vehicle: Any, n: int, control: Any) -> dict[str, np.ndarray]:
    """mainLoop.simulate with a level start at 5 m; ``control(t)`` stands for the control method."""
    eta = np.array([0, 0, 5.0, 0, 0, 0], float)
    nu, u_actual = vehicle.nu, vehicle.u_actual
    rows = []
    for i in range(n + 1):
        t = i * DT
        u_control = control(t)
        rows.append(np.concatenate([[t], eta]))
        nu, u_actual = vehicle.dynamics(eta, nu, u_actual, u_control, DT)
        eta = eta + DT * euler_kinematics(nu, *eta[3:])  # attitudeEuler with the new nu, as PVS
    out = np.array(rows)
    return {"t": out[:, 0], "x": out[:, 1], "y": out[:, 2], "psi_deg": np.degrees(out[:, 6])}


def sample_states(vehicle: ExportVehicle) -> np.ndarray:
    rng = np.random.default_rng(22)
    n = 8
    x = np.zeros((n, 14))
    x[:, 0] = rng.uniform(0.8, 1.2, n)
    x[:, 1:6] = rng.uniform(-1, 1, (n, 5)) * np.array([0.1, 0.1, 0.3, 0.15, 0.15])
    x[:, 8] = 5.0
    x[:, 9:11] = rng.uniform(-0.1, 0.1, (n, 2))
    x[:, 12:14] = rng.uniform(-0.2, 0.2, (n, 2))
    return x


def gaps(sim: Any, vehicle: ExportVehicle, rows: np.ndarray) -> np.ndarray:
    """|ν̇ of the module − ν̇ of AUVSIM's kept model| at each state (fin angles in the last two) [SI/s]."""
    out = []
    for row in rows:
        ours, _ = reference_rhs(vehicle.kept, row[:12], row[12], row[13], vehicle.trim_rps, np.zeros((1, 3)))
        theirs = sim.nu_dot(row[6:12], row[:6], row[12], row[13], 60.0 * vehicle.trim_rps)
        out.append(np.abs(ours[:6] - theirs))
    return np.array(out)


def test_the_module_imports_as_a_pvs_vehicle_and_is_the_kept_model(fig5: tuple) -> None:
    vehicle, text, folder = fig5
    sim = make(folder, text)
    assert function_name(vehicle.design.name) == "fig5_myring"
    assert sim.dimU == len(sim.controls) == 3 and sim.controlMode == "stepInput"
    length_m = sim.L  # printVehicleinfo reads it
    assert vehicle.design.hull.length_m == length_m and "fig5-myring" in sim.name
    assert sim.u_actual[2] == pytest.approx(60.0 * vehicle.trim_rps, rel=1e-12)
    assert sim.stepInput(1.0)[0] == 0.0 and sim.stepInput(2.5)[0] == pytest.approx(np.radians(15.0))
    assert gaps(sim, vehicle, sample_states(vehicle)).max() < 1e-9  # the same law to round-off


def test_round_trip_turn_and_zigzag(fig5: tuple) -> None:
    vehicle, text, folder = fig5
    turn = auvsim_run(vehicle, TURN, 30.0)
    path = simulate(make(folder, text), 3000, make(folder, text).stepInput)
    assert tactical_diameter(path, TURN["start_s"]) == pytest.approx(
        turn.metrics["tactical_diameter_m"], rel=0.05
    )
    zig = auvsim_run(vehicle, ZIGZAG, 20.0)  # the third reversal at 17.5 s closes the second swing
    cols = zig.run.columns
    t, cmd = cols.kernel("t"), cols.kernel("rudder_cmd")
    n_rpm = 60.0 * vehicle.trim_rps
    path = simulate(make(folder, text), 2000, lambda time: np.array([np.interp(time, t, cmd), 0.0, n_rpm]))
    theirs = overshoots(
        path, path["t"], np.interp(path["t"], t, cmd), ZIGZAG["switch_deg"], ZIGZAG["start_s"]
    )
    ours = zig.metrics["overshoot_angles_deg"][:2]
    assert len(ours) == 2 and np.abs(np.array(theirs[:2]) - ours).max() < 1.0  # the bound: 1°


MAGNITUDES = {
    "L",
    "U0",
    "n_trim",
    "deltaMax",
    "deltaRate",
    "rho",
    "W",
    "B",
    "D_prop",
    "t_prop",
    "w_prop",
    "y_r",
    "y_s",
}
"""Attributes that are sizes, not signed terms (the roll arms enter squared)."""


def test_each_exported_term_flipped_breaks_the_round_trip(fig5: tuple) -> None:
    vehicle, text, folder = fig5
    rows = sample_states(vehicle)
    base = gaps(make(folder, text), vehicle, rows)
    init = text.index("\n", text.index("def __init__"))  # the exported numbers, not the defaults
    end = text.index("def forces")
    flipped = []
    for hit in re.finditer(r"(?<![\w.])(-?\d+\.\d*(?:e-?\d+)?)", text[init:end]):
        start = init + hit.start(1)
        line = text[text.rfind("\n", 0, start) + 1 : text.find("\n", start)]
        attr = re.match(r"\s*self\.(\w+)", line)
        value = float(hit[1])
        if value == 0.0 or (attr and attr[1] in MAGNITUDES) or '"' in line:  # a description
            continue
        broken = text[:start] + repr(-value) + text[init + hit.end(1) :]
        gap = gaps(make(folder, broken), vehicle, rows)
        where = attr[1] if attr else "matrix row"
        assert np.any(gap > 10.0 * base + 1e-12), f"{where}: {value} flipped went unseen"
        flipped.append(where)
    assert {"Yuv", "Nur", "Yuudr", "Muuds", "KT0", "KT1", "x_r", "r_bg"} <= set(flipped)
