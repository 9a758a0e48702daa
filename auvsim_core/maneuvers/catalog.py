"""The maneuvers: each one's class by its ``maneuver.type``, and the catalog entry it declares.

A maneuver is one file (its class, ``maneuvers/base.py``) and one line here. The scenario reader
(``maneuvers/scenario.py``), the metrics (``metrics.compute_metrics``), the studies' metric names
(``explore/reading.py``), ``GET /catalog/maneuvers`` (the GUI's form) and the scenario's JSON
Schema read this registry; :func:`register` adds one at run time: the modules named in
``AUVSIM_PLUGINS`` (comma-separated) are imported when this registry is, in every process (the
CLI, the service, its workers), so that a maneuver of one's own is one file that calls it.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from auvsim_core.maneuvers.base import Maneuver
from auvsim_core.maneuvers.depth_change import DepthChange
from auvsim_core.maneuvers.helical import Helical
from auvsim_core.maneuvers.schedule import Schedule
from auvsim_core.maneuvers.straight import Straight
from auvsim_core.maneuvers.turning import Turning
from auvsim_core.maneuvers.zigzag import Zigzag
from auvsim_core.metrics import RUN_METRICS, STOP_METRICS
from auvsim_core.metrics.common import label_of, unit_of
from auvsim_core.validate import Field

MANEUVERS: dict[str, type[Maneuver]] = {
    m.kind: m for m in (Straight, Turning, DepthChange, Helical, Zigzag, Schedule)
}
"""Each maneuver's class by its ``maneuver.type``, in the catalog's order."""


def register(maneuver_type: type[Maneuver]) -> type[Maneuver]:
    """Add a maneuver to the registry (usable as a class decorator).

    Parameters
    ----------
    maneuver_type : type of Maneuver
        The maneuver's class; its ``kind`` must be new.

    Returns
    -------
    type of Maneuver
        The class, unchanged.

    Raises
    ------
    ValueError
        Another maneuver has that ``kind``.
    """
    if maneuver_type.kind in MANEUVERS:
        raise ValueError(f"a maneuver of type {maneuver_type.kind!r} is registered already")
    MANEUVERS[maneuver_type.kind] = maneuver_type
    return maneuver_type


def metric_names(kind: str) -> tuple[str, ...]:
    """Every metric a run of the ``kind`` maneuver may have, before any run.

    Which ones a run has depends on its scenario (a depth schedule's return, a run that stops
    early); tests/test_explore_study.py checks the names against runs of every shipped scenario.

    Parameters
    ----------
    kind : str
        A registered ``maneuver.type``.

    Returns
    -------
    tuple of str
        Every run's metrics, the maneuver's own, and those of a run that stopped early.
    """
    return tuple(dict.fromkeys((*RUN_METRICS, *MANEUVERS[kind].METRICS, *STOP_METRICS)))


@dataclass(frozen=True)
class ManeuverEntry:
    """One maneuver as the catalog serves it.

    Parameters
    ----------
    kind : str
        ``maneuver.type`` in the scenario document.
    title : str
        The maneuver in a few words.
    reference : str
        Where it is defined.
    duration_s : float
        A run long enough to measure it [s].
    settings : tuple of Field
        What its ``maneuver`` object may give, with defaults, units and ranges.
    metrics : tuple of str
        Every metric its runs may have (:func:`metric_names`).
    sensitivity_metrics : tuple of str
        The metrics a sensitivity study reads when it names none.
    """

    kind: str
    title: str
    reference: str
    duration_s: float
    settings: tuple[Field, ...]
    metrics: tuple[str, ...]
    sensitivity_metrics: tuple[str, ...]

    @classmethod
    def of(cls, maneuver_type: type[Maneuver]) -> ManeuverEntry:
        """The catalog entry that a maneuver's class declares.

        Parameters
        ----------
        maneuver_type : type of Maneuver
            The maneuver's class.

        Returns
        -------
        ManeuverEntry
            Its type, title, reference, duration, settings and metrics.
        """
        return cls(
            maneuver_type.kind,
            maneuver_type.TITLE,
            maneuver_type.REFERENCE,
            maneuver_type.DURATION_S,
            maneuver_type.settings(),
            metric_names(maneuver_type.kind),
            maneuver_type.SENSITIVITY_METRICS,
        )

    def to_dict(self) -> dict[str, Any]:
        """The JSON of ``GET /catalog/maneuvers`` for this maneuver.

        Returns
        -------
        dict of str to object
            The fields above, the settings as objects, and each metric's unit and label
            (``metric_units``, ``metric_labels``: :func:`~auvsim_core.metrics.common.unit_of`, its name
            without that suffix).
        """
        return {
            "type": self.kind,
            "title": self.title,
            "reference": self.reference,
            "duration_s": self.duration_s,
            "settings": [s.to_dict() for s in self.settings],
            "metrics": list(self.metrics),
            "metric_units": {name: unit_of(name) for name in self.metrics},
            "metric_labels": {name: label_of(name) for name in self.metrics},
            "sensitivity_metrics": list(self.sensitivity_metrics),
        }


def catalog() -> list[dict[str, Any]]:
    """The maneuver catalog: every registered maneuver's entry, in order.

    Returns
    -------
    list of dict
        One :meth:`ManeuverEntry.to_dict` per maneuver.
    """
    return [ManeuverEntry.of(m).to_dict() for m in MANEUVERS.values()]


PLUGINS_ENV = "AUVSIM_PLUGINS"
"""The environment variable naming the modules to import when the registry loads."""


def load_plugins(env: Mapping[str, str] = os.environ) -> list[str]:
    """Import the modules named in ``AUVSIM_PLUGINS``: each registers what it adds.

    Parameters
    ----------
    env : mapping
        The environment (``os.environ``).

    Returns
    -------
    list of str
        The modules imported, in order.
    """
    names = [name.strip() for name in env.get(PLUGINS_ENV, "").split(",") if name.strip()]
    for name in names:
        importlib.import_module(name)
    return names


load_plugins()
