"""The compiled kernel against the plain-numpy reference (the issue: agree to 1e-9)."""

from __future__ import annotations

import math

import numpy as np

from auvsim_core import library
from auvsim_core.design import parse_design
from auvsim_core.dynamics import kernel
from auvsim_core.dynamics.current import Current
from auvsim_core.dynamics.integrate import integrate_run, start_memory
from auvsim_core.dynamics.model import VehicleModel
from auvsim_core.dynamics.rhs import reference_rhs, reference_run
from auvsim_core.hydro.derivatives import estimate_derivatives
from auvsim_core.maneuvers.base import Gains, hold_depth, step

# a sheared current: 0.2 m/s north at the surface turning to 0.3 m/s east at 10 m
CURRENT = Current(depth_m=(0.0, 10.0), speed_m_s=(0.2, 0.3), direction_deg=(0.0, 90.0))


def fig5_model() -> VehicleModel:
    design = parse_design(library.load("designs", "fig5-myring"))
    return VehicleModel.from_derivatives(estimate_derivatives(design), design)


def test_rhs_agrees_with_the_reference_at_random_states() -> None:
    model = fig5_model()
    n = model.trim_rps(1.0)
    table = CURRENT.table()
    packed = kernel.pack(model, n, table, 0.01, 1.0)
    rng = np.random.default_rng(3)
    out, aux = np.empty(12), np.empty(6)
    for _ in range(200):
        y = rng.normal(size=12) * np.array([0.3, 0.3, 0.3, 0.5, 0.5, 0.5, 10, 10, 3, 0.5, 0.5, 3.0])
        y[0] += 1.0
        y[8] = abs(y[8]) + 0.5
        dr, ds = rng.uniform(-0.3, 0.3, size=2)
        kernel.rhs(y, dr, ds, packed, out, aux)
        ref, ref_aux = reference_rhs(model, y, dr, ds, n, table)
        np.testing.assert_allclose(out, ref, rtol=1e-9, atol=1e-12)
        assert math.isclose(aux[kernel.A_THRUST], ref_aux["thrust"], rel_tol=1e-12)
        assert math.isclose(aux[kernel.A_RUDDER_EFF], ref_aux["rudder_eff"], rel_tol=1e-12)


def test_runs_agree_with_the_reference_run() -> None:
    # 20 s: rudder step at 2 s, depth autopilot at 1.5 m, sheared current: every row to 1e-9.
    model = fig5_model()
    n = model.trim_rps(1.0)
    plan = Gains().apply(step(2.0, math.radians(10.0)), hold_depth(1.5))
    y0 = np.zeros(12)
    y0[0], y0[8] = 1.0, 1.0
    table = CURRENT.table()
    fast = integrate_run(model, plan, y0, 2000, 0.01, 5, n, table).rows
    slow = reference_run(
        model, plan.arrays(), y0, start_memory(plan, y0, model.max_deflection_rad), 2000, 0.01, 5, n, table
    )
    assert fast.shape == slow.shape == (401, kernel.N_RAW)
    np.testing.assert_allclose(fast, slow, rtol=1e-9, atol=1e-9)
    # and the run did something: a turn and a dive
    assert abs(fast[-1, kernel.RAW_COLUMNS.index("psi")]) > 0.5
    assert fast[:, kernel.RAW_COLUMNS.index("z")].max() > 1.2
