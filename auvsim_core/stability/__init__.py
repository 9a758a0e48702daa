"""Open-loop stability of the straight level run: ``stability(derivatives, design, speed_m_s) -> Stability``.

The simulator's model linearised about the straight level run at speed U, one linear model per plane
(``linear.py``: the matrices, and the model in words), the roots of each and what they say
(``roots.py``, ``plane.py``: the criteria and the verdict), and the result of both planes
(``result.py``: :class:`Stability`, its JSON and text); docs/stability.md.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from auvsim_core.design import MAX_SPEED_M_S
from auvsim_core.errors import DesignError
from auvsim_core.stability.linear import MODEL_TEXT, linear_planes
from auvsim_core.stability.plane import PlaneStability
from auvsim_core.stability.result import Stability
from auvsim_core.stability.roots import ZERO_ROOT_TOLERANCE

if TYPE_CHECKING:
    from auvsim_core.design import Design
    from auvsim_core.hydro.derivatives import Derivatives

__all__ = [
    "MIN_SPEED_M_S",
    "MODEL_TEXT",
    "ZERO_ROOT_TOLERANCE",
    "PlaneStability",
    "Stability",
    "stability",
]

MIN_SPEED_M_S = 0.01
"""Smallest speed accepted [m/s]: the roots scale with U, and a subnormal U overflows the indices."""


def stability(derivatives: Derivatives, design: Design, speed_m_s: float = 1.0) -> Stability:
    """Eigenvalues, indices, neutral points and verdicts of the straight level run at ``speed_m_s``.

    The linear models and their sources: :func:`~auvsim_core.stability.linear.linear_planes`.

    Parameters
    ----------
    derivatives : Derivatives
        The design's derivative set (``estimate_derivatives(design)``).
    design : Design
        The design (name, fluid density).
    speed_m_s : float
        Speed U of the straight run, 0.01 ≤ U ≤ 20 [m/s].

    Returns
    -------
    Stability
        With ``horizontal`` and ``vertical`` :class:`PlaneStability`.

    Raises
    ------
    DesignError
        ``speed_m_s`` not a finite number in [0.01, 20].

    Examples
    --------
    >>> from auvsim_core import library
    >>> from auvsim_core.design import parse_design
    >>> from auvsim_core.hydro.derivatives import estimate_derivatives
    >>> design = parse_design(library.load("designs", "fig5-myring"))
    >>> result = stability(estimate_derivatives(design), design, speed_m_s=1.0)
    >>> sorted(result.to_dict())[:3]
    ['derivatives_speed_m_s', 'design', 'horizontal']
    >>> len(result.horizontal.eigenvalues), len(result.vertical.eigenvalues)
    (2, 3)
    """
    u = _checked_speed(speed_m_s)
    horizontal, vertical = linear_planes(derivatives, u, design.fluid.density_kg_m3)
    return Stability(
        design_name=design.name,
        method=derivatives.method,
        speed_m_s=u,
        derivatives_speed_m_s=derivatives.speed_m_s,
        horizontal=horizontal,
        vertical=vertical,
        user_given=tuple(sorted(derivatives.user_given)),
    )


def _checked_speed(speed_m_s: float) -> float:
    allowed = f"a number in [{MIN_SPEED_M_S:g}, {MAX_SPEED_M_S:g}] m/s"
    try:
        u = float(speed_m_s)
    except (TypeError, ValueError):
        raise DesignError("speed_m_s", speed_m_s, allowed) from None
    if not (math.isfinite(u) and MIN_SPEED_M_S <= u <= MAX_SPEED_M_S):
        raise DesignError("speed_m_s", speed_m_s, allowed)
    return u
