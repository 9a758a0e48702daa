"""The design document (README, Conventions; docs/architecture.md) read into a validated :class:`Design`.

``parse_design`` is the one door into the core for a design: every later stage (geometry,
derivatives, simulation) takes the :class:`Design` it returns and trusts its values.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, replace
from typing import Any

from auvsim_core.errors import DesignError, suggestion
from auvsim_core.fins.planform import FinPlanform
from auvsim_core.fins.sections import SECTIONS
from auvsim_core.hull import Hull, hull_from_document
from auvsim_core.hull.base import DIMENSIONS
from auvsim_core.sname import NAMES
from auvsim_core.validate import (
    REQUIRED,
    Field,
    check_number,
    choice,
    join,
    known_keys,
    object_schema,
    read_fields,
    section,
    text,
)

METHODS = ("seed", "prestero")
ADDED_MASS_MODELS = ("spheroid", "strip", "bem")
AXIAL_ADDED_MASS_MODELS = ("ring_sources", "spheroid")
BODY_LIFT_MODELS = ("slender", "hoerner")
FIN_LIFT_POINTS = ("quarter_chord", "fin_position")
CROSS_FLOW_MODELS = ("integrated", "split")
CROSS_FLOW_DRAG_MODELS = ("allen_perkins", "constant")
LINEAR_DAMPING_MODELS = ("none", "eq25")
FIN_INTERFERENCE_MODELS = ("none", "fin", "fin_body")
FIN_ROLL_DAMPING_MODELS = ("none", "strip")
FIN_COUPLING_MODELS = ("lift", "added_mass")
PROPELLER_TORQUE_MODELS = ("kq", "none")
PROPELLER_HANDS = ("right", "left")
PRESETS = ("paper",)
MAX_SPEED_M_S = 20.0
"""Largest speed of a design, a scenario or a stability analysis [m/s]."""
MAX_DEFLECTION_DEG = 45.0
"""The largest ``fins.max_deflection_deg`` a design may give [deg]."""
KEYS = (
    "name", "description", "hull", "mass", "fins", "propeller", "fluid", "method", "speed_m_s",
    "derivatives_override", "hydro",
)  # fmt: skip
"""The keys of a design document (any other is refused: a typo would be ignored silently)."""


@dataclass(frozen=True)
class Switch:
    """A modelling switch of a design's ``hydro`` section: its key, its label in a form, its values."""

    key: str
    label: str
    choices: tuple[str, ...]


SWITCHES = (
    Switch("preset", "Preset", PRESETS),
    Switch("added_mass", "Added-mass model", ADDED_MASS_MODELS),
    Switch("axial_added_mass", "Axial added mass", AXIAL_ADDED_MASS_MODELS),
    Switch("body_lift", "Body lift", BODY_LIFT_MODELS),
    Switch("fin_lift_point", "Fin lift point", FIN_LIFT_POINTS),
    Switch("cross_flow", "Cross-flow drag", CROSS_FLOW_MODELS),
    Switch("cross_flow_drag", "Cross-flow drag coefficient", CROSS_FLOW_DRAG_MODELS),
    Switch("linear_damping", "Linear damping", LINEAR_DAMPING_MODELS),
    Switch("fin_interference", "Fin–hull interference", FIN_INTERFERENCE_MODELS),
    Switch("fin_roll_damping", "Fins' roll damping", FIN_ROLL_DAMPING_MODELS),
    Switch("fin_coupling", "Fins' added mass in C_A", FIN_COUPLING_MODELS),
    Switch("propeller_torque", "Propeller torque", PROPELLER_TORQUE_MODELS),
)
"""The ``hydro`` switches of :class:`HydroOptions` that take one of a list of values (its
``fin_aspect_ratio_factor`` is a number)."""


def keys_of(cls: type) -> tuple[str, ...]:
    """The keys of a section whose dataclass names its fields as the document does (``Fluid``, …)."""
    return tuple(f.name for f in fields(cls))


@dataclass(frozen=True)
class HydroOptions:
    """The modelling switches of a design's ``hydro`` section (docs/physics.md).

    The defaults are the physical choices; ``preset: "paper"`` gives the paper's literal reading
    (keys given beside the preset override it).

    Parameters
    ----------
    fin_aspect_ratio_factor : float — effective / geometric aspect ratio of a hull-mounted fin [-];
        2 is the reflection-plane value (Hoerner & Borst 1985, ch. 3); under the paper preset the
        method's own reading: 1 for seed (Eq. 27 at the geometric AR), 2 for prestero (Prestero 2001)
    added_mass : str — ``spheroid`` (strip theory with Lamb's end correction of the equivalent
        spheroid, same length and volume), ``strip`` (paper Eq. 18–20) or ``bem`` (capytaine)
    axial_added_mass : str — Xudot: ``ring_sources`` (an axisymmetric panel method on the hull's
        meridian, Hess & Smith 1966) or ``spheroid`` (Lamb's k1 of an equivalent spheroid, read as
        ``added_mass`` reads it: same length and volume with ``spheroid``, the method's with
        ``strip``); with ``added_mass: bem`` the 3-D panel method gives Xudot itself
    body_lift : str — ``slender`` (slender-body lift up to the separation station, Hopkins 1951)
        or ``hoerner`` (c_ydβ = 0.003 L/D per degree, the paper's and Prestero's)
    fin_lift_point : str — ``quarter_chord`` (quarter chord of the mean aerodynamic chord) or
        ``fin_position`` (the design's position, the paper's reading of Eq. 26)
    cross_flow : str — the simulator's cross-flow drag: ``integrated`` along the hull at the local
        (v + x r, w − x q), or ``split`` into Yvv v|v| + Yrr r|r| + … (the paper's Eq. 23–24)
    cross_flow_drag : str — the hull's cross-flow drag coefficient: ``allen_perkins`` (η(L/D) c_d(Re_c),
        Allen & Perkins 1951) or ``constant`` (c_d 1.1, η 1: the paper's reading)
    linear_damping : str — ``none``, or ``eq25``: the seed method's Eq. 25 (Yv = 0.1 Yvv, Nr = 0.2 Nrr,
        … at a hidden 1 m/s), which does not scale with speed (ignored by the prestero method)
    fin_interference : str — fin–hull interference of slender-body theory (NACA Report 1307):
        ``fin_body`` (the fins' lift with the body present and the lift carried over onto the body,
        K_W(B) + K_B(W) at incidence, k_W(B) + k_B(W) for a deflection), ``fin`` (the fins' part
        alone) or ``none`` (free fins, the paper's)
    fin_roll_damping : str — ``strip`` (each fin span station y sees the extra angle p y/u: the
        fins' roll damping, a strip integral along the span) or ``none`` (the paper's)
    fin_coupling : str — what the fins' added mass enters: ``lift`` (the inertia M_A only; their
        lift already carries the circulation, so the C_A couple is built from the hull's added
        mass) or ``added_mass`` (C_A from the whole M_A, the paper's)
    propeller_torque : str — ``kq`` (the roll moment of the design's ``propeller.kq``, none when it
        gives none) or ``none`` (no torque, the paper's)
    preset : str | None — ``paper`` or None
    """

    fin_aspect_ratio_factor: float = 2.0
    added_mass: str = "spheroid"
    axial_added_mass: str = "ring_sources"
    body_lift: str = "slender"
    fin_lift_point: str = "quarter_chord"
    cross_flow: str = "integrated"
    cross_flow_drag: str = "allen_perkins"
    linear_damping: str = "none"
    fin_interference: str = "fin_body"
    fin_roll_damping: str = "strip"
    fin_coupling: str = "lift"
    propeller_torque: str = "kq"
    preset: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "fin_aspect_ratio_factor": self.fin_aspect_ratio_factor,
            "added_mass": self.added_mass,
            "axial_added_mass": self.axial_added_mass,
            "body_lift": self.body_lift,
            "fin_lift_point": self.fin_lift_point,
            "cross_flow": self.cross_flow,
            "cross_flow_drag": self.cross_flow_drag,
            "linear_damping": self.linear_damping,
            "fin_interference": self.fin_interference,
            "fin_roll_damping": self.fin_roll_damping,
            "fin_coupling": self.fin_coupling,
            "propeller_torque": self.propeller_torque,
            "preset": self.preset,
        }


PAPER_PRESET = HydroOptions(
    fin_aspect_ratio_factor=1.0,  # seed's; prestero's is 2 (_hydro)
    added_mass="strip",
    axial_added_mass="spheroid",
    body_lift="hoerner",
    fin_lift_point="fin_position",
    cross_flow="split",
    cross_flow_drag="constant",
    linear_damping="eq25",
    fin_interference="none",
    fin_roll_damping="none",
    fin_coupling="added_mass",
    propeller_torque="none",
    preset="paper",
)


def hydro_switches() -> list[dict[str, Any]]:
    """Each switch of :data:`SWITCHES`: key, label, allowed values, the default (the physical
    choice, :class:`HydroOptions`) and the paper preset's value (:data:`PAPER_PRESET`)."""
    physical = HydroOptions()
    return [
        {
            "key": switch.key,
            "label": switch.label,
            "choices": list(switch.choices),
            "default": getattr(physical, switch.key),
            "paper": getattr(PAPER_PRESET, switch.key),
        }
        for switch in SWITCHES
    ]


@dataclass(frozen=True)
class MassSpec:
    """Mass properties as given (None: estimate them).

    Parameters
    ----------
    mass_kg : float | None — vehicle mass [kg]; None means neutrally buoyant, m = ρ∇
    xg_m : float — centre of gravity ahead of the CB [m]
    zg_m : float — centre of gravity below the CB [m]
    inertia_kg_m2 : tuple[float, float, float] | None — (Ixx, Iyy, Izz) about the CB axes [kg m²];
        None means the paper's ITTC estimate (Eq. 30–31)
    """

    mass_kg: float | None
    xg_m: float
    zg_m: float
    inertia_kg_m2: tuple[float, float, float] | None


@dataclass(frozen=True)
class FinSpec:
    """The C-type cross: two rudders (upper, lower) and two stern planes of one section.

    Parameters
    ----------
    section : str — NACA0009, NACA0012, NACA0015 or ELLIPSE
    rudder, stern_plane : FinPlanform | None — one fin of each pair; None: the design has none
    max_deflection_deg : float — saturation of the commanded angle [deg]
    max_rate_deg_s : float — actuator rate limit [deg/s]
    """

    section: str
    rudder: FinPlanform | None
    stern_plane: FinPlanform | None
    max_deflection_deg: float
    max_rate_deg_s: float


@dataclass(frozen=True)
class PropellerSpec:
    """Propeller: thrust T = K_T(J) ρ n² D⁴ with K_T = k0 + k1 J + k2 J² (paper Eq. 13–14).

    Parameters
    ----------
    diameter_m : float — propeller diameter D_p [m]
    kt : tuple[float, float, float] — (k0, k1, k2) of K_T(J) [-]
    wake_fraction : float — Taylor wake fraction w, u_a = (1 − w) u [-]
    thrust_deduction : float — thrust deduction t, net thrust (1 − t) T [-]
    kq : tuple[float, float, float] — (q0, q1, q2) of the torque coefficient K_Q(J) = q0 + q1 J + q2 J²,
        Q = K_Q ρ n² D⁵ [-]; (0, 0, 0): no torque (the design gives none)
    hand : str — ``right`` (turns clockwise seen from astern when driving ahead: its reaction rolls
        the vehicle to port, K = −Q) or ``left`` (K = +Q)
    """

    diameter_m: float
    kt: tuple[float, float, float]
    wake_fraction: float
    thrust_deduction: float
    kq: tuple[float, float, float] = (0.0, 0.0, 0.0)
    hand: str = "right"


@dataclass(frozen=True)
class Fluid:
    """Fluid properties: ρ [kg/m³], g [m/s²], ν [m²/s] (their defaults: :data:`FLUID`)."""

    density_kg_m3: float
    gravity_m_s2: float
    kinematic_viscosity_m2_s: float


# The sections' fields, declared once: the reader reads by them (``_fluid``, ``_mass``, …) and the
# design's JSON Schema is made from them (:func:`section_schemas`). Bounds that another section moves
# (a fin on the hull, the propeller's diameter against the hull's) are the readers', in ``rule``.
METHOD = Field(
    "method", "choice", "-", "the derivatives' method (docs/derivatives.md)", "seed", choices=METHODS
)
SPEED = Field("speed_m_s", "number", "m/s", "the design speed u_0", 1.0, gt=0.0, le=MAX_SPEED_M_S)
FLUID = (
    Field("density_kg_m3", "number", "kg/m^3", "water density ρ", 1026.0, gt=0.0, le=2e4),
    Field("gravity_m_s2", "number", "m/s^2", "gravity g", 9.81, gt=0.0, le=100.0),
    Field("kinematic_viscosity_m2_s", "number", "m^2/s", "kinematic viscosity ν", 1.19e-6, gt=0.0, le=1.0),
)
MASS = (
    Field("mass_kg", "number", "kg", "vehicle mass m", None, gt=0.0, le=1e7, nullable=True,
          rule="null: neutrally buoyant, m = ρ∇"),
    Field("xg_m", "number", "m", "centre of gravity ahead of the CB", 0.0, ge=-1e3, le=1e3),
    Field("zg_m", "number", "m", "centre of gravity below the CB", 0.0, ge=-1e3, le=1e3),
)  # fmt: skip
INERTIA = tuple(
    Field(key, "number", "kg*m^2", f"{key.capitalize()} about the CB axes", REQUIRED, gt=0.0)
    for key in ("ixx", "iyy", "izz")
)
INERTIA_DOC = "(Ixx, Iyy, Izz) about the CB axes [kg*m^2]; null: the paper's ITTC estimate (Eq. 30–31)"
"""``mass.inertia_kg_m2``'s description."""
PLANFORM = (
    Field("area_m2", "number", "m^2", "planform area S of one fin", REQUIRED, gt=0.0, le=1e3),
    Field("span_m", "number", "m", "exposed span b of one fin", REQUIRED, gt=0.0, le=1e2),
    Field("taper_ratio", "number", "-", "tip chord / root chord λ", 1.0, gt=0.0, le=1.0),
    Field("sweep_deg", "number", "deg", "quarter-chord sweep Ω", 0.0, ge=0.0, lt=70.0),
    Field("position_from_nose_m", "number", "m", "middle of the root chord from the nose tip", REQUIRED,
          gt=0.0, rule="the root chord on the hull: within [c_r/2, L − c_r/2] where the radius > 0"),
)  # fmt: skip
PAIRS = ("rudder", "stern_plane")
"""The fin pairs of ``fins``: each one fin's :data:`PLANFORM`, or null for a design without it."""
FINS = (
    Field("section", "choice", "-", "the fins' section", "NACA0012", choices=tuple(SECTIONS)),
    Field("max_deflection_deg", "number", "deg", "saturation of the commanded angle", 15.0, gt=0.0,
          le=MAX_DEFLECTION_DEG),
    Field("max_rate_deg_s", "number", "deg/s", "actuator rate limit", 30.0, gt=0.0, le=1e4),
)  # fmt: skip
PROPELLER = (
    Field("diameter_m", "number", "m", "propeller diameter D_p", REQUIRED, gt=0.0,
          rule="at most 3 × hull.diameter_m"),
    Field("kt", "numbers", "-", "[k0, k1, k2] of K_T(J) = k0 + k1 J + k2 J² (paper Eq. 14)",
          (0.28, -0.22, -0.015), length=3, rule="k0 > 0"),
    Field("wake_fraction", "number", "-", "Taylor wake fraction w", 0.0, ge=0.0, lt=1.0),
    Field("thrust_deduction", "number", "-", "thrust deduction t", 0.0, ge=0.0, lt=1.0),
    Field("kq", "numbers", "-", "[q0, q1, q2] of K_Q(J) = q0 + q1 J + q2 J²", (0.0, 0.0, 0.0), length=3,
          rule="q0 >= 0; zeros: no torque"),
    Field("hand", "choice", "-", "which way it turns driving ahead, seen from astern", "right",
          choices=PROPELLER_HANDS),
)  # fmt: skip
ASPECT_RATIO_FACTOR = Field(
    "fin_aspect_ratio_factor", "number", "-", "effective / geometric aspect ratio of a hull-mounted fin",
    None, ge=0.5, le=2.0,
    default_rule="2 (the reflection plane); under the paper preset, 1 for seed and 2 for prestero",
)  # fmt: skip
"""``hydro.fin_aspect_ratio_factor`` (:class:`HydroOptions`); its default is the preset's (the reader
reads it with that default: ``_hydro``)."""


DECLARED = {
    "": (METHOD, SPEED), "hull": DIMENSIONS, "mass": MASS, "mass.inertia_kg_m2": INERTIA, "fins": FINS,
    **{f"fins.{pair}": PLANFORM for pair in PAIRS}, "propeller": PROPELLER, "fluid": FLUID,
    "hydro": (ASPECT_RATIO_FACTOR,),
}  # fmt: skip
"""The declared fields of the design document by their section's dotted path (the ``hull``'s own
length and diameter, ``hydro``'s one number; its families' parameters are the hull catalog's and
``hydro``'s choices its switches', :data:`SWITCHES`)."""


def design_fields() -> list[dict[str, Any]]:
    """Every declared field of the design document (:data:`DECLARED`) with its dotted path, unit,
    default and bounds: what a form fills a section it is not given with.

    Returns
    -------
    list of dict
        :meth:`Field.to_dict` of each, section by section.

    Examples
    --------
    >>> fields = {f["path"]: f for f in design_fields()}
    >>> fields["fluid.density_kg_m3"]["default"], fields["fins.rudder.span_m"]["required"]
    (1026.0, True)
    """
    return [
        {"path": join(path, f.name)} | f.to_dict() for path, declared in DECLARED.items() for f in declared
    ]


def shared_schemas(ref: str = "#/components/schemas/") -> dict[str, dict[str, Any]]:
    """The design's sections as named schemas, which :func:`section_schemas` refers to.

    Parameters
    ----------
    ref : str
        The prefix of the references between them.

    Returns
    -------
    dict of str to dict
        ``DesignMass``, ``Inertia``, ``DesignFins``, ``FinPlanform`` (the rudder's and the stern
        plane's), ``DesignPropeller``, ``DesignFluid`` and ``DesignHydro``: each a closed object of
        its declared fields (the reader refuses any other key); ``hydro``'s switches are
        :data:`SWITCHES`, their defaults the physical choices (:class:`HydroOptions`).
    """
    pair = {
        "anyOf": [{"$ref": f"{ref}FinPlanform"}, {"type": "null"}],
        "description": "one fin of the pair; null: none",
    }
    physical = HydroOptions()
    switches = {
        s.key: {"type": "string", "enum": list(s.choices), "description": s.label}
        | ({"default": getattr(physical, s.key)} if getattr(physical, s.key) is not None else {})
        for s in SWITCHES
    }
    switches["preset"] = {
        "anyOf": [switches["preset"], {"type": "null"}],
        "description": "keys given beside it override it",
    }
    return {
        "DesignMass": object_schema(
            MASS, "mass properties (left out: estimated)",
            inertia_kg_m2={"anyOf": [{"$ref": f"{ref}Inertia"}, {"type": "null"}], "default": None,
                           "description": INERTIA_DOC},
        ),
        "Inertia": object_schema(INERTIA, "(Ixx, Iyy, Izz) about the CB axes"),
        "DesignFins": object_schema(
            FINS, "the rudders, the stern planes, their section and limits", **dict.fromkeys(PAIRS, pair)
        ),
        "FinPlanform": object_schema(PLANFORM, "one fin of a pair, outside the hull"),
        "DesignPropeller": object_schema(
            PROPELLER, "the propeller: thrust T = K_T(J) ρ n² D⁴ (paper Eq. 13–14)"
        ),
        "DesignFluid": object_schema(FLUID, "the water"),
        "DesignHydro": object_schema(
            (ASPECT_RATIO_FACTOR,), "the method's switches (GET /catalog/hydro-switches)", **switches
        ),
    }  # fmt: skip


def section_schemas(ref: str = "#/components/schemas/") -> dict[str, dict[str, Any]]:
    """The JSON Schemas of the design document's keys but its ``name`` and ``hull`` (which the
    service and the hull families' registry describe), from the declarations the reader reads by.

    Parameters
    ----------
    ref : str
        The prefix of the references to :func:`shared_schemas`.

    Returns
    -------
    dict of str to dict
        Each key's schema, in the document's order; a section the reader may be given as null
        (``mass``, ``fluid``, ``hydro``, ``derivatives_override``: left out) admits null.
    """

    def optional(name: str, description: str) -> dict[str, Any]:
        return {"anyOf": [{"$ref": f"{ref}{name}"}, {"type": "null"}], "description": description}

    return {
        "description": {"description": "free text, any JSON value (not read)"},
        "mass": optional("DesignMass", "mass properties; left out or null: estimated"),
        "fins": {"$ref": f"{ref}DesignFins"},
        "propeller": {"$ref": f"{ref}DesignPropeller"},
        "fluid": optional("DesignFluid", "the water; left out or null: sea water"),
        "method": METHOD.schema(),
        "speed_m_s": SPEED.schema(),
        "derivatives_override": {
            "anyOf": [
                {"type": "object", "propertyNames": {"enum": list(NAMES)},
                 "additionalProperties": {"type": "number"}},  # a name each: fewer fuzz cases than properties
                {"type": "null"},
            ],
            "description": "derivatives by their SNAME name (docs/derivatives.md), in place of the method's",
        },
        "hydro": optional("DesignHydro", "the method's switches; left out or null: the physical choices"),
    }  # fmt: skip


@dataclass(frozen=True)
class Design:
    """A validated design. ``document`` keeps the normalised JSON it came from."""

    name: str
    hull: Hull
    mass: MassSpec
    fins: FinSpec
    propeller: PropellerSpec
    fluid: Fluid
    method: str
    speed_m_s: float
    derivatives_override: dict[str, float] = field(default_factory=dict)
    hydro: HydroOptions = field(default_factory=HydroOptions)
    document: dict[str, Any] = field(default_factory=dict, compare=False)


def parse_design(doc: Any) -> Design:
    """Validate a design document and return the :class:`Design` it describes (docs/architecture.md).

    Raises :class:`DesignError` naming the first offending field, its value and the allowed range.
    The same document (its JSON text, in its own key order) gives the same :class:`Design`, read
    once: a sweep's points share a few designs, and their validation was a third of a point's cost
    outside its run.
    """
    try:
        text_of = json.dumps(doc, separators=(",", ":"))
    except (TypeError, ValueError):  # not a JSON document (a Python caller's object): read as it is
        return _parse_design(doc)
    return _parse_design_text(text_of)


@functools.lru_cache(maxsize=64)
def _parse_design_text(text_of: str) -> Design:
    return _parse_design(json.loads(text_of))


def _parse_design(doc: Any) -> Design:
    if not isinstance(doc, Mapping):
        raise DesignError("design", type(doc).__name__, "a JSON object")
    known_keys(doc, KEYS)
    name = text(doc, "name", default="unnamed")
    hull = hull_from_document(section(doc, "hull"))
    fluid = _fluid(section(doc, "fluid", required=False))
    mass = _mass(section(doc, "mass", required=False))
    fins = _fins(section(doc, "fins"), hull)
    propeller = _propeller(section(doc, "propeller"), hull)
    method = METHOD.read(doc)
    speed = SPEED.read(doc)
    raw = doc.get("derivatives_override")
    override = _override({} if raw is None else raw)
    hydro = _hydro(section(doc, "hydro", required=False), method)
    return Design(
        name=name,
        hull=hull,
        mass=mass,
        fins=fins,
        propeller=propeller,
        fluid=fluid,
        method=method,
        speed_m_s=speed,
        derivatives_override=override,
        hydro=hydro,
        document=dict(doc),
    )


def _fluid(doc: Mapping[str, Any]) -> Fluid:
    return Fluid(**read_fields(doc, FLUID, "fluid"))


def _mass(doc: Mapping[str, Any]) -> MassSpec:
    p = "mass"
    known_keys(doc, (*(f.name for f in MASS), "inertia_kg_m2"), p)
    values = {f.name: f.read(doc, p) for f in MASS}
    inertia_doc = doc.get("inertia_kg_m2")
    inertia: tuple[float, float, float] | None = None
    if inertia_doc is not None:
        if not isinstance(inertia_doc, Mapping):
            raise DesignError(join(p, "inertia_kg_m2"), inertia_doc, 'null or {"ixx": …, "iyy": …, "izz": …}')
        ixx, iyy, izz = read_fields(inertia_doc, INERTIA, join(p, "inertia_kg_m2")).values()
        inertia = (ixx, iyy, izz)
    return MassSpec(**values, inertia_kg_m2=inertia)


def _planform(doc: Mapping[str, Any], path: str, hull: Hull) -> FinPlanform:
    fin = FinPlanform(**read_fields(doc, PLANFORM, path))
    half = 0.5 * fin.root_chord_m
    lo, hi = half, hull.length_m - half
    if not lo <= fin.position_from_nose_m <= hi:
        raise DesignError(
            join(path, "position_from_nose_m"),
            fin.position_from_nose_m,
            f"within [{lo:.4g}, {hi:.4g}] m (the root chord, {fin.root_chord_m:.4g} m, must lie on the hull)",
        )
    if float(hull.radius(fin.position_from_nose_m)) <= 0.0:
        raise DesignError(
            join(path, "position_from_nose_m"), fin.position_from_nose_m, "where the hull radius > 0"
        )
    return fin


def _optional_planform(doc: Mapping[str, Any], key: str, hull: Hull) -> FinPlanform | None:
    """``fins.rudder`` / ``fins.stern_plane``: a planform, or null for a design without that pair."""
    if key in doc and doc[key] is None:
        return None
    return _planform(section(doc, key, "fins"), join("fins", key), hull)


def _hydro(doc: Mapping[str, Any], method: str) -> HydroOptions:
    """The ``hydro`` switches: a preset (or the physical defaults) with the keys given on top."""
    p = "hydro"
    known_keys(doc, keys_of(HydroOptions), p)
    preset = choice(doc, "preset", PRESETS, p, default=None) if doc.get("preset") is not None else None
    base = HydroOptions()
    if preset == "paper":
        base = replace(PAPER_PRESET, fin_aspect_ratio_factor=1.0 if method == "seed" else 2.0)
    return HydroOptions(
        fin_aspect_ratio_factor=replace(ASPECT_RATIO_FACTOR, default=base.fin_aspect_ratio_factor).read(
            doc, p
        ),
        added_mass=choice(doc, "added_mass", ADDED_MASS_MODELS, p, default=base.added_mass),
        axial_added_mass=choice(
            doc, "axial_added_mass", AXIAL_ADDED_MASS_MODELS, p, default=base.axial_added_mass
        ),
        body_lift=choice(doc, "body_lift", BODY_LIFT_MODELS, p, default=base.body_lift),
        fin_lift_point=choice(doc, "fin_lift_point", FIN_LIFT_POINTS, p, default=base.fin_lift_point),
        cross_flow=choice(doc, "cross_flow", CROSS_FLOW_MODELS, p, default=base.cross_flow),
        cross_flow_drag=choice(
            doc, "cross_flow_drag", CROSS_FLOW_DRAG_MODELS, p, default=base.cross_flow_drag
        ),
        linear_damping=choice(doc, "linear_damping", LINEAR_DAMPING_MODELS, p, default=base.linear_damping),
        fin_interference=choice(
            doc, "fin_interference", FIN_INTERFERENCE_MODELS, p, default=base.fin_interference
        ),
        fin_roll_damping=choice(
            doc, "fin_roll_damping", FIN_ROLL_DAMPING_MODELS, p, default=base.fin_roll_damping
        ),
        fin_coupling=choice(doc, "fin_coupling", FIN_COUPLING_MODELS, p, default=base.fin_coupling),
        propeller_torque=choice(
            doc, "propeller_torque", PROPELLER_TORQUE_MODELS, p, default=base.propeller_torque
        ),
        preset=preset,
    )


def _fins(doc: Mapping[str, Any], hull: Hull) -> FinSpec:
    p = "fins"
    known_keys(doc, (*(f.name for f in FINS), *PAIRS), p)
    values: dict[str, Any] = {f.name: f.read(doc, p) for f in FINS}
    rudder, stern_plane = (_optional_planform(doc, key, hull) for key in PAIRS)
    return FinSpec(**values, rudder=rudder, stern_plane=stern_plane)


def _propeller(doc: Mapping[str, Any], hull: Hull) -> PropellerSpec:
    p = "propeller"
    values = read_fields(doc, PROPELLER, p)
    if values["diameter_m"] > 3.0 * hull.diameter_m:  # a bound the hull's diameter moves: not a fixed range
        largest = 3.0 * hull.diameter_m
        raise DesignError(
            join(p, "diameter_m"), values["diameter_m"], f"<= {largest:g} (3 x hull.diameter_m)"
        )
    if values["kt"][0] <= 0.0:
        raise DesignError(f"{p}.kt[0]", values["kt"][0], "> 0 (the propeller must give thrust at J = 0)")
    if values["kq"][0] < 0.0:
        raise DesignError(f"{p}.kq[0]", values["kq"][0], ">= 0 (the torque at J = 0 opposes the rotation)")
    return PropellerSpec(**values)


def _override(doc: Any) -> dict[str, float]:
    p = "derivatives_override"
    if not isinstance(doc, Mapping):
        raise DesignError(p, doc, "an object {NAME: value}")
    out: dict[str, float] = {}
    for key, value in doc.items():
        if key not in NAMES:
            close = suggestion(str(key), NAMES)
            hint = f" (did you mean {close}?)" if close else ""
            raise DesignError(join(p, str(key)), value, f"keyed by a known derivative name{hint}")
        out[key] = check_number(join(p, key), value)
    return out
