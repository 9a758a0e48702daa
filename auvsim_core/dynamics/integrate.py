"""RK4 (or adaptive Dormand–Prince) of a :class:`VehicleModel` under a control plan, in compiled chunks.

Between chunks (about 1 % of the run each when a callback is given) the caller's ``progress``
is told the fraction done and ``should_cancel`` is asked; a diverged state stops the run with a
:class:`SimulationError` naming the time and the state. A vehicle whose centre of buoyancy rises
above the surface (z < 0) ends the run early, as a success with its stop reason: the model has no
free surface, so nothing past that point would mean anything.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from auvsim_core.control.controllers import actuate, commands
from auvsim_core.control.plan import ControlPlan, initial_memory
from auvsim_core.dynamics import kernel
from auvsim_core.dynamics.model import VehicleModel
from auvsim_core.errors import SimulationCancelled, SimulationError

FloatArray = NDArray[np.float64]

REASONS = {
    kernel.NOT_FINITE: "the state is not finite (NaN or infinity)",
    kernel.TOO_FAST: "the speed is absurd",
    kernel.SPINNING: "an angular rate is absurd (> 20 rad/s)",
    kernel.PITCH_LIMIT: "|pitch| passed 85 deg (the Euler angles are singular at 90 deg)",
    kernel.STEP_TOO_SMALL: "the adaptive step size collapsed (the error cannot be controlled)",
}
METHODS = {"rk4": kernel.RK4, "dopri5": kernel.DOPRI5}
SURFACED_REASON = "surfaced: the centre of buoyancy rose above the surface (z < 0)"


@dataclass(frozen=True)
class RunOutcome:
    """Raw rows of a run and why it ended (``stop_reason`` None: it ran its whole duration).

    Parameters
    ----------
    rows : (n, N_RAW) float array
        Raw rows (``kernel.RAW_COLUMNS``, SI and radians), only those reached; column-major (each
        raw column contiguous, as the output columns read them).
    stop_reason : str | None
        Why the run ended early (None: it did not).
    stop_time_s : float
        Simulated time at which it ended [s].
    """

    rows: FloatArray
    stop_reason: str | None
    stop_time_s: float


def start_memory(plan: ControlPlan, y0: FloatArray, max_deflection_rad: float) -> FloatArray:
    """Controller memory with the fins already at their (saturated) commands of t = 0.

    A run starts with the fins where the plan puts them at t = 0, not swinging there at the
    rate limit.

    Parameters
    ----------
    plan : ControlPlan
        The fin laws.
    y0 : (12,) float array
        Initial state u, v, w [m/s], p, q, r [rad/s], x, y, z [m], φ, θ, ψ [rad].
    max_deflection_rad : float
        Fin saturation [rad].

    Returns
    -------
    (N_MEM,) float array
        Controller and actuator memory (``control.plan.M_*``): fin angles [rad], zigzags
        not started [-].
    """
    arrays = plan.arrays()
    probe = initial_memory()
    dr, ds = commands.py_func(0.0, y0, arrays, probe)
    mem = initial_memory()
    actuate.py_func(mem, dr, ds, max_deflection_rad, math.inf)
    return mem


def integrate_run(
    model: VehicleModel,
    plan: ControlPlan,
    y0: FloatArray,
    n_steps: int,
    dt_s: float,
    output_every: int = 1,
    n_rps: float = 0.0,
    current_table: FloatArray | None = None,
    progress: Callable[[float], None] | None = None,
    should_cancel: Callable[[], bool] | None = None,
    speed_scale_m_s: float = 1.0,
    method: str = "rk4",
    rtol: float = 1e-8,
) -> RunOutcome:
    """Raw rows (``kernel.RAW_COLUMNS``, SI and radians) of a run from state ``y0``, and its end.

    Parameters
    ----------
    model : VehicleModel
        The vehicle.
    plan : ControlPlan
        The fin laws.
    y0 : (12,) float array
        Initial state u, v, w [m/s], p, q, r [rad/s], x, y, z [m], φ, θ, ψ [rad].
    n_steps : int
        Number of steps of ``dt_s``.
    dt_s : float
        Control step [s]: the controllers and actuators act once per step, and RK4 steps by it.
    output_every : int
        Keep every k-th step.
    n_rps : float
        Propeller rate, held [1/s].
    current_table : (k, 3) float array or None
        Depth [m], north and east current [m/s] (``Current.table``); None: no current.
    progress : callable or None
        Told the fraction done [-] about every 1 % of the run.
    should_cancel : callable or None
        Asked as often; True cancels the run.
    speed_scale_m_s : float
        The run's speed scale [m/s]; a speed above 10× it + 5 m/s counts as divergence.
    method : str
        ``rk4`` (classic RK4, fixed step ``dt_s``) or ``dopri5`` (adaptive Dormand–Prince 5(4)
        within each ``dt_s``).
    rtol : float
        ``dopri5``'s relative tolerance [-] (its absolute tolerance is 0.01 rtol).

    Returns
    -------
    RunOutcome
        The rows reached and, when the vehicle surfaced, why and when the run ended.

    Raises
    ------
    SimulationError
        The state diverged (:func:`diverged_message` says when and how).
    SimulationCancelled
        ``should_cancel`` returned True.
    """
    table = np.zeros((1, 3)) if current_table is None else current_table
    arrays = kernel.pack(model, n_rps, table, dt_s, speed_scale_m_s)
    arrays.params[kernel.P_METHOD] = METHODS[method]
    arrays.params[kernel.P_RTOL] = rtol
    arrays.params[kernel.P_ATOL] = rtol * 1e-2
    substep = np.array([dt_s])
    plan_arrays = plan.arrays()
    y = np.array(y0, dtype=np.float64)
    mem = start_memory(plan, y, model.max_deflection_rad)
    # column-major (the transpose of a C array): a step writes one row, but every output column
    # and metric reads whole columns (simulation.runner.RunColumns), which are then contiguous
    rows = np.zeros((kernel.N_RAW, n_steps // output_every + 1)).T
    chunk = n_steps if progress is None and should_cancel is None else max(1, math.ceil(n_steps / 100))
    done = 0
    while done < n_steps:
        if should_cancel is not None and should_cancel():
            raise SimulationCancelled(f"cancelled at t = {done * dt_s:.6g} s")
        stop = min(n_steps, done + chunk)
        status, done = kernel.run_steps(
            y, mem, done, stop, n_steps, dt_s, output_every, arrays, plan_arrays, rows, substep
        )
        if status == kernel.SURFACED:
            kept = (done - 1) // output_every + 1  # rows recorded before the step that surfaced
            return RunOutcome(rows[:kept], SURFACED_REASON, done * dt_s)
        if status != kernel.OK:
            raise SimulationError(diverged_message(status, done * dt_s, y))
        if progress is not None:
            progress(done / n_steps)
    return RunOutcome(rows, None, n_steps * dt_s)


def diverged_message(status: int, t_s: float, y: FloatArray) -> str:
    """'simulation diverged at t = … s: why; state: …' with the state in the units of the outputs.

    Parameters
    ----------
    status : int
        The kernel's divergence code (``kernel.NOT_FINITE``, ``TOO_FAST``, …).
    t_s : float
        Simulated time of the divergence [s].
    y : (12,) float array
        The diverged state u, v, w [m/s], p, q, r [rad/s], x, y, z [m], φ, θ, ψ [rad].

    Returns
    -------
    str
        The message, speeds in m/s, rates in deg/s, positions in m and angles in deg.
    """
    names = ("u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi")
    units = ("m/s",) * 3 + ("deg/s",) * 3 + ("m",) * 3 + ("deg",) * 3
    values = [float(v) if i < 3 or 6 <= i < 9 else math.degrees(float(v)) for i, v in enumerate(y)]
    state = ", ".join(f"{n} = {v:.4g} {u}" for n, v, u in zip(names, values, units, strict=True))
    return f"simulation diverged at t = {t_s:.6g} s: {REASONS.get(status, 'unknown')}; state: {state}"
