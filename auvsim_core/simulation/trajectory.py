"""The simulation's value object: a time history as a table of named columns with their units.

Every column name carries its unit (``u_m_s``, ``psi_deg``); :data:`COLUMNS` are those of a
simulated run. The file formats of a trajectory (the paper's .txt, CSV, JSON, npz) are in
``auvsim_core/export/trajectory.py``. numpy only: reading a trajectory does not load the simulator.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

# (name, unit, description) of every output column of a run (the paper's .txt output table)
COLUMNS: tuple[tuple[str, str, str], ...] = (
    ("t_s", "s", "time"),
    ("x_m", "m", "north position of the CB"),
    ("y_m", "m", "east position of the CB"),
    ("z_m", "m", "depth of the CB (down positive)"),
    ("phi_deg", "deg", "roll angle"),
    ("theta_deg", "deg", "pitch angle (nose up positive)"),
    ("psi_deg", "deg", "heading, continuous (not wrapped)"),
    ("u_m_s", "m/s", "surge velocity (body, over ground)"),
    ("v_m_s", "m/s", "sway velocity (body, over ground)"),
    ("w_m_s", "m/s", "heave velocity (body, over ground)"),
    ("p_deg_s", "deg/s", "roll rate"),
    ("q_deg_s", "deg/s", "pitch rate"),
    ("r_deg_s", "deg/s", "yaw rate"),
    ("speed_m_s", "m/s", "speed over ground U = |(u, v, w)|"),
    ("speed_water_m_s", "m/s", "speed through the water |(u_r, v_r, w_r)|"),
    ("x_water_m", "m", "north position relative to the water (x less the current's drift)"),
    ("y_water_m", "m", "east position relative to the water (y less the current's drift)"),
    ("drift_deg", "deg", "drift (sideslip) angle beta = atan2(v_r, u_r)"),
    ("attack_deg", "deg", "angle of attack alpha = atan2(w_r, u_r)"),
    ("rudder_cmd_deg", "deg", "commanded rudder angle"),
    ("rudder_deg", "deg", "rudder angle after saturation and rate limit"),
    ("rudder_eff_deg", "deg", "effective rudder angle of attack (paper Eq. 28-29)"),
    ("stern_cmd_deg", "deg", "commanded stern-plane angle"),
    ("stern_deg", "deg", "stern-plane angle after saturation and rate limit"),
    ("stern_eff_deg", "deg", "effective stern-plane angle of attack (paper Eq. 28-29)"),
    ("propeller_rpm", "rpm", "propeller rate"),
    ("thrust_n", "N", "net propeller thrust"),
)
COLUMN_NAMES = tuple(c[0] for c in COLUMNS)
PLOTTED = tuple(name for name in COLUMN_NAMES if name != "propeller_rpm")  # the rpm is held constant


class Columns(Protocol):
    """A run's columns by name, as the metrics read them: a :class:`Trajectory`, or a run's
    columns computed from its kernel rows as they are read (``simulation.runner.RunColumns``)."""

    def __len__(self) -> int: ...

    def __getitem__(self, name: str) -> FloatArray: ...


@dataclass(frozen=True, eq=False)
class Trajectory:
    """Rows of a run: one float column per quantity, each named with its unit.

    Parameters
    ----------
    columns : tuple of str
        Column names with their unit suffix (``t_s``, ``x_m``, …).
    units : tuple of str
        The unit of each column (``s``, ``m``, ``deg/s``, …).
    descriptions : tuple of str
        What each column is.
    data : (n, k) float array
        The rows, one column per name.
    meta : dict
        JSON-able facts about the run (scenario name, maneuver, conventions, stop reason, …).
    """

    columns: tuple[str, ...]
    units: tuple[str, ...]
    descriptions: tuple[str, ...]
    data: FloatArray
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        k = len(self.columns)
        if (
            len(self.units) != k
            or len(self.descriptions) != k
            or self.data.ndim != 2
            or self.data.shape[1] != k
        ):
            raise ValueError("columns, units, descriptions and data must agree in the number of columns")

    def __len__(self) -> int:
        return int(self.data.shape[0])

    def __getitem__(self, name: str) -> FloatArray:
        """The column ``name`` (e.g. ``traj["psi_deg"]``); KeyError naming the columns if none."""
        try:
            return self.data[:, self.columns.index(name)]
        except ValueError:
            raise KeyError(f"no column {name!r}; columns: {', '.join(self.columns)}") from None

    def downsample_indices(self, max_points: int) -> NDArray[np.int64]:
        """Row indices evenly spread over the run, first and last included.

        Parameters
        ----------
        max_points : int
            The most indices to return (at least 2 once the run is longer).

        Returns
        -------
        (m,) int array
            Increasing row indices, ``m <= max(2, max_points)``; every row when there are no more
            than ``max_points``.
        """
        n = len(self)
        if n <= max_points:
            return np.arange(n)
        return np.unique(np.linspace(0, n - 1, max(2, max_points)).round().astype(np.int64))


def plot_data(traj: Trajectory, max_points: int = 2000) -> dict[str, Any]:
    """The series the paper's figures draw, downsampled (JSON-able).

    Works on a stored trajectory too (``api.load_trajectory``), without rerunning.

    Parameters
    ----------
    traj : Trajectory
        A run with the columns of :data:`COLUMNS`.
    max_points : int
        The most rows to keep (evenly spread, first and last included).

    Returns
    -------
    dict
        ``n_points``, ``maneuver`` (its type, or None), ``units`` and ``series`` (a list per
        column of :data:`PLOTTED`).
    """
    idx = traj.downsample_indices(max_points)
    units = dict(zip(traj.columns, traj.units, strict=True))
    maneuver = traj.meta.get("maneuver", {})
    return {
        "n_points": int(idx.size),
        "maneuver": maneuver.get("type") if isinstance(maneuver, dict) else None,
        "units": {name: units[name] for name in PLOTTED},
        "series": {name: traj[name][idx].tolist() for name in PLOTTED},
    }
