"""The facade's simulator exports: a design written for gz-sim and the other simulators, and their catalog."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from auvsim_core.export.simulators.file import Export

if TYPE_CHECKING:
    from auvsim_core.design import Design

__all__ = ["Export", "export_design", "export_targets"]


def export_targets() -> list[dict[str, Any]]:
    """The simulator export targets (``GET /catalog/export-targets``).

    Returns
    -------
    list of dict
        Each target's name, title, media type, extension, docs page and what it drops.

    Examples
    --------
    >>> [t["name"] for t in export_targets()][:2]
    ['gz-sim', 'gz-sim-legacy']
    """
    from auvsim_core.export.simulators.catalog import TARGETS

    return [t.to_dict() for t in TARGETS.values()]


def export_design(design: Design, target: str, speed_m_s: float | None = None) -> Export:
    """``design`` written for the simulator ``target`` (``export.simulators``).

    Parameters
    ----------
    design : Design
        A validated design.
    target : str
        A target's name (:func:`export_targets`).
    speed_m_s : float or None
        Straight-run speed of the trim and the speed-dependent terms [m/s]; None: the design's.

    Returns
    -------
    Export
        The file's text, its name and media type; its header names the design, the switches, the
        versions, and every dropped term with its share over the paper's 15° turn.

    Raises
    ------
    DesignError
        An unknown target or a speed out of range (the error names which and why).
    """
    from auvsim_core.export.simulators.catalog import export

    return export(design, target, speed_m_s)
