"""The scenario document: a design, a maneuver, the start condition, current and solver.

```json
{"design": "fig5-myring" | {...design document...},
 "maneuver": {"type": "turning", "rudder_deg": 15, "start_s": 5},
 "design_patch": {"mass": {"mass_kg": null}},   (optional, RFC 7396 merge patch of the design)
 "speed_m_s": 1.0, "initial_depth_m": 1.0, "initial_heading_deg": 0.0,
 "current": {"speed_m_s": 0.0, "direction_deg": 0.0},
 "duration_s": 250, "dt_s": 0.01, "output_every": 1,
 "integrator": "rk4",            (or "dopri5" with "rtol": 1e-8: adaptive within each dt_s)
 "cross_flow": "integrated"}     (or "split"; default: the design's hydro.cross_flow)
```
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from auvsim_core import library
from auvsim_core.control.plan import ControlPlan
from auvsim_core.design import CROSS_FLOW_MODELS, MAX_SPEED_M_S, Design, parse_design
from auvsim_core.dynamics.current import Current
from auvsim_core.dynamics.integrate import METHODS
from auvsim_core.errors import DesignError
from auvsim_core.maneuvers.base import Gains, Maneuver, parse_gains
from auvsim_core.maneuvers.catalog import MANEUVERS
from auvsim_core.maneuvers.setting import column
from auvsim_core.validate import Field, choice, join, known_keys, section, text

KEYS = (
    "name", "description", "design", "design_patch", "maneuver", "speed_m_s", "initial_depth_m",
    "initial_heading_deg", "current", "duration_s", "dt_s", "output_every", "integrator", "rtol",
    "cross_flow",
)  # fmt: skip
"""The keys of a scenario document (any other is refused: a typo would be ignored silently)."""
MAX_ROWS = 2_000_000
MAX_STEPS = 100_000_000


@dataclass(frozen=True)
class Scenario:
    """A validated scenario; the field defaults are the document's (:func:`parse_scenario`).

    Parameters
    ----------
    name : str
        Scenario name.
    design : Design
        The vehicle.
    maneuver : Maneuver
        What the fins do.
    gains : Gains
        Autopilot gains (used by the closed-loop channels).
    speed_m_s : float
        Initial speed through the water, trimmed by the propeller [m/s] (a document's default:
        the design's).
    cross_flow : str
        ``integrated`` (local cross flow along the hull) or ``split`` (Yvv v|v| + …) (a
        document's default: the design's ``hydro.cross_flow``).
    initial_depth_m : float
        Initial depth z, positive down [m] (a depth change's default: its first depth).
    initial_heading_deg : float
        Initial heading ψ [deg].
    current : Current
        The ocean current.
    duration_s : float
        Simulated time [s].
    dt_s : float
        Control step [s]: RK4's step, or the interval dopri5 takes adaptive substeps within.
    output_every : int
        Keep every k-th step in the trajectory.
    integrator : str
        ``rk4`` or ``dopri5`` (``dynamics.integrate.METHODS``).
    rtol : float
        dopri5's relative tolerance [-].
    document : dict
        The document as given.
    """

    name: str
    design: Design
    maneuver: Maneuver
    gains: Gains
    speed_m_s: float
    cross_flow: str
    initial_depth_m: float = 1.0
    initial_heading_deg: float = 0.0
    current: Current = field(default_factory=Current)
    duration_s: float = 250.0
    dt_s: float = 0.01
    output_every: int = 1
    integrator: str = "rk4"
    rtol: float = 1e-8
    document: dict[str, Any] = field(default_factory=dict, compare=False)

    @property
    def n_steps(self) -> int:
        """Number of control steps (duration / dt, rounded)."""
        return max(1, round(self.duration_s / self.dt_s))

    @property
    def n_rows(self) -> int:
        """Rows of the trajectory (t = 0 included)."""
        return self.n_steps // self.output_every + 1

    def plan(self) -> ControlPlan:
        """The maneuver's control plan at this scenario's start condition.

        Returns
        -------
        ControlPlan
            The fin laws, from the initial depth and heading.
        """
        return self.maneuver.plan(self.gains, self.initial_depth_m, math.radians(self.initial_heading_deg))

    def to_dict(self) -> dict[str, Any]:
        """The normalised scenario, defaults filled in (the design by its document).

        Returns
        -------
        dict
            A scenario document that :func:`parse_scenario` reads back to this scenario.
        """
        return {
            "name": self.name,
            "design": self.design.document,
            "maneuver": {**self.maneuver.to_dict(), "gains": self.gains.to_dict()},
            "speed_m_s": self.speed_m_s,
            "initial_depth_m": self.initial_depth_m,
            "initial_heading_deg": self.initial_heading_deg,
            "current": self.current.to_dict(),
            "duration_s": self.duration_s,
            "dt_s": self.dt_s,
            "output_every": self.output_every,
            "integrator": self.integrator,
            "rtol": self.rtol,
            "cross_flow": self.cross_flow,
        }


_STILL = Current()
SETTINGS: dict[str, Field] = {
    s.name: s
    for s in (
        Field("speed_m_s", "number", "m/s", "Speed through the water, trimmed by the propeller", None,
              default_rule="the design's speed_m_s", gt=0.0, le=MAX_SPEED_M_S),
        Field("initial_depth_m", "number", "m", "Initial depth, positive down", None,
              default_rule=f"a depth change's first depth, else {Scenario.initial_depth_m:g} m",
              ge=0.0, le=1e4),
        Field("initial_heading_deg", "number", "deg", "Initial heading", Scenario.initial_heading_deg,
              ge=-360.0, le=360.0),
        Field("duration_s", "number", "s", "Simulated time", Scenario.duration_s, gt=0.0, le=1e6),
        Field("dt_s", "number", "s", "Control step (RK4's step)", Scenario.dt_s, gt=0.0, le=1.0),
        Field("output_every", "integer", "-", "Keep every k-th step", Scenario.output_every,
              ge=1, le=1_000_000),
        Field("integrator", "choice", "-", "Integrator", Scenario.integrator, choices=tuple(METHODS)),
        Field("rtol", "number", "-", "dopri5's relative tolerance", Scenario.rtol, ge=1e-13, le=1e-2),
        Field("cross_flow", "choice", "-", "Cross-flow model", None,
              default_rule="the design's hydro.cross_flow", choices=CROSS_FLOW_MODELS),
    )
}  # fmt: skip
"""The scenario's own settings (beside its name, design, maneuver and current): what
:func:`parse_scenario` reads them by and the scenario's JSON Schema says of them."""
CURRENT: tuple[Field, ...] = (
    column("speed_m_s", "number", "Current speed", "m/s", default=_STILL.speed_m_s[0],
           ge=0.0, le=10.0),
    column("direction_deg", "number", "Towards, from north", "deg", default=_STILL.direction_deg[0],
           ge=-360.0, le=360.0),
)  # fmt: skip
"""A constant current's settings."""
PROFILE: tuple[Field, ...] = (
    column("depth_m", "number", "Depth", "m", ge=-1e4, le=1e5),
    column("speed_m_s", "number", "Current speed", "m/s", ge=0.0, le=10.0),
    CURRENT[1],
)
"""The settings of a point of a current's depth profile (depths increasing)."""
MAX_PROFILE_POINTS = 1000


def _read(doc: Mapping[str, Any], name: str, default: Any = None) -> Any:
    """The scenario's setting ``name`` (:data:`SETTINGS`), ``default`` when its default is a rule."""
    spec = SETTINGS[name]
    return spec.read(doc, default=spec.default if default is None else default)


def merge_patch(target: Any, patch: Any) -> Any:
    """JSON Merge Patch (RFC 7396): objects merge key by key, null deletes, anything else replaces.

    Parameters
    ----------
    target : Any
        The document patched (not changed: the result is a copy).
    patch : Any
        The patch.

    Returns
    -------
    Any
        The patched document.

    Examples
    --------
    >>> merge_patch({"a": 1, "b": {"c": 2, "d": 3}}, {"b": {"c": None, "e": 4}})
    {'a': 1, 'b': {'d': 3, 'e': 4}}
    """
    if not isinstance(patch, Mapping):
        return patch
    out = dict(target) if isinstance(target, Mapping) else {}
    for key, value in patch.items():
        if value is None:
            out.pop(key, None)
        else:
            out[key] = merge_patch(out.get(key), value)
    return out


def _design(doc: Mapping[str, Any]) -> Design:
    """``design``: a document or a shipped design's name, then ``design_patch`` (RFC 7396) applied."""
    value = doc.get("design")
    if isinstance(value, str):
        if value not in library.names("designs"):
            known = ", ".join(library.names("designs"))
            raise DesignError("design", value, f"a design object or a shipped design name ({known})")
        value = library.load("designs", value)
    if not isinstance(value, Mapping):
        raise DesignError("design", value, "a design object or the name of a shipped design")
    patch = doc.get("design_patch")
    if patch is not None:
        if not isinstance(patch, Mapping):
            raise DesignError("design_patch", patch, "an object (a JSON merge patch of the design)")
        value = merge_patch(value, patch)
    try:
        return parse_design(value)
    except DesignError as exc:  # name the field from the scenario's root
        raise exc.under("design.") from None


def parse_scenario(doc: Any) -> Scenario:
    """Validate a scenario document (module doc), every absent key at its default.

    Parameters
    ----------
    doc : Any
        The scenario document, JSON-like.

    Returns
    -------
    Scenario
        The validated scenario.

    Raises
    ------
    DesignError
        Naming the first bad field, its value and what is allowed.
    """
    if not isinstance(doc, Mapping):
        raise DesignError("scenario", type(doc).__name__, "a JSON object")
    known_keys(doc, KEYS)
    design = _design(doc)
    mdoc = section(doc, "maneuver")
    kind = choice(mdoc, "type", list(MANEUVERS), "maneuver")
    known_keys(mdoc, ("type", *MANEUVERS[kind].keys(), "gains"), "maneuver")
    maneuver = MANEUVERS[kind].from_document(mdoc, "maneuver", design)
    gains = parse_gains(mdoc, "maneuver")
    default_depth = maneuver.default_initial_depth_m()
    if default_depth is None:
        default_depth = Scenario.initial_depth_m
    dt = _read(doc, "dt_s")
    duration = _read(doc, "duration_s")
    every = _read(doc, "output_every")
    if not duration / dt <= MAX_STEPS + 0.5:  # bounded before rounding: a subnormal dt_s gives inf
        raise DesignError("dt_s", dt, f"large enough that duration_s / dt_s <= {MAX_STEPS:.0e} steps")
    steps = max(1, round(duration / dt))
    if steps // every + 1 > MAX_ROWS:
        raise DesignError(
            "output_every", every, f">= {math.ceil(steps / (MAX_ROWS - 1))} (at most {MAX_ROWS} rows)"
        )
    return Scenario(
        name=text(doc, "name", default=f"{design.name}-{kind}"),
        design=design,
        maneuver=maneuver,
        gains=gains,
        speed_m_s=_read(doc, "speed_m_s", design.speed_m_s),
        initial_depth_m=_read(doc, "initial_depth_m", default_depth),
        initial_heading_deg=_read(doc, "initial_heading_deg"),
        current=parse_current(section(doc, "current", required=False)),
        duration_s=duration,
        dt_s=dt,
        output_every=every,
        integrator=_read(doc, "integrator"),
        rtol=_read(doc, "rtol"),
        cross_flow=_read(doc, "cross_flow", design.hydro.cross_flow),
        document=dict(doc),
    )


def parse_current(doc: Mapping[str, Any], path: str = "current") -> Current:
    """A constant current ``{"speed_m_s", "direction_deg"}`` or a depth profile.

    ``{"profile": [{"depth_m", "speed_m_s", "direction_deg"}, …]}`` replaces the constant current.
    An absent speed or direction is :class:`Current`'s default (no current, towards north).

    Parameters
    ----------
    doc : mapping
        The ``current`` object (empty: no current).
    path : str
        Its dotted path, for messages.

    Returns
    -------
    Current
        The current.

    Raises
    ------
    DesignError
        A speed out of [0, 10] m/s, a direction out of ±360°, or a profile whose depths do not
        increase.
    """
    known_keys(doc, (*(c.name for c in CURRENT), "profile"), path)
    profile = doc.get("profile")
    if profile is None:
        speed, direction = (c.read(doc, path) for c in CURRENT)
        return Current(speed_m_s=(speed,), direction_deg=(direction,))
    field = join(path, "profile")
    if "speed_m_s" in doc or "direction_deg" in doc:
        raise DesignError(field, "with speed_m_s/direction_deg", "given alone (the profile sets the current)")
    if not isinstance(profile, list) or not 1 <= len(profile) <= MAX_PROFILE_POINTS:
        raise DesignError(
            field,
            profile,
            f"a list of 1 to {MAX_PROFILE_POINTS} {{depth_m, speed_m_s, direction_deg}} points",
        )
    depths, speeds, directions = [], [], []
    for i, point in enumerate(profile):
        p = f"{field}[{i}]"
        if not isinstance(point, Mapping):
            raise DesignError(p, point, "an object {depth_m, speed_m_s, direction_deg}")
        known_keys(point, tuple(c.name for c in PROFILE), p)
        depth, speed, direction = (c.read(point, p) for c in PROFILE)
        depths.append(depth)
        speeds.append(speed)
        directions.append(direction)
        if i and depths[i] <= depths[i - 1]:
            raise DesignError(join(p, "depth_m"), depths[i], f"> {depths[i - 1]:g} (depths must increase)")
    return Current(tuple(depths), tuple(speeds), tuple(directions))
