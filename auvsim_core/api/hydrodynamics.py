"""The facade's derivative stage: a design's derivative set, its tables, and the stability it gives."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from auvsim_core.design import Design
    from auvsim_core.hydro.derivatives import Derivatives
    from auvsim_core.stability import Stability


def derivatives(design: Design) -> Derivatives:
    """The full derivative set of ``design`` (strip theory, the design's method, overrides applied).

    Parameters
    ----------
    design : Design
        A validated design.

    Returns
    -------
    Derivatives
        Every SNAME derivative, dimensional SI totals, with its parts, the added-mass matrix, the
        mass properties and the propeller's trim.

    Examples
    --------
    >>> from auvsim_core.api import library, load_design
    >>> result = derivatives(load_design(library.load("designs", "fig5-myring")))
    >>> print(f"Xuu = {result.values['Xuu']:.3f} kg/m")
    Xuu = -2.365 kg/m
    """
    from auvsim_core.hydro.derivatives import estimate_derivatives

    return estimate_derivatives(design)


def model_version() -> int:
    """The version of the estimation model: a derivative table stored under another one is stale.

    Returns
    -------
    int
        ``auvsim_core.hydro.derivatives.MODEL_VERSION``, also the ``model_version`` of every JSON table.
    """
    from auvsim_core.hydro.derivatives import MODEL_VERSION

    return MODEL_VERSION


def table_model_version(json_text: str) -> int | None:
    """The model version that a JSON derivative table (:func:`derivatives_table`) was computed by.

    Parameters
    ----------
    json_text : str
        The table as ``derivatives_table(result, "json")`` wrote it.

    Returns
    -------
    int or None
        Its ``model_version``; None for a table written before the model stated its version.

    Examples
    --------
    >>> from auvsim_core.api import library, load_design
    >>> table = derivatives_table(derivatives(load_design(library.load("designs", "fig5-myring"))), "json")
    >>> table_model_version(table) == model_version()
    True
    >>> table_model_version('{"design": "older"}') is None
    True
    """
    import json

    version = json.loads(json_text).get("model_version")
    return version if isinstance(version, int) else None


def derivatives_table(result: Derivatives, fmt: str) -> str:
    """A derivative set as ``json``, ``txt`` or ``csv`` text.

    Parameters
    ----------
    result : Derivatives
        The set (:func:`derivatives`).
    fmt : str
        ``json``, ``txt`` or ``csv``.

    Returns
    -------
    str
        The text, every derivative with its unit.
    """
    from auvsim_core.api.formats import formatted

    return formatted(result, fmt)


def stability(design: Design, speed_m_s: float = 1.0) -> Stability:
    """Open-loop stability of the straight level run of ``design``.

    The linearised sway–yaw and heave–pitch models, their eigenvalues, the stability indices, the
    neutral points and a verdict per plane (``auvsim_core/stability/``, docs/stability.md).

    Parameters
    ----------
    design : Design
        A validated design.
    speed_m_s : float
        Speed of the straight run [m/s], in (0, 20].

    Returns
    -------
    Stability
        The ``horizontal`` and ``vertical`` planes, each with its roots, indices and verdict.

    Raises
    ------
    DesignError
        A speed outside (0, 20] m/s.

    Examples
    --------
    >>> from auvsim_core.api import library, load_design
    >>> result = stability(load_design(library.load("designs", "fig5-myring")), speed_m_s=1.0)
    >>> len(result.horizontal.eigenvalues), len(result.vertical.eigenvalues)
    (2, 3)
    """
    from auvsim_core.stability import stability as analyse

    return analyse(derivatives(design), design, speed_m_s)
