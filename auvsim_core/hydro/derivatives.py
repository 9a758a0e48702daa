"""The full set of hydrodynamic derivatives of a design: ``estimate_derivatives(design) -> Derivatives``.

Strip theory about the CB, body + fins by superposition (docs/architecture.md "Contract
hydro → dynamics"). Each total is the sum of its parts: body, rudders (the upper and lower fin),
stern planes (port and starboard), each part computed with the same formulas; the propeller's part
is its thrust model. A design's ``derivatives_override`` replaces values before anything that
depends on them is computed (M_A, the C_A cross terms, Eq. 25's linear damping, the fin incidence
terms, the propeller trim), and every output lists the replaced names in ``user_given``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from auvsim_core.design import Design
from auvsim_core.errors import DesignError
from auvsim_core.fins.sections import Section, fin_section
from auvsim_core.hull.geometry import Geometry, hull_geometry
from auvsim_core.hydro import added_mass as am
from auvsim_core.hydro import damping, lift, ring_sources
from auvsim_core.hydro.factors import NOMINAL, InputFactors
from auvsim_core.hydro.interference import interference_factors
from auvsim_core.hydro.nondimensional import nondimensional, scaling_text
from auvsim_core.hydro.strips import FinPair, HullStrips
from auvsim_core.mass import MassProperties, mass_properties
from auvsim_core.propulsion.propeller import Propeller
from auvsim_core.sname import NAMES, UNITS

ADDED_MASS = ("Xudot", "Yvdot", "Zwdot", "Kpdot", "Mqdot", "Nrdot", "Yrdot", "Nvdot", "Zqdot", "Mwdot")
QUADRATIC = ("Xuu", "Yvv", "Zww", "Yrr", "Zqq", "Mww", "Nvv", "Mqq", "Nrr", "Kpp")
CONTROL = ("Yuudr", "Nuudr", "Zuuds", "Muuds")
PRIMARY = ADDED_MASS + QUADRATIC + CONTROL
"""Names computed directly; every other name is built from these (and the body lift)."""

MIRRORED = (("Yrdot", "Nvdot"), ("Zqdot", "Mwdot"))
"""Pairs equal by potential-flow reciprocity (M_A symmetric): an override of one sets both."""

COMPONENTS = ("body", "rudders", "stern_planes")

MODEL_VERSION = 3
"""The version of the estimation model: bumped by every change that moves a computed derivative, so
that a table stored for a design version is recomputed (service ``DesignDerivatives``). 2: the hull's
cross-flow drag of Allen & Perkins (``hydro.cross_flow_drag``). 3: Xudot by ring sources
(``hydro.axial_added_mass``)."""

SIGN_CONVENTION = (
    "SNAME 1950, dimensional SI; body axes at the CB, x forward, y starboard, z down; "
    "rudder delta_r > 0 turns to starboard (Yuudr < 0, Nuudr > 0 for aft fins); "
    "stern planes delta_s > 0 pitch the nose down (Zuuds < 0, Muuds < 0); "
    "fin pair force Y = Yuudr u^2 c(delta_r_eff), Z = Zuuds u^2 c(delta_s_eff); "
    "M_A = -[[Xudot,0,0,0,0,0],[0,Yvdot,0,0,0,Yrdot],[0,0,Zwdot,0,Zqdot,0],[0,0,0,Kpdot,0,0],"
    "[0,0,Mwdot,0,Mqdot,0],[0,Nvdot,0,0,0,Nrdot]]"
)


@dataclass(frozen=True)
class Derivatives:
    """Hydrodynamic derivatives of one design, with where each comes from (docs/architecture.md).

    Parameters
    ----------
    design_name, method : str
        The design's name and estimation method (seed | prestero).
    speed_m_s : float
        Design speed U used for Reynolds numbers, the trim and the prime form [m/s].
    values : dict[str, float]
        Every name of ``sname.py``, dimensional SI totals, overrides applied.
    user_given : frozenset[str]
        Names whose value the design gave (or mirrored from one it gave).
    components : dict[str, dict[str, float]]
        Computed parts per source: body, rudders, stern_planes (by name) and propeller (thrust
        coefficients Tnn, Tnu, Tuu).
    added_mass_matrix : np.ndarray
        M_A (6×6) from ``values`` [kg, kg m, kg m²].
    coupling : dict[str, float]
        The part of each total that −C_A(ν)ν gives from M_A.
    fin_incidence : dict[str, float]
        The part of Yuv … Muq from fin lift due to the vehicle's motion.
    fins : dict[str, FinModel]
        ``rudder`` and ``stern_plane`` lift models (absent: no such pair).
    cross_flow_stations : np.ndarray
        (n, 3) rows (x from the CB [m], lateral and vertical ½ρ c_d × width × weight [kg/m]) of the
        cross-flow drag along the hull and the fins.
    mass_properties : MassProperties
        Mass, weight, buoyancy, CG and inertia.
    propeller : Propeller
        The thrust model.
    trim : dict[str, float]
        Self-propulsion point at ``speed_m_s``.
    geometry : Geometry
        The bare hull's geometry.
    assumptions : dict[str, Any]
        The constants and coefficients the estimate used.
    coupling_added_mass_matrix : np.ndarray or None
        The added mass C_A(ν)ν is built from (6×6): M_A less the fins' with ``hydro.fin_coupling =
        lift``; None: M_A itself [kg, kg m, kg m²].
    """

    design_name: str
    method: str
    speed_m_s: float
    values: dict[str, float]
    user_given: frozenset[str]
    components: dict[str, dict[str, float]]
    added_mass_matrix: np.ndarray
    coupling: dict[str, float]
    fin_incidence: dict[str, float]
    fins: dict[str, lift.FinModel]
    cross_flow_stations: np.ndarray
    mass_properties: MassProperties
    propeller: Propeller
    trim: dict[str, float]
    geometry: Geometry
    assumptions: dict[str, Any] = field(default_factory=dict)
    coupling_added_mass_matrix: np.ndarray | None = None

    @property
    def units(self) -> dict[str, str]:
        """SI unit of each derivative."""
        return {name: UNITS[name] for name in self.values}

    @property
    def nondimensional(self) -> dict[str, float]:
        """Prime form of ``values``, ½ρ L^a U^b with L the hull length and U = ``speed_m_s``."""
        rho = self.propeller.density_kg_m3
        return nondimensional(self.values, rho, self.geometry.length_m, self.speed_m_s)

    def to_dict(self) -> dict[str, Any]:
        """The JSON of ``auvsim derivatives --format json``.

        Returns
        -------
        dict of str to Any
            The values with units, parts, prime form, M_A, mass properties, fins, propeller, trim,
            geometry and assumptions.
        """
        return {
            "design": self.design_name,
            "model_version": MODEL_VERSION,
            "method": self.method,
            "hydro": dict(self.assumptions.get("hydro", {})),
            "speed_m_s": self.speed_m_s,
            "sign_convention": SIGN_CONVENTION,
            "derivatives": dict(self.values),
            "units": self.units,
            "user_given": sorted(self.user_given),
            "components": {key: dict(parts) for key, parts in self.components.items()},
            "coupling": dict(self.coupling),
            "fin_incidence": dict(self.fin_incidence),
            "added_mass_matrix_6x6": self.added_mass_matrix.tolist(),
            "mass_properties": self.mass_properties.to_dict(),
            "nondimensional": self.nondimensional,
            "nondimensional_scaling": {name: scaling_text(name) for name in self.values},
            "nondimensional_reference": {
                "length_m": self.geometry.length_m,
                "speed_m_s": self.speed_m_s,
                "density_kg_m3": self.propeller.density_kg_m3,
            },
            "fins": {key: fin.to_dict() for key, fin in self.fins.items()},
            "propeller": self.propeller.to_dict(),
            "propeller_trim": dict(self.trim),
            "geometry": self.geometry.to_dict(),
            "assumptions": dict(self.assumptions),
        }


@dataclass(frozen=True)
class EstimationBasis:
    """The parts of a design's estimate that no :class:`InputFactors` moves, computed once.

    The geometry and stations, the fin pairs, the hull's lift, cross-flow c_d and added mass before
    their factors, the fins' added mass, cross flow and axial drag, the mass properties: an
    uncertainty study makes them once per design (a BEM added mass is then solved once, not once a
    sample) and each sample's :func:`estimate_derivatives` applies its factors to them. The default
    estimate makes its basis first too, so both are the same arithmetic. The overrides are not in it:
    one basis serves the design with any ``derivatives_override``.

    Parameters
    ----------
    geometry : Geometry
        The bare hull's geometry.
    section : Section
        The fins' section.
    strips : HullStrips
        The hull's stations about the CB.
    pairs : dict of str to FinPair
        The fin pairs (:func:`fin_pairs`).
    hull_lift : dict of str to float
        The hull's linear lift (:func:`body_lift`), before ``InputFactors.hull_lift`` [SI].
    hull_lift_used : dict of str to float
        The constants the body lift used (:func:`body_lift`).
    cross : dict of str to float
        The hull's cross-flow drag (``damping.hull_cross_flow_cd``), before the c_d and η factors.
    body_added_mass : dict of str to float
        The hull's added mass (:func:`body_added_mass`), before the added-mass factors [kg, kg m, kg m²].
    body_axial_drag : float
        The hull's Xuu [kg/m].
    fin_parts : dict of str to dict of str to float
        Per pair, its added mass, cross flow and axial drag [SI].
    mass_properties : MassProperties
        Mass, weight, buoyancy, CG and inertia.
    """

    geometry: Geometry
    section: Section
    strips: HullStrips
    pairs: dict[str, FinPair]
    hull_lift: dict[str, float]
    hull_lift_used: dict[str, float]
    cross: dict[str, float]
    body_added_mass: dict[str, float]
    body_axial_drag: float
    fin_parts: dict[str, dict[str, float]]
    mass_properties: MassProperties

    @classmethod
    def of(cls, design: Design, geometry: Geometry | None = None) -> EstimationBasis:
        """The basis of ``design`` (its ``derivatives_override`` aside).

        Parameters
        ----------
        design : Design
            The design (``parse_design``).
        geometry : Geometry or None
            ``hull_geometry(design.hull)`` when already computed, else None.

        Returns
        -------
        EstimationBasis
            Its factor-free parts.
        """
        geo = hull_geometry(design.hull) if geometry is None else geometry
        rho, nu, u = design.fluid.density_kg_m3, design.fluid.kinematic_viscosity_m2_s, design.speed_m_s
        method, hull, cb = design.method, design.hull, geo.cb_from_nose_m
        section = fin_section(design.fins.section)
        strips = HullStrips.of(hull, cb)
        pairs = fin_pairs(design, cb)
        hull_lift, hull_lift_used = body_lift(design, strips, geo)
        return cls(
            geometry=geo,
            section=section,
            strips=strips,
            pairs=pairs,
            hull_lift=hull_lift,
            hull_lift_used=hull_lift_used,
            cross=damping.hull_cross_flow_cd(geo, u, nu, design.hydro.cross_flow_drag),
            body_added_mass=body_added_mass(design, strips, geo),
            body_axial_drag=damping.body_axial_drag(geo, rho, nu, u, method),
            fin_parts={
                key: am.fin_added_mass(pair, hull, cb, rho, method)
                | damping.fin_cross_flow(pair, rho)
                | {"Xuu": damping.fin_axial_drag(pair, section, rho, nu, u)}
                for key, pair in pairs.items()
            },
            mass_properties=mass_properties(design, geo),
        )


def estimate_derivatives(
    design: Design,
    *,
    geometry: Geometry | None = None,
    factors: InputFactors = NOMINAL,
    basis: EstimationBasis | None = None,
) -> Derivatives:
    """Estimate every derivative of ``design`` by its ``method`` (seed | prestero), overrides applied.

    Parameters
    ----------
    design : Design
        The design (``parse_design``).
    geometry : Geometry or None
        ``hull_geometry(design.hull)`` when already computed, else None.
    factors : InputFactors
        Factors on the physical inputs (an uncertainty study's sample); :data:`NOMINAL`: none.
    basis : EstimationBasis or None
        ``EstimationBasis.of(design)`` when already made (the same design, any overrides); None:
        made here (from ``geometry``).

    Returns
    -------
    Derivatives
        The totals with their parts per source, M_A, the fin models, mass properties and the trim.

    Raises
    ------
    DesignError
        When the overrides make M_A not symmetric positive semi-definite, or when the propeller
        cannot balance the drag at the design speed.

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, §4 (Eq. 18–29).

    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI.

    Examples
    --------
    >>> from auvsim_core import library
    >>> from auvsim_core.design import parse_design
    >>> d = estimate_derivatives(parse_design(library.load("designs", "fig5-myring")))
    >>> d.method, sorted(d.fins)
    ('seed', ['rudder', 'stern_plane'])
    >>> d.units["Yvdot"], round(d.values["Yvdot"], 1)
    ('kg', -35.7)
    """
    b = EstimationBasis.of(design, geometry) if basis is None else basis
    geo, section, strips, pairs = b.geometry, b.section, b.strips, b.pairs
    rho, u = design.fluid.density_kg_m3, design.speed_m_s
    method, hull, cb, opts = design.method, design.hull, geo.cb_from_nose_m, design.hydro
    fins = {
        pair.name: lift.fin_model(
            pair,
            section,
            method,
            opts.fin_aspect_ratio_factor,
            opts.fin_interference,
            opts.fin_roll_damping,
            rho,
            factors,
        )
        for pair in pairs.values()
    }
    levers = FinLevers.of(fins)
    hull_lift = {name: value * factors.hull_lift for name, value in b.hull_lift.items()}
    cross = dict(b.cross)
    cross["cd"] *= factors.cross_flow_cd * factors.cross_flow_eta  # η c_d (Allen & Perkins 1951)

    # Primary parts per source (body lift is a primary part of the composite names Yuv, Zuw, Nuv, Muw).
    primary: dict[str, dict[str, float]] = {
        "body": factors.hull_added_mass(b.body_added_mass)
        | damping.body_cross_flow(strips, rho, cross["cd"])
        | {"Xuu": b.body_axial_drag}
        | hull_lift,
        "rudders": {},
        "stern_planes": {},
    }
    for key, pair in pairs.items():
        primary[key] = b.fin_parts[key] | lift.fin_lift_derivatives(fins[pair.name], rho)
    eq25 = method == "seed" and opts.linear_damping == "eq25"
    # hydro.fin_coupling = lift: the fins' added mass enters M_A but not the C_A couple (their lift
    # already carries it, docs/physics.md "The fins' added mass and the Munk couple"); an added mass
    # the design gives is the whole vehicle's, and the couple takes it whole
    uncoupled = ("rudders", "stern_planes") if opts.fin_coupling == "lift" else ()
    components = {
        key: _assemble(primary[key], levers, eq25, None if key in uncoupled else {}) for key in COMPONENTS
    }

    override, user_given = _resolved_override(design.derivatives_override)
    fin_added = {
        name: sum(primary[key].get(name, 0.0) for key in uncoupled)
        for name in ADDED_MASS
        if name not in override
    }
    total_primary = {name: sum(primary[key].get(name, 0.0) for key in COMPONENTS) for name in NAMES}
    total_primary |= {name: value for name, value in override.items() if name in PRIMARY}
    values = _assemble(total_primary, levers, eq25, fin_added) | override

    matrix = am.added_mass_matrix(values)
    _check_positive_definite(matrix, override)
    propeller = Propeller.from_spec(
        design.propeller, rho, opts.propeller_torque == "kq", factors.propeller_kt
    )
    trim = propeller.trim(u, values["Xuu"])
    return Derivatives(
        design_name=design.name,
        method=method,
        speed_m_s=u,
        values=values,
        user_given=frozenset(user_given),
        components={**components, "propeller": propeller.coefficients},
        added_mass_matrix=matrix,
        coupling=am.coupling_terms(_less(values, fin_added)),
        fin_incidence=levers.incidence(values),
        fins=fins,
        cross_flow_stations=damping.cross_flow_stations(hull, cb, rho, pairs.values(), cross["cd"]),
        mass_properties=b.mass_properties,
        propeller=propeller,
        trim=trim,
        geometry=geo,
        assumptions=_assumptions(design, geo, pairs, fins, section.name, eq25)
        | b.hull_lift_used
        | {f"cross_flow_{key}": value for key, value in cross.items()},
        coupling_added_mass_matrix=am.added_mass_matrix(_less(values, fin_added)),
    )


def fin_pairs(design: Design, cb_from_nose_m: float) -> dict[str, FinPair]:
    """The design's fin pairs by component name (a pair the design lacks is absent).

    Parameters
    ----------
    design : Design
        The design (its fins, hull and ``hydro.fin_lift_point``).
    cb_from_nose_m : float
        Centre of buoyancy from the nose tip [m].

    Returns
    -------
    dict of str to FinPair
        ``rudders`` and ``stern_planes``.
    """
    point = design.hydro.fin_lift_point
    given = (
        ("rudders", "rudder", design.fins.rudder),
        ("stern_planes", "stern_plane", design.fins.stern_plane),
    )
    return {
        key: FinPair.of(name, plan, design.hull, cb_from_nose_m, point)
        for key, name, plan in given
        if plan is not None
    }


def body_added_mass(design: Design, strips: HullStrips, geo: Geometry) -> dict[str, float]:
    """The hull's added mass by ``hydro.added_mass`` (strip, end-corrected strip, or 3-D BEM), Xudot by
    ``hydro.axial_added_mass`` (ring sources or the equivalent spheroid; the 3-D BEM's own with ``bem``).

    Parameters
    ----------
    design : Design
        The design (fluid, method, ``hydro.added_mass``, ``hydro.axial_added_mass``).
    strips : HullStrips
        The hull's stations about the CB.
    geo : Geometry
        The bare hull's geometry.

    Returns
    -------
    dict of str to float
        The added-mass derivatives of the bare hull [kg, kg m, kg m²].

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, Eq. 18–20.

    Lamb, H. (1932). Hydrodynamics, §373.

    Hess, J. L., Smith, A. M. O. (1966). Calculation of potential flow about arbitrary bodies.
    Progress in Aeronautical Sciences 8, 1–138.
    """
    rho, model = design.fluid.density_kg_m3, design.hydro.added_mass
    if model == "bem":
        from auvsim_core.hydro.bem import bem_added_mass

        return am.parts_from_matrix(bem_added_mass(design.hull, geo.cb_from_nose_m, rho).matrix)
    corrected = geo if model == "spheroid" else None
    if design.hydro.axial_added_mass == "ring_sources":
        xudot = -ring_sources.axial_added_mass(design.hull, rho)[0]
    else:
        xudot = am.axial_added_mass(geo, rho, design.method, model)
    return am.body_added_mass(strips, rho, corrected) | {"Xudot": xudot}


def body_lift(design: Design, strips: HullStrips, geo: Geometry) -> tuple[dict[str, float], dict[str, float]]:
    """The hull's linear lift by ``hydro.body_lift``: slender-body with separation, or Hoerner's constant.

    Parameters
    ----------
    design : Design
        The design (fluid, ``hydro.body_lift``).
    strips : HullStrips
        The hull's stations about the CB.
    geo : Geometry
        The bare hull's geometry.

    Returns
    -------
    parts : dict of str to float
        ``Yuv``, ``Nuv``, ``Zuw``, ``Muw`` (and the rotary terms of slender-body lift) [SI].
    used : dict of str to float
        The constants the model used, for ``Derivatives.assumptions``: the separation station
        (``body_lift_separation_x_m``, ``body_lift_separation_from_nose_m`` [m]) or Hoerner's
        ``body_lift_cyd_per_rad`` [1/rad] and ``body_lift_x_cp_m`` [m].

    References
    ----------
    Hopkins, E. J. (1951). A semi-empirical method for calculating the pitching moment of bodies of
    revolution at low Mach numbers. NACA RM A51C14.

    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI.
    """
    rho = design.fluid.density_kg_m3
    if design.hydro.body_lift == "hoerner":
        cyd, x_cp = lift.hoerner_body_lift_constants(geo)
        return lift.body_lift(geo, rho), {"body_lift_cyd_per_rad": cyd, "body_lift_x_cp_m": x_cp}
    x0 = lift.separation_station(strips, geo.length_m)
    used = {"body_lift_separation_x_m": x0, "body_lift_separation_from_nose_m": geo.cb_from_nose_m - x0}
    return lift.slender_body_lift(strips, rho, x0), used


@dataclass(frozen=True)
class FinLevers:
    """What the fin incidence terms take from the fin models: lift points, κ and roll arms.

    Parameters
    ----------
    x_r, x_s : float
        Lift points of the rudders and stern planes from the CB, negative aft (0: no pair) [m].
    incidence_ratio : tuple of float
        (κ_r, κ_s), incidence over deflection factor (``FinModel.incidence_ratio``) [-].
    roll_arms : tuple of float
        (y_r, y_s), the roll arms (``FinModel.roll_arm_m``) [m].
    """

    x_r: float
    x_s: float
    incidence_ratio: tuple[float, float]
    roll_arms: tuple[float, float]

    @classmethod
    def of(cls, fins: Mapping[str, lift.FinModel]) -> FinLevers:
        """The levers of the design's fin models.

        Parameters
        ----------
        fins : Mapping[str, FinModel]
            ``rudder`` and ``stern_plane`` models (a pair the design lacks gives x 0, κ 1, arm 0).

        Returns
        -------
        FinLevers
            Their lift points, κ and roll arms.
        """
        r, s = fins.get("rudder"), fins.get("stern_plane")
        return cls(
            0.0 if r is None else r.x_m,
            0.0 if s is None else s.x_m,
            (1.0 if r is None else r.incidence_ratio, 1.0 if s is None else s.incidence_ratio),
            (0.0 if r is None else r.roll_arm_m, 0.0 if s is None else s.roll_arm_m),
        )

    def incidence(self, v: Mapping[str, float]) -> dict[str, float]:
        """:func:`lift.fin_incidence` of ``v`` with these levers.

        Parameters
        ----------
        v : Mapping[str, float]
            Derivatives holding ``Yuudr``, ``Nuudr``, ``Zuuds``, ``Muuds`` [SI].

        Returns
        -------
        dict of str to float
            The fin incidence parts ``Yuv`` … ``Muq`` and ``Kup`` [SI].
        """
        return lift.fin_incidence(v, self.x_r, self.x_s, self.incidence_ratio, self.roll_arms)


def _less(values: Mapping[str, float], part: Mapping[str, float]) -> dict[str, float]:
    """``values`` with ``part`` taken off the names it holds."""
    return {name: value - part.get(name, 0.0) for name, value in values.items()}


def _assemble(
    primary: Mapping[str, float], levers: FinLevers, eq25: bool, uncoupled: Mapping[str, float] | None
) -> dict[str, float]:
    """Every name from the primary parts: + C_A cross terms, + fin incidence, + Eq. 25 linear damping.

    The C_A cross terms come from the added mass less ``uncoupled`` (the fins' with
    ``hydro.fin_coupling = lift``); None: no cross terms at all (a fin pair's own part then).
    """
    p = {name: primary.get(name, 0.0) for name in NAMES}
    coupling = {} if uncoupled is None else am.coupling_terms(_less(p, uncoupled))
    derived = (coupling, levers.incidence(p), damping.linear_damping(p, eq25))
    return {name: p[name] + sum(d.get(name, 0.0) for d in derived) for name in NAMES}


def _resolved_override(override: Mapping[str, float]) -> tuple[dict[str, float], set[str]]:
    """The design's overrides with reciprocal added-mass pairs completed (Yrdot = Nvdot, Zqdot = Mwdot)."""
    out = dict(override)
    for a, b in MIRRORED:
        if a in out and b in out and not math.isclose(out[a], out[b], rel_tol=1e-9, abs_tol=1e-12):
            raise DesignError(
                f"derivatives_override.{b}",
                out[b],
                f"equal to {a} = {out[a]!r} (M_A is symmetric: {a} = {b})",
            )
        if a in out:
            out[b] = out[a]
        elif b in out:
            out[a] = out[b]
    return out, set(out)


def _check_positive_definite(matrix: np.ndarray, override: Mapping[str, float]) -> None:
    """Refuse overrides that make M_A lose positive semi-definiteness (the computed one has it).

    Semi-definite, not definite: a body of revolution without fins has no added mass in roll.
    """
    eig = np.linalg.eigvalsh(matrix)
    if eig.min() < -1e-9 * max(1.0, float(np.abs(eig).max())):
        given = {k: v for k, v in override.items() if k in ADDED_MASS}
        raise DesignError(
            "derivatives_override",
            given,
            f"added-mass values for which M_A is positive semi-definite (smallest eigenvalue "
            f"{eig.min():.4g})",
        )


def _assumptions(
    design: Design,
    geo: Geometry,
    pairs: Mapping[str, FinPair],
    fins: Mapping[str, lift.FinModel],
    section: str,
    eq25: bool,
) -> dict[str, Any]:
    """The constants the estimate used, reported beside the numbers (the body lift's apart)."""
    u, nu, opts = design.speed_m_s, design.fluid.kinematic_viscosity_m2_s, design.hydro
    re = u * geo.length_m / nu
    return {
        "hydro": opts.to_dict(),
        "strip_origin": "centre of buoyancy, x forward",
        "cross_flow_cd_fin": {k: damping.fin_cross_flow_cd(p.planform.taper_ratio) for k, p in pairs.items()},
        "hull_reynolds": re,
        "hull_friction_cf_ittc57": damping.ittc57(re),
        "fin_section": section,
        "fin_x_from_cb_m": {k: p.x_m for k, p in pairs.items()},
        "fin_hull_radius_m": {k: p.hull_radius_m for k, p in pairs.items()},
        "fin_effective_aspect_ratio": {k: fins[p.name].effective_aspect_ratio for k, p in pairs.items()},
        "fin_interference_factors": {
            k: interference_factors(p.hull_radius_m, p.tip_height_m).to_dict() for k, p in pairs.items()
        },
        "fin_roll_arm_m": {k: fins[p.name].roll_arm_m for k, p in pairs.items()},
        "lamb_k1_k2_kprime": list(am.lamb_coefficients(geo.length_to_diameter)),
        "added_mass_end_correction": am.end_corrections(geo) if opts.added_mass == "spheroid" else None,
        "linear_damping": "Eq. 25 at 1 m/s and 1 rad/s" if eq25 else "none",
    }
