"""A run and its metrics: the one place where they are composed (``api.simulate``, a study's point)."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from auvsim_core.metrics import compute_metrics
from auvsim_core.simulation.result import SimulationResult

if TYPE_CHECKING:
    from auvsim_core.dynamics.model import VehicleModel
    from auvsim_core.maneuvers.scenario import Scenario


def measure(
    scenario: Scenario,
    *,
    model: VehicleModel | None = None,
    progress: Callable[[float], None] | None = None,
    should_cancel: Callable[[], bool] | None = None,
) -> SimulationResult:
    """Run ``scenario`` and measure its maneuver.

    Parameters
    ----------
    scenario : Scenario
        A validated scenario (``maneuvers.scenario.parse_scenario``).
    model : VehicleModel or None
        The vehicle model, if already made (a study's design cache); None: made from the design.
    progress : callable or None
        Told the fraction done [-] about every 1 % of the run.
    should_cancel : callable or None
        Asked as often; True stops the run with SimulationCancelled.

    Returns
    -------
    SimulationResult
        The run and its metrics (which read only the columns they need; the whole trajectory is
        built when it is first read).
    """
    from auvsim_core.simulation.runner import run  # the compiled simulator, loaded when first run

    done = run(scenario, progress=progress, should_cancel=should_cancel, model=model)
    return SimulationResult(done, compute_metrics(done))
