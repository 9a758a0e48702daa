"""Lift: fin lift slopes (seed Eq. 27, Hoerner for prestero), stall, fin derivatives and body lift.

A fin whose root meets the hull sees the hull as a reflection plane: both methods take the
effective aspect ratio AR_e = f·AR, f = ``hydro.fin_aspect_ratio_factor`` (2 by default, the
reflection-plane value of Hoerner & Borst 1985, ch. 3; 1 is the paper's literal free fin).

Sign conventions (docs/architecture.md): rudder δr > 0 turns to starboard, so with the fins aft
(x_r < 0) Yuudr < 0 and Nuudr = x_r·Yuudr > 0; stern planes δs > 0 dive, Zuuds < 0 and
Muuds = −x_s·Zuuds < 0. The pair's force is Y = Yuudr u² c(δr_eff), Z = Zuuds u² c(δs_eff) with
c(α) = :meth:`FinModel.normalized_lift` and the effective angles of Eq. 28–29.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from auvsim_core.fins.sections import Section
from auvsim_core.hull.geometry import Geometry
from auvsim_core.hydro.factors import NOMINAL, InputFactors
from auvsim_core.hydro.interference import interference_factors
from auvsim_core.hydro.strips import FinPair, HullStrips

Parts = dict[str, float]

SEED_CUBIC_PER_RAD3 = 2.1
"""The cubic term of paper Eq. 27, C_L = C_Lα δ + 2.1 δ³ [1/rad³]."""

HOERNER_EFFICIENCY = 0.9
"""Hoerner's a ≈ 0.9 in C_Lα = [1/(2πa) + 1/(π AR_e)]⁻¹ (Prestero 2001, after Hoerner & Borst 1985)."""

BODY_LIFT_PER_DEG_PER_LD = 0.003
"""Hoerner's body lift slope c_ydβ = 0.003 (L/D) per degree on d² (Prestero 2001, after Hoerner 1965)."""

BODY_CENTRE_OF_PRESSURE = 0.65
"""Body lift acts at 0.65 L aft of the nose (Prestero 2001, after Hoerner 1965) [-]."""

HOPKINS_X0 = (0.378, 0.527)
"""Hopkins (1951), NACA RM A51C14: the potential flow holds back to x₀/L = 0.378 + 0.527 x₁/L,
x₁ the station (from the nose) where dS/dx is most negative [-]."""


def clipped_cubic(alpha: ArrayLike, k_per_rad2: float, stall_angle_rad: float) -> NDArray[np.float64]:
    """c(α) = a + k a³ with a = clip(α, −α_s, α_s): seed Eq. 27's cubic, held past the stall.

    The one numpy definition of the fin's normalised lift (``FinModel``, ``dynamics.model.FinLift``);
    the compiled kernel's ``_lift`` is held to it by the tests (kernel against the numpy reference).

    Parameters
    ----------
    alpha : ArrayLike
        Effective angle of attack α [rad].
    k_per_rad2 : float
        Cubic coefficient over the lift slope, k = C_L,cubic / C_Lα [1/rad²].
    stall_angle_rad : float
        α_s, past which c is held [rad].

    Returns
    -------
    NDArray[np.float64]
        c(α) [rad], of the shape of ``alpha``.

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, Eq. 27.
    """
    a = np.clip(np.asarray(alpha, dtype=float), -stall_angle_rad, stall_angle_rad)
    return np.asarray(a + k_per_rad2 * a**3, dtype=float)


@dataclass(frozen=True)
class FinModel:
    """The lift of one fin pair, as the simulator needs it (docs/architecture.md).

    Parameters
    ----------
    name : str
        ``rudder`` or ``stern_plane``.
    x_m : float
        Lift point from the CB, negative aft [m].
    area_m2 : float
        Planform area of one fin [m²].
    n_fins : int
        Fins in the pair (2).
    lift_slope_per_rad : float
        3-D lift slope C_Lα of one fin [1/rad].
    cubic_per_rad3 : float
        Cubic coefficient k of C_L = C_Lα α + k α³ (seed 2.1, prestero 0) [1/rad³].
    stall_angle_rad : float
        α_s, past which the lift is held [rad].
    aspect_ratio : float
        Geometric aspect ratio b²/S of one fin [-].
    section : str
        Section name.
    effective_aspect_ratio : float
        f·AR used in the lift slope [-].
    incidence_factor : float
        Lift of the pair with the hull at incidence over that of the free fins [-]:
        K_W(B) + K_B(W), K_W(B) or 1 (``hydro.fin_interference``, ``hydro.interference``).
    deflection_factor : float
        The same for a fin deflection [-]: k_W(B) + k_B(W), k_W(B) or 1.
    roll_arm_m : float
        y_p: the span station from the hull axis whose angle p y_p/u, at the pair's control
        derivative, gives the strip integral's roll damping (:func:`fin_roll_damping`); 0 with
        ``hydro.fin_roll_damping = none`` [m].
    roll_damping : float
        The pair's strip roll damping Kup, K = Kup u p (:func:`fin_roll_damping`) [kg m/rad].
    """

    name: str
    x_m: float
    area_m2: float
    n_fins: int
    lift_slope_per_rad: float
    cubic_per_rad3: float
    stall_angle_rad: float
    aspect_ratio: float
    section: str
    effective_aspect_ratio: float = 0.0
    incidence_factor: float = 1.0
    deflection_factor: float = 1.0
    roll_arm_m: float = 0.0
    roll_damping: float = 0.0

    @property
    def incidence_ratio(self) -> float:
        """κ = incidence over deflection factor: the effective angle is δ + κ·(incidence angle) [-]."""
        return self.incidence_factor / self.deflection_factor

    def normalized_lift(self, alpha: ArrayLike) -> NDArray[np.float64]:
        """c(α) = C_L(α)/C_Lα at the effective angle α (array in, array out).

        With k = cubic_per_rad3 / lift_slope_per_rad and α_s = stall_angle_rad:
        c(α) = α + k α³ for |α| ≤ α_s, and c(α) = sign(α)(α_s + k α_s³) beyond (held, never growing).
        c is odd, c′(0) = 1, and monotone on [−α_s, α_s] for k ≥ 0.

        Parameters
        ----------
        alpha : ArrayLike
            Effective angle of attack α [rad].

        Returns
        -------
        NDArray[np.float64]
            c(α) [rad] (:func:`clipped_cubic`).
        """
        return clipped_cubic(alpha, self.cubic_per_rad3 / self.lift_slope_per_rad, self.stall_angle_rad)

    def to_dict(self) -> dict[str, float | int | str]:
        """The JSON of the pair's lift model (``Derivatives.to_dict()["fins"]``).

        Returns
        -------
        dict of str to float, int or str
            The fields above by name, and ``stall_angle_deg`` [deg].
        """
        return {
            "name": self.name,
            "x_m": self.x_m,
            "area_m2": self.area_m2,
            "n_fins": self.n_fins,
            "lift_slope_per_rad": self.lift_slope_per_rad,
            "cubic_per_rad3": self.cubic_per_rad3,
            "stall_angle_rad": self.stall_angle_rad,
            "stall_angle_deg": math.degrees(self.stall_angle_rad),
            "aspect_ratio": self.aspect_ratio,
            "effective_aspect_ratio": self.effective_aspect_ratio,
            "incidence_factor": self.incidence_factor,
            "deflection_factor": self.deflection_factor,
            "roll_arm_m": self.roll_arm_m,
            "roll_damping": self.roll_damping,
            "section": self.section,
        }


def seed_lift_slope(pair: FinPair, section: Section, ar_factor: float = 1.0) -> float:
    """Paper Eq. 27's linear part: C_Lα = 2π AR (1 − 3 (t/c)²) / (2.6 + cos Ω √(2 + AR²/cos²Ω)).

    AR = f b²/S, the effective aspect ratio of one exposed fin (f = ``ar_factor``; the paper's
    literal reading is f = 1), Ω the quarter-chord sweep, t/c the section's thickness ratio.

    Parameters
    ----------
    pair : FinPair
        The fin pair (its planform: aspect ratio and sweep).
    section : Section
        The fin section (its thickness ratio t/c).
    ar_factor : float
        Effective over geometric aspect ratio f [-].

    Returns
    -------
    float
        C_Lα of one fin [1/rad].

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, Eq. 27.
    """
    ar = ar_factor * pair.planform.aspect_ratio
    cos_o = math.cos(pair.planform.sweep_rad)
    tc = section.thickness_ratio
    return 2.0 * math.pi * ar * (1.0 - 3.0 * tc * tc) / (2.6 + cos_o * math.sqrt(2.0 + ar * ar / cos_o**2))


def prestero_lift_slope(pair: FinPair, ar_factor: float = 2.0) -> float:
    """Hoerner's C_Lα = [1/(2π a) + 1/(π AR_e)]⁻¹, AR_e = f AR (f = 2: the hull as reflection plane).

    Prestero (2001), after Hoerner & Borst (1985); a = :data:`HOERNER_EFFICIENCY`.

    Parameters
    ----------
    pair : FinPair
        The fin pair (its planform's aspect ratio).
    ar_factor : float
        Effective over geometric aspect ratio f [-].

    Returns
    -------
    float
        C_Lα of one fin [1/rad].

    References
    ----------
    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI.

    Hoerner, S. F., Borst, H. V. (1985). Fluid-Dynamic Lift, ch. 3.
    """
    ar_e = ar_factor * pair.planform.aspect_ratio
    return 1.0 / (1.0 / (2.0 * math.pi * HOERNER_EFFICIENCY) + 1.0 / (math.pi * ar_e))


def fin_model(
    pair: FinPair,
    section: Section,
    method: str,
    ar_factor: float = 2.0,
    interference: str = "none",
    roll_damping: str = "none",
    rho: float = 1026.0,
    input_factors: InputFactors = NOMINAL,
) -> FinModel:
    """The :class:`FinModel` of ``pair`` for ``method`` (seed: Eq. 27 with its cubic; prestero: Hoerner).

    Parameters
    ----------
    pair : FinPair
        The fin pair.
    section : Section
        The fin section (thickness ratio, stall angle).
    method : str
        ``seed`` (:func:`seed_lift_slope` and the cubic 2.1 α³) or ``prestero``
        (:func:`prestero_lift_slope`, linear).
    ar_factor : float
        Effective over geometric aspect ratio f of a hull-mounted fin [-].
    interference : str
        ``hydro.fin_interference``: ``none``, ``fin`` or ``fin_body`` (``hydro.interference``).
    roll_damping : str
        ``hydro.fin_roll_damping``: ``none`` or ``strip`` (:func:`fin_roll_damping`).
    rho : float
        Water density ρ, for the roll damping [kg/m³].
    input_factors : InputFactors
        Factors on the lift slope and the interference increment (an uncertainty sample);
        :data:`NOMINAL`: none.

    Returns
    -------
    FinModel
        The pair's lift model.

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, Eq. 27.

    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI.

    Pitts, W. C., Nielsen, J. N., Kaattari, G. E. (1957). NACA Report 1307.
    """
    seed = method == "seed"
    slope = seed_lift_slope(pair, section, ar_factor) if seed else prestero_lift_slope(pair, ar_factor)
    slope *= input_factors.fin_lift_slope
    factors = interference_factors(pair.hull_radius_m, pair.tip_height_m)
    deflection = input_factors.interference(factors.deflection(interference))
    kup = fin_roll_damping(pair, slope, rho) if roll_damping == "strip" else 0.0
    area = pair.planform.area_m2
    # y_p² = Kup / Yuudr: the arm at which the pair's control derivative gives the strip integral
    arm = math.sqrt(pair.roll_moment_of_chord() / (area * deflection)) if roll_damping == "strip" else 0.0
    return FinModel(
        name=pair.name,
        x_m=pair.x_m,
        area_m2=area,
        n_fins=pair.n_fins,
        lift_slope_per_rad=slope,
        cubic_per_rad3=SEED_CUBIC_PER_RAD3 if seed else 0.0,
        stall_angle_rad=section.stall_angle_rad,
        aspect_ratio=pair.planform.aspect_ratio,
        section=section.name,
        effective_aspect_ratio=ar_factor * pair.planform.aspect_ratio,
        incidence_factor=input_factors.interference(factors.incidence(interference)),
        deflection_factor=deflection,
        roll_arm_m=arm,
        roll_damping=kup,
    )


def fin_roll_damping(pair: FinPair, lift_slope_per_rad: float, rho: float) -> float:
    """The pair's roll damping from its lift, a strip integral along the span: Kup, K = Kup u p.

    A span station at y from the hull axis of a rolling vehicle sees the extra angle p y/u; its lift
    ½ρu² c(y) C_Lα p y/u, with the lever y, gives the moment −½ρ u p C_Lα c(y) y² dy, so for n fins

        Kup = −n ½ ρ C_Lα ∫_R^(R+b) c(y) y² dy

    (strip theory at the fin's 3-D lift slope, the form of Barrowman 1967's fin roll damping; no
    interference factor: NACA 1307's are for incidence and deflection, not roll).

    Parameters
    ----------
    pair : FinPair
        The fin pair (its planform and the hull radius at the fins).
    lift_slope_per_rad : float
        C_Lα of one fin [1/rad].
    rho : float
        Water density ρ [kg/m³].

    Returns
    -------
    float
        Kup [kg m/rad], < 0.

    References
    ----------
    Barrowman, J. S. (1967). The practical calculation of the aerodynamic characteristics of slender
    finned vehicles. MS thesis, Catholic University of America (the fins' roll damping).
    """
    return -pair.n_fins * 0.5 * rho * lift_slope_per_rad * pair.roll_moment_of_chord()


def fin_lift_derivatives(fin: FinModel, rho: float) -> Parts:
    """Control derivatives of a pair, Eq. 26 with n fins: L = n ½ ρ S C_Lα k u² δ.

    k is the pair's deflection factor (k_W(B) + k_B(W) of NACA 1307, or 1: ``FinModel``).

    Rudders: Yuudr = −n ½ρ S C_Lα < 0, Nuudr = x_r Yuudr > 0. Stern planes: Zuuds = −n ½ρ S C_Lα < 0,
    Muuds = −x_s Zuuds < 0 (for fins aft of the CB).

    Parameters
    ----------
    fin : FinModel
        The pair's lift model.
    rho : float
        Water density ρ [kg/m³].

    Returns
    -------
    dict of str to float
        ``Yuudr`` [kg/(m rad)] and ``Nuudr`` [kg/rad] for the rudders, ``Zuuds`` and ``Muuds`` for
        the stern planes.

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, Eq. 26.
    """
    force = -fin.n_fins * 0.5 * rho * fin.area_m2 * fin.lift_slope_per_rad * fin.deflection_factor
    if fin.name == "rudder":
        return {"Yuudr": force, "Nuudr": fin.x_m * force}
    return {"Zuuds": force, "Muuds": -fin.x_m * force}


def fin_incidence(
    v: Mapping[str, float],
    x_r: float,
    x_s: float,
    incidence_ratio: tuple[float, float] = (1.0, 1.0),
    roll_arms: tuple[float, float] = (0.0, 0.0),
) -> Parts:
    """The parts of Yuv … Muq (and Kup) that fin lift from the vehicle's motion gives (Eq. 28–29 linearised).

    δr_eff ≈ δr + κ_r (v + x_r r)/u and δs_eff ≈ δs + κ_s (w − x_s q)/u, κ the pair's incidence over
    deflection factor (NACA 1307; 1 without interference), so Yuv_f = κ_r Yuudr, Yur_f = κ_r Yuudr x_r,
    Nuv_f = κ_r Nuudr, Nur_f = κ_r Nuudr x_r, Zuw_f = κ_s Zuuds, Zuq_f = −κ_s Zuuds x_s,
    Muw_f = κ_s Muuds, Muq_f = −κ_s Muuds x_s. Each fin of a pair at the roll arm y_p sees ±p y_p/u in
    addition, so Kup_f = Yuudr y_r² + Zuuds y_s² (:func:`fin_roll_damping`).

    Parameters
    ----------
    v : Mapping[str, float]
        Derivatives holding ``Yuudr``, ``Nuudr``, ``Zuuds``, ``Muuds`` [SI, see sname.UNITS].
    x_r : float
        Rudders' lift point from the CB, negative aft [m].
    x_s : float
        Stern planes' lift point from the CB, negative aft [m].
    incidence_ratio : tuple of float
        (κ_r, κ_s) [-].
    roll_arms : tuple of float
        (y_r, y_s), the pairs' roll arms (``FinModel.roll_arm_m``) [m].

    Returns
    -------
    dict of str to float
        ``Yuv``, ``Yur``, ``Nuv``, ``Nur``, ``Zuw``, ``Zuq``, ``Muw``, ``Muq``, ``Kup`` [SI, see sname.UNITS].

    References
    ----------
    Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
    26(12), 935–947, Eq. 28–29.
    """
    kr, ks = incidence_ratio
    yr, ys = roll_arms
    return {
        "Yuv": kr * v["Yuudr"],
        "Yur": kr * v["Yuudr"] * x_r,
        "Nuv": kr * v["Nuudr"],
        "Nur": kr * v["Nuudr"] * x_r,
        "Zuw": ks * v["Zuuds"],
        "Zuq": -ks * v["Zuuds"] * x_s,
        "Muw": ks * v["Muuds"],
        "Muq": -ks * v["Muuds"] * x_s,
        "Kup": v["Yuudr"] * yr * yr + v["Zuuds"] * ys * ys,
    }


def hoerner_body_lift_constants(geometry: Geometry) -> tuple[float, float]:
    """Hoerner's body lift slope c_ydβ = 0.003 (L/D) per degree and its centre of pressure, 0.65 L.

    Parameters
    ----------
    geometry : Geometry
        The bare hull's geometry (L/D, L and the CB).

    Returns
    -------
    tuple of float
        (c_ydβ [1/rad], x_cp from the CB, forward positive [m]).

    References
    ----------
    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI.

    Hoerner, S. F. (1965). Fluid-Dynamic Drag.
    """
    cyd = BODY_LIFT_PER_DEG_PER_LD * geometry.length_to_diameter * 180.0 / math.pi  # per rad
    x_cp = geometry.cb_from_nose_m - BODY_CENTRE_OF_PRESSURE * geometry.length_m
    return cyd, x_cp


def body_lift(geometry: Geometry, rho: float) -> Parts:
    """Hoerner body lift: Yuv = Zuw = −½ ρ D² c_ydβ, acting at x_cp (0.65 L from the nose).

    c_ydβ = 0.003 (L/D) per degree (Prestero 2001, after Hoerner 1965). Moments about the CB:
    Nuv = x_cp Yuv, Muw = −x_cp Zuw; no rotary terms.

    Parameters
    ----------
    geometry : Geometry
        The bare hull's geometry.
    rho : float
        Water density ρ [kg/m³].

    Returns
    -------
    dict of str to float
        ``Yuv``, ``Zuw`` [kg/m] and ``Nuv``, ``Muw`` [kg].

    References
    ----------
    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI.

    Hoerner, S. F. (1965). Fluid-Dynamic Drag.
    """
    cyd, x_cp = hoerner_body_lift_constants(geometry)
    force = -0.5 * rho * geometry.diameter_m**2 * cyd
    return {"Yuv": force, "Zuw": force, "Nuv": x_cp * force, "Muw": -x_cp * force}


def separation_station(strips: HullStrips, length_m: float) -> float:
    """x₀: where the slender-body potential lift ends (Hopkins 1951).

    x₁ is the station of the most negative dS/dx along the hull from the nose (S = π R²), and
    x₀/L = 0.378 + 0.527 x₁/L, both from the nose; never past the tail.

    Parameters
    ----------
    strips : HullStrips
        The hull's stations about the CB.
    length_m : float
        Hull length L [m].

    Returns
    -------
    float
        x₀ from the CB, forward positive [m].

    References
    ----------
    Hopkins, E. J. (1951). A semi-empirical method for calculating the pitching moment of bodies of
    revolution at low Mach numbers. NACA RM A51C14.
    """
    x = strips.x_m  # from the CB, decreasing nose → tail
    s = math.pi * strips.r_m**2
    xi = x[0] - x  # from the nose
    slope = np.gradient(s, xi)
    x1 = float(xi[int(np.argmin(slope))])
    x0 = min(HOPKINS_X0[0] * length_m + HOPKINS_X0[1] * x1, float(xi[-1]))
    return float(x[0] - x0)


def slender_body_lift(strips: HullStrips, rho: float, x0: float) -> Parts:
    """Body lift of slender-body theory with the flow separated aft of x₀.

    A section moving sideways with V(x) = v + x r at forward speed u carries the fluid momentum
    m_a V, m_a = π ρ R² (Munk 1924); in steady motion the section force is f = u d(m_a V)/dx
    (x forward). Over the whole closed body this gives no force and the Munk moments, which the
    added-mass Coriolis terms C_A(ν)ν already carry. Aft of the separation station x₀ the potential
    flow does not hold (Allen & Perkins 1951, Hopkins 1951): the parts returned here take its share
    out, so that the hull's linear terms are those of the potential flow ahead of x₀ alone:

        Yuv = −m_a(x₀),            Nuv = −x₀ m_a(x₀) + ∫_tail^x₀ m_a dx,
        Yur = −x₀ m_a(x₀),         Nur = −x₀² m_a(x₀) + ∫_tail^x₀ x m_a dx,

    and in the vertical plane (w − x q) Zuw = Yuv, Muw = −Nuv, Zuq = −Yur, Muq = Nur. The viscous
    cross flow aft of x₀ is the quadratic cross-flow drag (``damping.py``).

    Parameters
    ----------
    strips : HullStrips
        The hull's stations about the CB.
    rho : float
        Water density ρ [kg/m³].
    x0 : float
        Separation station from the CB, forward positive (:func:`separation_station`) [m].

    Returns
    -------
    dict of str to float
        ``Yuv``, ``Nuv``, ``Yur``, ``Nur``, ``Zuw``, ``Muw``, ``Zuq``, ``Muq`` [SI, see sname.UNITS].

    References
    ----------
    Munk, M. M. (1924). The aerodynamic forces on airship hulls. NACA Report 184.

    Allen, H. J., Perkins, E. W. (1951). A study of effects of viscosity on flow over slender inclined
    bodies of revolution. NACA Report 1048.

    Hopkins, E. J. (1951). A semi-empirical method for calculating the pitching moment of bodies of
    revolution at low Mach numbers. NACA RM A51C14.
    """
    x = strips.x_m
    ma = math.pi * rho * strips.r_m**2
    ma0 = float(np.interp(x0, x[::-1], ma[::-1]))
    aft = x < x0
    xa, maa = np.concatenate([[x0], x[aft]]), np.concatenate([[ma0], ma[aft]])  # x₀ → tail
    i0 = float(np.sum(0.5 * (maa[1:] + maa[:-1]) * (xa[:-1] - xa[1:])))
    i1 = float(np.sum(0.5 * (xa[1:] * maa[1:] + xa[:-1] * maa[:-1]) * (xa[:-1] - xa[1:])))
    yuv = -ma0
    nuv = -x0 * ma0 + i0
    yur = -x0 * ma0
    nur = -x0 * x0 * ma0 + i1
    return {"Yuv": yuv, "Nuv": nuv, "Yur": yur, "Nur": nur, "Zuw": yuv, "Muw": -nuv, "Zuq": -yur, "Muq": nur}
