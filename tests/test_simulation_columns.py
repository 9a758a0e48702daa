"""A run's columns: read one by one from the kernel's rows (what the metrics read), or built whole."""

from __future__ import annotations

import numpy as np
import pytest

from auvsim_core import library
from auvsim_core.maneuvers.scenario import merge_patch, parse_scenario
from auvsim_core.metrics import compute_metrics
from auvsim_core.simulation.runner import FORMULAS, run
from auvsim_core.simulation.trajectory import COLUMN_NAMES


def test_every_output_column_has_one_formula() -> None:
    assert tuple(FORMULAS) == COLUMN_NAMES


@pytest.mark.parametrize("name", ["turning-in-current", "zigzag-vertical", "depth-change"])
def test_a_column_read_alone_is_the_trajectorys_column(name: str) -> None:
    scenario = parse_scenario(merge_patch(library.load("scenarios", name), {"duration_s": 30.0}))
    alone, whole = run(scenario).columns, run(scenario).trajectory
    assert len(alone) == len(whole) == 3001
    for column in COLUMN_NAMES:  # exact: the same formula of the same rows
        np.testing.assert_array_equal(alone[column], whole[column], err_msg=column)
    with pytest.raises(KeyError, match="no column 'psi_rad'; columns: t_s, x_m"):
        alone["psi_rad"]


def test_the_metrics_do_not_build_the_trajectory() -> None:
    done = run(parse_scenario(merge_patch(library.load("scenarios", "turning"), {"duration_s": 60.0})))
    metrics = compute_metrics(done)
    assert "trajectory" not in vars(done)  # the cached property was never read
    assert metrics == compute_metrics(done) and metrics["tactical_diameter_m"] is not None
    assert done.trajectory is done.trajectory  # built once, when read
