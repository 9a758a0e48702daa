"""``run(scenario)``: design → derivatives → vehicle model → trimmed start → run → :class:`Run`.

The vehicle starts level at ``initial_depth_m`` and ``initial_heading_deg``, moving at
``speed_m_s`` through the water (plus the current), the propeller at its self-propulsion rate,
which is then held; the fins start at their commands of t = 0. A run whose centre of buoyancy
rises above the surface ends there, as a success with its ``stop_reason``.

Besides the path over the ground the trajectory carries the path through the water (x, y less the
current's drift ∫ v_c(z(t)) dt, by the trapezoid rule over the kept rows, exact for a uniform
current) and the speed through the water: the maneuver metrics (a later stage, ``metrics/``) are
measured on those, since the model is Galilean and a current only carries the maneuver along
(ITTC 2002, 7.5-04-02-01).
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from auvsim_core.design import Design
from auvsim_core.dynamics.current import Current
from auvsim_core.dynamics.integrate import integrate_run
from auvsim_core.dynamics.kernel import RAW_COLUMNS
from auvsim_core.dynamics.kinematics import rotation_matrix
from auvsim_core.dynamics.model import VehicleModel
from auvsim_core.maneuvers.scenario import Scenario
from auvsim_core.simulation.trajectory import COLUMN_NAMES, COLUMNS, Trajectory

FloatArray = NDArray[np.float64]

CONVENTIONS = (
    "NED earth frame (x north, y east, z down = depth); body axes x forward, y starboard, z down, "
    "origin at the centre of buoyancy; ZYX Euler angles (Fossen 2011); rudder > 0 turns to starboard "
    "(psi increasing); stern plane > 0 pitches the nose down (dive); drift beta = atan2(v_r, u_r), "
    "attack alpha = atan2(w_r, u_r), velocities relative to the water"
)


@dataclass(frozen=True, eq=False)
class Run:
    """A finished run: the scenario, its columns, the model that ran it, and how it ended.

    Parameters
    ----------
    scenario : Scenario
        The input.
    columns : RunColumns
        One row per kept step (columns of ``simulation.trajectory.COLUMNS``), each column computed
        from the kernel's rows when first read; :attr:`trajectory` is the whole table.
    model : dict
        The vehicle model's numbers (``VehicleModel.summary()``) and the trim (``trim_rps``,
        ``trim_rpm``).
    elapsed_s : float
        Wall time of the run [s].
    stop_reason : str or None
        Why the run ended before ``duration_s`` (None: it did not).
    stop_time_s : float
        Simulated time at the end [s].
    """

    scenario: Scenario
    columns: RunColumns
    model: dict[str, Any] = field(default_factory=dict)
    elapsed_s: float = 0.0
    stop_reason: str | None = None
    stop_time_s: float = 0.0

    @property
    def length_m(self) -> float:
        """The vehicle's length [m], the reference length of the metrics."""
        return float(self.model["length_m"])

    @functools.cached_property
    def trajectory(self) -> Trajectory:
        """The run's trajectory, every column (built at the first read: a sweep's point whose run
        is not kept never builds it, its metrics reading only their columns)."""
        return self.columns.trajectory()


def vehicle_model(design: Design, cross_flow: str | None = None) -> VehicleModel:
    """The design's vehicle model from its strip-theory derivatives.

    Parameters
    ----------
    design : Design
        A validated design (``parse_design``).
    cross_flow : str or None
        ``integrated`` (along the hull), ``split`` (the paper's separate terms) or None (the
        design's ``hydro.cross_flow``).

    Returns
    -------
    VehicleModel
        The model the simulator integrates.
    """
    from auvsim_core.hydro.derivatives import estimate_derivatives

    return VehicleModel.from_derivatives(estimate_derivatives(design), design, cross_flow)


def initial_state(scenario: Scenario) -> FloatArray:
    """Level at the initial depth and heading, ``speed_m_s`` through the water plus the current.

    Parameters
    ----------
    scenario : Scenario
        The run's start: ``initial_depth_m``, ``initial_heading_deg``, ``speed_m_s``, ``current``.

    Returns
    -------
    (12,) float array
        u, v, w [m/s], p, q, r [rad/s], x, y, z [m], φ, θ, ψ [rad].
    """
    psi = math.radians(scenario.initial_heading_deg)
    vn, ve = scenario.current.ned_velocity(scenario.initial_depth_m)
    nu_c = rotation_matrix(0.0, 0.0, psi).T @ np.array([vn, ve, 0.0])
    y = np.zeros(12)
    y[:3] = nu_c + np.array([scenario.speed_m_s, 0.0, 0.0])
    y[8], y[11] = scenario.initial_depth_m, psi
    return y


def run(
    scenario: Scenario,
    progress: Callable[[float], None] | None = None,
    should_cancel: Callable[[], bool] | None = None,
    model: VehicleModel | None = None,
) -> Run:
    """Run ``scenario`` from its trimmed start to its end (or to the surface).

    Parameters
    ----------
    scenario : Scenario
        A validated scenario (``parse_scenario``).
    progress : callable or None
        Told the fraction done [-], ``progress(fraction)``, about every 1 % of the run.
    should_cancel : callable or None
        Asked as often; returning True stops the run with SimulationCancelled.
    model : VehicleModel or None
        Replaces the design's strip-theory model (e.g. a hand-built one for tests).

    Returns
    -------
    Run
        The trajectory, the model's summary and trim, the wall time and how the run ended.

    Raises
    ------
    SimulationError
        The state diverged (the message names the time and the state).
    SimulationCancelled
        ``should_cancel()`` returned True.
    """
    began = time.perf_counter()
    model = vehicle_model(scenario.design, scenario.cross_flow) if model is None else model
    n_rps = model.trim_rps(scenario.speed_m_s)
    outcome = integrate_run(
        model,
        scenario.plan(),
        initial_state(scenario),
        scenario.n_steps,
        scenario.dt_s,
        scenario.output_every,
        n_rps,
        scenario.current.table(),
        progress,
        should_cancel,
        speed_scale_m_s=max(scenario.speed_m_s, scenario.current.max_speed_m_s),
        method=scenario.integrator,
        rtol=scenario.rtol,
    )
    meta = _meta(scenario, model) | {"stop_reason": outcome.stop_reason, "stop_time_s": outcome.stop_time_s}
    columns = RunColumns(outcome.rows, n_rps, meta, scenario.current)
    summary = {**model.summary(), "trim_rps": n_rps, "trim_rpm": 60.0 * n_rps}
    elapsed_s = time.perf_counter() - began
    return Run(scenario, columns, summary, elapsed_s, outcome.stop_reason, outcome.stop_time_s)


def current_drift(t: FloatArray, z: FloatArray, current: Current) -> tuple[FloatArray, FloatArray]:
    """The drift ∫₀ᵗ v_c(z(τ)) dτ of the water along the path (trapezoid rule over the rows).

    Parameters
    ----------
    t : (n,) float array
        Times of the rows [s].
    z : (n,) float array
        Depths of the rows [m] (down positive).
    current : Current
        The current, uniform or a depth profile (held past the ends of the profile).

    Returns
    -------
    tuple of two (n,) float arrays
        North and east drift [m] at each row, 0 at the first; exact for a uniform current.
    """
    table = current.table()
    if table.shape[0] == 1:
        return table[0, 1] * (t - t[0]), table[0, 2] * (t - t[0])
    vn = np.interp(z, table[:, 0], table[:, 1])  # held past the ends, as dynamics.current.current_ned
    ve = np.interp(z, table[:, 0], table[:, 2])
    dt = np.diff(t)
    north = np.concatenate([[0.0], np.cumsum(0.5 * (vn[1:] + vn[:-1]) * dt)])
    east = np.concatenate([[0.0], np.cumsum(0.5 * (ve[1:] + ve[:-1]) * dt)])
    return north, east


class RunColumns:
    """Kernel rows (SI, radians) as the output columns (degrees at the interface, README,
    Conventions), each computed when it is first read and kept.

    The one place of the columns' formulas (:data:`FORMULAS`): the metrics read the columns they
    need by name, as from a :class:`Trajectory`, and :meth:`trajectory` builds the whole table
    (a kept or returned run) from the same arrays.

    Parameters
    ----------
    raw : (n, k) float array
        Rows of ``kernel.RAW_COLUMNS`` [SI units, rad].
    n_rps : float
        The propeller rate, held [1/s].
    meta : dict
        JSON-able facts about the run, kept as the trajectory's ``meta``.
    current : Current or None
        The run's current, for the path through the water (None: still water).
    """

    def __init__(
        self, raw: FloatArray, n_rps: float, meta: dict[str, Any], current: Current | None = None
    ) -> None:
        self.raw, self.n_rps, self.meta = raw, n_rps, meta
        self.current = Current() if current is None else current
        self._computed: dict[str, FloatArray] = {}

    def __len__(self) -> int:
        return int(self.raw.shape[0])

    def __getitem__(self, name: str) -> FloatArray:
        """The column ``name`` (e.g. ``columns["psi_deg"]``); KeyError naming the columns if none."""
        column = self._computed.get(name)
        if column is None:
            if name not in FORMULAS:
                raise KeyError(f"no column {name!r}; columns: {', '.join(COLUMN_NAMES)}")
            column = self._computed[name] = FORMULAS[name](self)
        return column

    def kernel(self, name: str) -> FloatArray:
        """A column of the kernel's rows.

        Parameters
        ----------
        name : str
            One of ``kernel.RAW_COLUMNS`` (``t``, ``u``, …, ``thrust``).

        Returns
        -------
        (n,) float array
            Its values [SI units, rad], a view of the rows.
        """
        return self.raw[:, RAW_INDEX[name]]

    @functools.cached_property
    def drift(self) -> tuple[FloatArray, FloatArray]:
        """North and east drift of the water along the path [m] (:func:`current_drift`)."""
        return current_drift(self.kernel("t"), self.kernel("z"), self.current)

    def trajectory(self) -> Trajectory:
        """Every column as one table.

        Returns
        -------
        Trajectory
            One row per raw row, the columns of ``simulation.trajectory.COLUMNS``.
        """
        data = np.column_stack([self[name] for name in COLUMN_NAMES])
        names, units, descriptions = zip(*COLUMNS, strict=True)
        return Trajectory(
            tuple(names), tuple(units), tuple(descriptions), np.ascontiguousarray(data), self.meta
        )


RAW_INDEX = {name: i for i, name in enumerate(RAW_COLUMNS)}


def _kept(raw_name: str) -> Callable[[RunColumns], FloatArray]:
    return lambda c: c.kernel(raw_name)


def _degrees(raw_name: str) -> Callable[[RunColumns], FloatArray]:
    return lambda c: np.degrees(c.kernel(raw_name))


def _norm(a: str, b: str, d: str) -> Callable[[RunColumns], FloatArray]:
    return lambda c: np.sqrt(c.kernel(a) ** 2 + c.kernel(b) ** 2 + c.kernel(d) ** 2)


FORMULAS: dict[str, Callable[[RunColumns], FloatArray]] = {
    "t_s": _kept("t"), "x_m": _kept("x"), "y_m": _kept("y"), "z_m": _kept("z"),
    "phi_deg": _degrees("phi"), "theta_deg": _degrees("theta"), "psi_deg": _degrees("psi"),
    "u_m_s": _kept("u"), "v_m_s": _kept("v"), "w_m_s": _kept("w"),
    "p_deg_s": _degrees("p"), "q_deg_s": _degrees("q"), "r_deg_s": _degrees("r"),
    "speed_m_s": _norm("u", "v", "w"),
    "speed_water_m_s": _norm("ur", "vr", "wr"),
    "x_water_m": lambda c: c.kernel("x") - c.drift[0],
    "y_water_m": lambda c: c.kernel("y") - c.drift[1],
    "drift_deg": lambda c: np.degrees(np.arctan2(c.kernel("vr"), c.kernel("ur"))),
    "attack_deg": lambda c: np.degrees(np.arctan2(c.kernel("wr"), c.kernel("ur"))),
    "rudder_cmd_deg": _degrees("rudder_cmd"), "rudder_deg": _degrees("rudder"),
    "rudder_eff_deg": _degrees("rudder_eff"),
    "stern_cmd_deg": _degrees("stern_cmd"), "stern_deg": _degrees("stern"),
    "stern_eff_deg": _degrees("stern_eff"),
    "propeller_rpm": lambda c: np.full(len(c), 60.0 * c.n_rps),
    "thrust_n": _kept("thrust"),
}  # fmt: skip
"""Each output column (``simulation.trajectory.COLUMNS``) from the kernel's rows."""


def _meta(scenario: Scenario, model: VehicleModel) -> dict[str, Any]:
    return {
        "scenario": scenario.name,
        "design": scenario.design.name,
        "maneuver": scenario.maneuver.to_dict(),
        "speed_m_s": scenario.speed_m_s,
        "dt_s": scenario.dt_s,
        "output_every": scenario.output_every,
        "integrator": "classic RK4, fixed step"
        if scenario.integrator == "rk4"
        else f"Dormand-Prince 5(4), adaptive within each dt_s, rtol {scenario.rtol:g}",
        "user_given_derivatives": sorted(model.user_given),
        "hydro": scenario.design.hydro.to_dict(),
        "cross_flow": dict(model.cross_flow),
        "cross_flow_notes": dict(model.cross_flow_notes),
        "conventions": CONVENTIONS,
    }
