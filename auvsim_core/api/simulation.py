"""The facade's simulation stage: a scenario document validated, run and measured.

:func:`simulate` is ``simulation.measure``: the run and its metrics as one
:class:`SimulationResult` (the same composition a study's point uses); the compiled simulator is
loaded when it is first called, so that reading a scenario does not load it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from auvsim_core.simulation.result import SimulationResult  # numpy only

if TYPE_CHECKING:
    from auvsim_core.maneuvers.scenario import Scenario


def merge_patch(target: Any, patch: Any) -> Any:
    """JSON Merge Patch (RFC 7396) of a document, as scenarios apply ``design_patch``.

    Parameters
    ----------
    target : JSON value
        The document patched (not modified).
    patch : JSON value
        The patch: an object's members replace, a null member removes, anything else replaces.

    Returns
    -------
    JSON value
        The patched document.
    """
    from auvsim_core.maneuvers.scenario import merge_patch as merge

    return merge(target, patch)


def parse_scenario(doc: Any) -> Scenario:
    """Validate a scenario document (its design included).

    Parameters
    ----------
    doc : dict
        The scenario document (JSON): ``design`` (a document or a shipped name), ``maneuver``,
        speeds, times, current, integrator.

    Returns
    -------
    Scenario
        The validated scenario, with its number of steps.

    Raises
    ------
    DesignError
        A field of the scenario or of its design is missing or out of range.

    Examples
    --------
    >>> doc = {"design": "fig5-myring", "maneuver": {"type": "turning"}, "duration_s": 30}
    >>> scenario = parse_scenario(doc)
    >>> scenario.name, scenario.n_steps
    ('fig5-myring-turning', 3000)
    """
    from auvsim_core.maneuvers.scenario import parse_scenario as parse

    return parse(doc)


def simulate(
    scenario: Scenario,
    progress: Callable[[float], None] | None = None,
    should_cancel: Callable[[], bool] | None = None,
) -> SimulationResult:
    """Run ``scenario`` and measure its maneuver: the run, then its metrics.

    Parameters
    ----------
    scenario : Scenario
        A validated scenario (:func:`parse_scenario`).
    progress : callable or None
        Told the fraction done [-], ``progress(fraction)``, about every 1 % of the run.
    should_cancel : callable or None
        Asked as often; returning True stops the run with SimulationCancelled.

    Returns
    -------
    SimulationResult
        The trajectory, the metrics, the model's numbers and how the run ended.

    Raises
    ------
    SimulationError
        The state diverged (the message names the time and the state).
    SimulationCancelled
        ``should_cancel()`` returned True.

    Examples
    --------
    >>> doc = {"design": "fig5-myring", "maneuver": {"type": "turning"}, "duration_s": 30}
    >>> scenario = parse_scenario(doc)
    >>> result = simulate(scenario)
    >>> len(result.trajectory), result.stop_reason
    (3001, None)
    >>> print(f"advance {result.metrics['advance_m']:.2f} m")
    advance 8.02 m
    """
    from auvsim_core.simulation.measure import measure

    return measure(scenario, progress=progress, should_cancel=should_cancel)


def maneuvers() -> list[dict[str, Any]]:
    """The maneuver catalog: each registered maneuver with its settings, metrics and duration.

    Returns
    -------
    list of dict
        One document per maneuver (``straight``, ``turning``, …): ``type``, ``title``,
        ``reference``, ``duration_s``, ``settings`` (name, kind, label, unit, default, range),
        ``metrics`` and ``sensitivity_metrics``.

    Examples
    --------
    >>> turning = next(m for m in maneuvers() if m["type"] == "turning")
    >>> [(s["name"], s["unit"], s["default"]) for s in turning["settings"]][:2]
    [('rudder_deg', 'deg', 15.0), ('start_s', 's', 5.0)]
    """
    from auvsim_core.maneuvers.catalog import catalog

    return catalog()


def scenario_settings() -> dict[str, list[dict[str, Any]]]:
    """The scenario's own settings and its current's, as their declarations give them.

    Returns
    -------
    dict of str to list of dict
        ``settings`` (``duration_s``, ``dt_s``, ``integrator``, …), ``current`` (a constant
        current's ``speed_m_s`` and ``direction_deg``) and ``profile`` (the columns of a point of a
        current's depth profile), each setting's name, kind, label, unit, default (or the rule of
        one), range and choices, as ``GET /catalog/maneuvers`` gives a maneuver's.

    Examples
    --------
    >>> found = scenario_settings()
    >>> [(s["name"], s["default"]) for s in found["current"]]
    [('speed_m_s', 0.0), ('direction_deg', 0.0)]
    """
    from auvsim_core.maneuvers.scenario import CURRENT, PROFILE, SETTINGS

    return {
        "settings": [s.to_dict() for s in SETTINGS.values()],
        "current": [c.to_dict() for c in CURRENT],
        "profile": [c.to_dict() for c in PROFILE],
    }


def scenario_schemas(design_ref: str, ref: str = "#/components/schemas/") -> dict[str, dict[str, Any]]:
    """The scenario document's JSON Schemas, from the declarations its reader reads by.

    Parameters
    ----------
    design_ref : str
        The reference of the design document's schema, for an inline ``design``.
    ref : str
        The prefix of the references between the schemas.

    Returns
    -------
    dict of str to dict
        ``Scenario``, ``Maneuver`` (the union of the maneuvers, discriminated by ``type``), one
        ``Maneuver<Type>`` per maneuver, ``Gains``, ``Current``, ``CurrentProfilePoint``.
    """
    from auvsim_core.maneuvers.schema import scenario_schemas as schemas

    return schemas(design_ref, ref)


def warm_up() -> float:
    """Load (or, the first time after an install, compile) the simulator's kernels.

    numba caches the compiled kernels on disk (``cache=True``): the first call after an install,
    or after an edit of the kernel's files, compiles (about 10 s of CPU); later processes load
    them in well under a second. :func:`kernel_cache` tells which happened.

    Returns
    -------
    float
        The seconds it took [s].
    """
    import time

    began = time.perf_counter()
    simulate(parse_scenario({"design": "fig5-myring", "maneuver": {"type": "straight"}, "duration_s": 0.05}))
    return time.perf_counter() - began


@dataclass(frozen=True)
class KernelCache:
    """Where the simulator's compiled kernel lives, and whether this process compiled it.

    Parameters
    ----------
    path : str
        numba's cache folder for the kernel.
    compiled : bool
        True when this process compiled the kernel (after :func:`warm_up` or a run) instead of
        loading it from ``path``.
    """

    path: str
    compiled: bool


def kernel_cache() -> KernelCache:
    """The simulator kernel's cache folder, and whether this process compiled the kernel.

    Returns
    -------
    KernelCache
        Read after :func:`warm_up`: ``compiled`` is False when the cache made at install (``make
        install``, the image's build) was the one used.
    """
    from auvsim_core.dynamics import kernel

    return KernelCache(path=kernel.CACHE_PATH, compiled=kernel.compiled_in_process())
