"""The one result of a simulation: the run (its trajectory on demand) with its metrics.

``simulation.measure.measure`` makes it, the one place where a run and its metrics are composed: the facade's
``api.simulate`` and a study's point (``explore.evaluate``) both call it. This module imports
numpy alone (the run's and the metrics' types are named for the annotations only), so that the
facade can name the class without loading the compiled simulator.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from auvsim_core.simulation.trajectory import Trajectory, plot_data  # numpy only

if TYPE_CHECKING:
    import pandas as pd

    from auvsim_core.maneuvers.scenario import Scenario
    from auvsim_core.metrics.common import Metrics
    from auvsim_core.simulation.runner import Run


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """A finished simulation: what ran, its trajectory (built when first read), its metrics and
    how it ended.

    Parameters
    ----------
    run : Run
        The run (``simulation.runner.run``): the scenario, the kernel's rows as columns, the
        model's numbers, the stop reason.
    metrics : Metrics
        Maneuver metrics (snake case with units; null with a reason when undefined).
    """

    run: Run
    metrics: Metrics

    @property
    def scenario(self) -> Scenario:
        """The input."""
        return self.run.scenario

    @property
    def trajectory(self) -> Trajectory:
        """One row per kept step (columns of ``simulation.trajectory.COLUMNS``), built at the first
        read: a study's point that keeps no trajectory never builds it."""
        return self.run.trajectory

    @property
    def model(self) -> dict[str, Any]:
        """The vehicle model's numbers (``VehicleModel.summary()``) and the trim."""
        return self.run.model

    @property
    def elapsed_s(self) -> float:
        """Wall time of the run [s]."""
        return self.run.elapsed_s

    @property
    def stop_reason(self) -> str | None:
        """Why the run ended before ``duration_s`` (None: it did not)."""
        return self.run.stop_reason

    @property
    def stop_time_s(self) -> float:
        """Simulated time at the end [s]."""
        return self.run.stop_time_s

    @property
    def settings(self) -> dict[str, Any]:
        """The model's switches in force: ``hydro`` (the design's), ``cross_flow`` (per plane,
        ``integrated`` or ``split``) and ``cross_flow_notes``, as the trajectory's metadata says."""
        meta = self.run.columns.meta
        return {key: meta[key] for key in ("hydro", "cross_flow", "cross_flow_notes")}

    def plot_data(self, max_points: int = 2000) -> dict[str, Any]:
        """Every plotted series of the trajectory, downsampled (JSON-able).

        Parameters
        ----------
        max_points : int
            The most rows to keep (evenly spread, first and last included).

        Returns
        -------
        dict
            ``n_points``, ``maneuver``, ``units`` and ``series`` (``simulation.trajectory.plot_data``).
        """
        return plot_data(self.trajectory, max_points)

    def to_pandas(self) -> pd.DataFrame:
        """The trajectory as a pandas DataFrame, one column per quantity (its name carries its unit),
        the metadata and the metrics in ``attrs``.

        Returns
        -------
        pandas.DataFrame
            The rows of :attr:`trajectory`; ``attrs["meta"]`` and ``attrs["metrics"]``.

        Raises
        ------
        ImportError
            pandas is not installed (it is not a dependency of the core: ``pip install pandas``).
        """
        try:
            import pandas as pd
        except ImportError as exc:  # pragma: no cover - pandas comes with the test and bem extras
            raise ImportError("SimulationResult.to_pandas needs pandas: pip install pandas") from exc
        traj = self.trajectory
        frame = pd.DataFrame(traj.data, columns=list(traj.columns))
        frame.attrs["meta"] = traj.meta
        frame.attrs["metrics"] = dict(self.metrics)
        return frame

    def to_dict(self) -> dict[str, Any]:
        """Metrics, model, scenario and timing as JSON (not the rows: see ``trajectory``).

        Returns
        -------
        dict
            ``scenario``, ``metrics``, ``model``, ``n_rows``, ``elapsed_s``, ``stop_reason``,
            ``stop_time_s``.
        """
        return {
            "scenario": self.scenario.to_dict(),
            "metrics": self.metrics,
            "model": self.model,
            "n_rows": len(self.run.columns),
            "elapsed_s": self.elapsed_s,
            "stop_reason": self.stop_reason,
            "stop_time_s": self.stop_time_s,
        }
