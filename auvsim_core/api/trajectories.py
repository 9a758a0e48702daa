"""The facade's export stage: a trajectory's files (the paper's table, CSV, JSON, npz) and figures."""

from __future__ import annotations

from typing import Any

from auvsim_core.simulation.trajectory import COLUMNS, Trajectory  # numpy only


def trajectory_columns() -> list[dict[str, Any]]:
    """Every column of a simulated run's trajectory (``GET /catalog/trajectory-columns``), as
    :data:`~auvsim_core.simulation.trajectory.COLUMNS` declares it.

    Returns
    -------
    list of dict
        Each column's ``name``, ``unit`` and ``description``, in the trajectory's order.

    Examples
    --------
    >>> [(c["name"], c["unit"]) for c in trajectory_columns()][:3]
    [('t_s', 's'), ('x_m', 'm'), ('y_m', 'm')]
    """
    return [{"name": name, "unit": unit, "description": text} for name, unit, text in COLUMNS]


def read_trajectory_text(text: str) -> Trajectory:
    """A trajectory from the paper's ``.txt`` table as ``auvsim simulate`` writes it.

    Parameters
    ----------
    text : str
        The table: the ``#`` header naming every column and unit, then the rows.

    Returns
    -------
    Trajectory
        Its columns, units, descriptions, rows and meta.

    Raises
    ------
    ValueError
        The text is not such a table.
    """
    from auvsim_core.export.trajectory import from_txt

    return from_txt(text)


def trajectory_text(trajectory: Trajectory, fmt: str) -> str:
    """``trajectory`` as the paper's ``txt`` table, ``csv`` or column-oriented ``json``.

    Parameters
    ----------
    trajectory : Trajectory
        A run's trajectory (``SimulationResult.trajectory``).
    fmt : str
        ``txt``, ``csv`` or ``json``.

    Returns
    -------
    str
        The text; a trajectory without rows gives its header alone (txt, csv) or a document with
        empty columns (json).
    """
    from auvsim_core.api.formats import formatted

    return formatted(trajectory, fmt)


def trajectory_npz(trajectory: Trajectory) -> bytes:
    """``trajectory`` in its compact, lossless form (compressed npz), read back by :func:`load_trajectory`.

    Parameters
    ----------
    trajectory : Trajectory
        A run's trajectory.

    Returns
    -------
    bytes
        The npz file's bytes.
    """
    from auvsim_core.export.trajectory import to_npz_bytes

    return to_npz_bytes(trajectory)


def load_trajectory(blob: bytes) -> Trajectory:
    """A trajectory stored in its compact form (:func:`trajectory_npz`), bit for bit.

    Parameters
    ----------
    blob : bytes
        The npz file's bytes.

    Returns
    -------
    Trajectory
        The trajectory as it was stored.
    """
    from auvsim_core.export.trajectory import from_npz_bytes

    return from_npz_bytes(blob)


def plot_trajectory(trajectory: Trajectory, out: str, title: str | None = None) -> None:
    """The paper's figure panels of ``trajectory``, written to an image file.

    Parameters
    ----------
    trajectory : Trajectory
        A run's trajectory (or one read back with :func:`read_trajectory_text`).
    out : str
        The image file; its suffix gives the format (``.png``, ``.svg``, ``.pdf``).
    title : str or None
        The figure's title (None: the scenario, maneuver and design of the trajectory's meta).
    """
    from auvsim_core.plot import plot_trajectory as plot

    plot(trajectory, out, title)
