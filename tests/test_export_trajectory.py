"""Trajectory exports: the paper's .txt read back by numpy.loadtxt, CSV, JSON without NaN, npz, plot data."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest

from auvsim_core import library
from auvsim_core.api import SimulationResult, simulate
from auvsim_core.export.trajectory import from_npz_bytes, from_txt, to_csv, to_json, to_npz_bytes, to_txt
from auvsim_core.maneuvers.scenario import merge_patch, parse_scenario
from auvsim_core.simulation.trajectory import COLUMNS, PLOTTED


@pytest.fixture(scope="module")
def result() -> SimulationResult:
    doc = merge_patch(library.load("scenarios", "helical"), {"duration_s": 30.0, "output_every": 10})
    return simulate(parse_scenario(doc))


def test_txt_is_read_back_by_loadtxt(result: SimulationResult) -> None:
    traj = result.trajectory
    text = to_txt(traj)
    data = np.loadtxt(io.StringIO(text))
    assert data.shape == (301, len(COLUMNS))
    np.testing.assert_allclose(data, traj.data, rtol=1e-9, atol=1e-12)
    header = [line for line in text.splitlines() if line.startswith("#")]
    for i, (name, unit, _) in enumerate(COLUMNS):  # every column named with its unit
        assert any(line.split()[1:4] == [str(i + 1), name, f"[{unit}]"] for line in header), name
    again = from_txt(text)
    assert again.columns == traj.columns and again.units == traj.units
    assert again.meta["scenario"] == "helical"


def test_csv_header_carries_the_units(result: SimulationResult) -> None:
    text = to_csv(result.trajectory)
    header = text.splitlines()[0].split(",")
    assert header == [c[0] for c in COLUMNS]
    assert all(name == "propeller_rpm" or "_" in name for name in header)  # t_s, u_m_s, psi_deg …
    data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1)
    np.testing.assert_allclose(data, result.trajectory.data, rtol=1e-9, atol=1e-12)


def test_json_parses_without_nan(result: SimulationResult) -> None:
    doc = json.loads(to_json(result.trajectory), parse_constant=lambda c: pytest.fail(f"{c} in JSON"))
    assert doc["columns"] == [c[0] for c in COLUMNS]
    assert len(doc["data"]["t_s"]) == doc["n_rows"] == 301
    assert doc["data"]["z_m"][-1] == pytest.approx(result.trajectory["z_m"][-1], rel=1e-15)
    metrics = json.loads(json.dumps(result.metrics, allow_nan=False))
    assert metrics["maneuver"] == "helical" and "descent_rate_m_s" in metrics


def test_npz_bytes_round_trip_exactly(result: SimulationResult) -> None:
    blob = to_npz_bytes(result.trajectory)
    back = from_npz_bytes(blob)
    assert np.array_equal(back.data, result.trajectory.data)
    assert back.columns == result.trajectory.columns and back.meta == result.trajectory.meta
    assert len(blob) < result.trajectory.data.nbytes  # compressed


def test_plot_data_is_downsampled_and_complete(result: SimulationResult) -> None:
    data = result.plot_data(max_points=50)
    assert data["n_points"] <= 50
    assert set(data["series"]) == set(PLOTTED)
    t = data["series"]["t_s"]
    assert t[0] == 0.0 and t[-1] == pytest.approx(30.0)
    json.dumps(data, allow_nan=False)


def test_a_text_without_column_lines_is_refused() -> None:
    with pytest.raises(ValueError, match="not an AUVSIM trajectory"):
        from_txt("# hello\n1 2 3\n")
