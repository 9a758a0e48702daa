"""Every result as the text a file or a terminal shows: one function, the writers of ``export/``.

The result objects are plain data (their ``to_dict()`` is their JSON); the writers of each kind sit
together in ``auvsim_core/export/``, one module a kind, and :func:`formatted` finds the writer of a
result by its type and the format asked for.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

Writer = Callable[..., str]


def _writers() -> dict[type, dict[str, Writer]]:
    """The writers of each kind of result, by format (imported when first asked for: a study's
    writers load explore, a trajectory's numpy only)."""
    from auvsim_core.explore.comparison import ComparisonTable
    from auvsim_core.explore.result import StudyResult
    from auvsim_core.explore.tornado import Tornado
    from auvsim_core.export import comparison, derivatives, geometry, stability, study, tornado, trajectory
    from auvsim_core.hull.geometry import Geometry
    from auvsim_core.hydro.derivatives import Derivatives
    from auvsim_core.simulation.trajectory import Trajectory
    from auvsim_core.stability.result import Stability

    return {
        Derivatives: {
            "txt": derivatives.derivatives_to_text,
            "csv": derivatives.derivatives_to_csv,
            "json": derivatives.derivatives_to_json,
        },
        Trajectory: {"txt": trajectory.to_txt, "csv": trajectory.to_csv, "json": trajectory.to_json},
        Stability: {"txt": stability.stability_to_text, "json": _json},
        Geometry: {"txt": geometry.geometry_to_text, "json": _json},
        StudyResult: {"csv": study.study_to_csv, "json": study.study_to_json},
        ComparisonTable: {
            "txt": comparison.comparison_to_text,
            "csv": comparison.comparison_to_csv,
            "json": _json,
        },
        Tornado: {"txt": tornado.tornado_to_text, "json": _json},
    }


def _json(result: Any) -> str:
    """``result.to_dict()`` as indented JSON; a NaN anywhere is a bug and raises ValueError."""
    return json.dumps(result.to_dict(), indent=2, allow_nan=False) + "\n"


def formatted(result: object, fmt: str, **options: Any) -> str:
    """``result`` as text in the format ``fmt``.

    Parameters
    ----------
    result : object
        A result of the core: ``Derivatives``, ``Trajectory``, ``Stability``, a hull's ``Geometry``,
        a ``StudyResult``, a ``ComparisonTable`` or a ``Tornado``.
    fmt : str
        ``txt``, ``csv`` or ``json``, as the kind has it.
    **options
        What the kind's writer takes besides: a study's CSV ``metrics`` (the columns kept), a
        tornado's ``top`` (the largest bars of each metric).

    Returns
    -------
    str
        The text, ending in a newline.

    Raises
    ------
    ValueError
        ``fmt`` is not one of the kind's formats (the message names them).
    TypeError
        ``result`` is not a result the core writes.

    Examples
    --------
    >>> from auvsim_core import api
    >>> design = api.load_design(api.library.load("designs", "fig5-myring"))
    >>> print(api.formatted(api.geometry(design), "txt").splitlines()[2])
    length_m                              1.6  m
    """
    for kind, by_format in _writers().items():
        if isinstance(result, kind):
            if fmt not in by_format:
                raise ValueError(f"format must be one of {', '.join(by_format)} for a {kind.__name__}")
            return by_format[fmt](result, **options)
    raise TypeError(f"no writer for a {type(result).__name__}")
