"""Open-loop stability of the straight level run: ``stability(derivatives, design, speed_m_s) -> Stability``.

The model of ``dynamics/model.py``,

    M_RB ν̇ + C_RB(ν)ν + g(η) + M_A ν̇ + C_A(ν)ν + D ν = τ,

linearised about the straight level run at speed U (u = U, v = w = p = q = r = 0, φ = θ = 0,
fins at zero, propeller trimmed), split into the two classic decoupled planes (Fossen 2011,
§7.5, the linear manoeuvring and diving models; Prestero 2001, ch. 5). With the derivative
totals of ``Derivatives.values`` (they already hold the C_A cross terms and the fin incidence):

    Y_v = Yv + Yuv U,   Y_r = Yur U,   N_v = Nuv U,   N_r = Nr + Nur U
    Z_w = Zw + Zuw U,   Z_q = Zuq U,   M_w = Muw U,   M_q = Mq + Muq U

(the force model has no linear Yr, Nv, Zq, Mw terms; Eq. 25's Yv, Nr, Zw, Mq are speed-independent;
the quadratic terms Yvv, Yrr, … vanish in the linearisation about v = r = 0). The rigid-body
Coriolis term C_RB(ν)ν of M_RB about the CB with r_g = (x_g, 0, z_g), linearised, moves
−m U r into Y, −m x_g U r into N, +m U q into Z and −m x_g U q into M.

Horizontal (sway–yaw), x = (v, r):

    [[m − Yvdot, m x_g − Yrdot], [m x_g − Nvdot, Izz − Nrdot]] ẋ = [[Y_v, Y_r − m U], [N_v, N_r − m x_g U]] x

Vertical (heave–pitch), x = (w, q, θ), with the restoring moment of g(η) for small θ about the CB,
M = −z_g W θ (Fossen 2011, Eq. 4.6; x_g W and W − B enter only as constant terms at θ = 0, and
W − B in surge, which is not in this model):

    [[m − Zwdot, −m x_g − Zqdot, 0], [−m x_g − Mwdot, Iyy − Mqdot, 0], [0, 0, 1]] ẋ
        = [[Z_w, Z_q + m U, 0], [M_w, M_q − m x_g U, −z_g W], [0, 1, 0]] x

Left out on purpose, and stated in every result: the heading ψ (a root at 0 in the horizontal
plane), the depth z (a root at 0 in the vertical plane), the roll coupling of the sway–yaw model
(through −m z_g in M_RB, the z_g terms of C_RB and (W − B) φ in g; reported as a check beside the
verdict, ``with_roll``) and the surge coupling of the heave–pitch model (through m z_g in M_RB).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from auvsim_core.design import MAX_SPEED_M_S
from auvsim_core.errors import DesignError

if TYPE_CHECKING:
    from auvsim_core.design import Design
    from auvsim_core.hydro.derivatives import Derivatives

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


MIN_SPEED_M_S = 0.01
"""Smallest speed accepted [m/s]: the roots scale with U, and a subnormal U overflows the indices."""

ZERO_ROOT_TOLERANCE = 1e-9
"""A root with |Re λ| ≤ this × max |λ| of its plane counts as a root at 0 (marginal, not stable)."""

HORIZONTAL_STATES = ("v_m_s", "r_rad_s")
VERTICAL_STATES = ("w_m_s", "q_rad_s", "theta_rad")

COEFFICIENT_UNITS = {
    "Y_v": "kg/s",
    "Y_r": "kg m/(s rad)",
    "N_v": "kg m/s",
    "N_r": "kg m^2/(s rad)",
    "Z_w": "kg/s",
    "Z_q": "kg m/(s rad)",
    "M_w": "kg m/s",
    "M_q": "kg m^2/(s rad)",
    "M_theta": "N m/rad",
}

INDEX_UNIT = "kg^2 m^2/s^2"
"""Unit of C_h and C_v (Y_v N_r: kg/s × kg m²/s)."""


@dataclass(frozen=True)
class PlaneStability:
    """The linear model of one plane, M ẋ = A x, and what its roots say.

    Parameters
    ----------
    plane : str
        ``horizontal`` (sway–yaw) or ``vertical`` (heave–pitch).
    states : tuple[str, ...]
        The state names of x, with their units.
    mass_matrix : (n, n) array
        M [kg, kg m, kg m², 1 for θ].
    system_matrix : (n, n) array
        A [kg/s, kg m/s, …, N m/rad].
    coefficients : dict[str, float]
        The linear coefficients at U (Y_v = Yv + Yuv U, …) [SI].
    eigenvalues : (n,) complex array
        Roots of det(λM − A), sorted by real part, then imaginary [1/s].
    polynomial : tuple[float, ...]
        det(λM − A), highest power first [kg² m²/s^k] (``hurwitz_units``).
    index : float
        The classic speed-only stability index, det A of the (v, r) or (w, q) part [kg² m²/s²].
    index_nondimensional : float
        ``index`` in the prime system (½ρL²U, ½ρL³U, ½ρL⁴U) [-].
    hurwitz : dict[str, float]
        The Routh–Hurwitz quantities, all > 0 ⇔ every Re λ < 0.
    neutral_point_m : float
        x of the neutral point from the CB, positive forward [m].
    static_margin_m : float
        x_g − x_np, positive when the neutral point lies aft of the CG [m].
    length_m : float
        Hull length L [m].
    extra : dict[str, Any]
        Further JSON keys of the plane (what is omitted; the vertical restoring terms).
    """

    plane: str
    states: tuple[str, ...]
    mass_matrix: FloatArray
    system_matrix: FloatArray
    coefficients: dict[str, float]
    eigenvalues: ComplexArray
    polynomial: tuple[float, ...]
    index: float
    index_nondimensional: float
    hurwitz: dict[str, float]
    neutral_point_m: float
    static_margin_m: float
    length_m: float
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def tolerance_per_s(self) -> float:
        """|Re λ| at or below which a root counts as 0 [1/s] (:data:`ZERO_ROOT_TOLERANCE` × max |λ|)."""
        return _zero_tolerance(self.eigenvalues)

    @property
    def stable(self) -> bool:
        """Every root's real part < 0 (a root at 0 within the tolerance is not stable)."""
        return _all_decay(self.eigenvalues)

    @property
    def marginal(self) -> bool:
        """No root in the right half plane, but one at 0 (within the tolerance)."""
        re = self.eigenvalues.real
        tol = self.tolerance_per_s
        return bool(np.all(re <= tol) and np.any(np.abs(re) <= tol))

    @property
    def hurwitz_units(self) -> dict[str, str]:
        """Units of ``hurwitz``: a_k of det(λM − A) of degree n is in kg² m²/s^(n−k) (θ's row is unitless)."""
        n = len(self.polynomial) - 1
        units = {
            f"a{k}": "kg^2 m^2" + ("" if k == n else f"/s^{n - k}" if n - k > 1 else "/s")
            for k in range(n + 1)
        }
        if n == 3:
            units["a2*a1-a3*a0"] = "kg^4 m^4/s^3"
        return units

    @property
    def state_matrix(self) -> FloatArray:
        """M⁻¹A [1/s, …]: ẋ = M⁻¹A x."""
        return np.asarray(np.linalg.solve(self.mass_matrix, self.system_matrix), dtype=float)

    @property
    def words(self) -> tuple[str, str, str]:
        """The verdict's words for stable, unstable and marginal in this plane."""
        if self.plane == "horizontal":
            return ("directionally stable", "directionally unstable", "directionally neutral")
        return ("stable in heave-pitch", "unstable in heave-pitch", "neutral in heave-pitch")

    @property
    def verdict(self) -> str:
        """One plain sentence: stable or not, and the root that decides it."""
        lam = self.eigenvalues
        tol = self.tolerance_per_s
        if self.stable:
            slowest = lam[np.argmax(lam.real)]
            period = f", period {2 * math.pi / abs(slowest.imag):.3g} s" if abs(slowest.imag) > tol else ""
            return f"{self.words[0]}: slowest root {_root_text(slowest)} ({_time_text(slowest)}{period})"
        unstable = lam[lam.real > tol]
        if unstable.size == 0:
            return f"{self.words[2]}: a root at 0 /s (no restoring: a disturbance stays)"
        worst = unstable[np.argmax(unstable.real)]
        real = unstable[np.abs(unstable.imag) <= tol]
        if abs(worst.imag) <= tol:
            count = {1: "one real root", 2: "two real roots"}.get(real.size, f"{real.size} real roots")
            what = (
                f"{count} at {_root_text(worst)}"
                if real.size == 1
                else f"{count}, the largest {_root_text(worst)}"
            )
        else:
            what = f"oscillatory, roots {_root_text(worst)} (period {2 * math.pi / abs(worst.imag):.3g} s)"
        return f"{self.words[1]}: {what} ({_time_text(worst)})"

    @property
    def index_name(self) -> str:
        """``C_h`` (horizontal) or ``C_v`` (vertical), the index's classic symbol."""
        return "C_h" if self.plane == "horizontal" else "C_v"

    @property
    def reason(self) -> str:
        """Why, in terms of the index and the neutral point."""
        where = "ahead of" if self.static_margin_m < 0 else "aft of"
        margin = f"static margin {self.static_margin_m / self.length_m:+.3f} L"
        np_text = f"the neutral point lies {abs(self.static_margin_m):.3g} m {where} the CG ({margin})"
        failed = [k for k, v in self.hurwitz.items() if not v > 0]
        cond = "all Routh-Hurwitz terms > 0" if not failed else f"Routh-Hurwitz {', '.join(failed)} not > 0"
        return f"{self.index_name} {'> 0' if self.index > 0 else '<= 0'}; {cond}; {np_text}"

    def to_dict(self) -> dict[str, Any]:
        """JSON of this plane (units in the key names where physical).

        Returns
        -------
        dict of str to Any
            Roots, verdict and reason, index, Routh–Hurwitz terms, neutral point, static margin,
            coefficients with their units, M, A and M⁻¹A, and the ``extra`` keys.
        """
        return {
            "states": list(self.states),
            "eigenvalues": _roots_json(self.eigenvalues),
            "eigenvalue_unit": "1/s",
            "stable": self.stable,
            "marginal": self.marginal,
            "zero_root_tolerance_per_s": self.tolerance_per_s,
            "verdict": self.verdict,
            "reason": self.reason,
            "index": self.index,
            "index_unit": INDEX_UNIT,
            "index_nondimensional": self.index_nondimensional,
            "hurwitz": dict(self.hurwitz),
            "hurwitz_units": self.hurwitz_units,
            "characteristic_polynomial": list(self.polynomial),
            "neutral_point_from_cb_m": self.neutral_point_m,
            "neutral_point_fraction_of_length": self.neutral_point_m / self.length_m,
            "static_margin_m": self.static_margin_m,
            "static_margin_fraction_of_length": self.static_margin_m / self.length_m,
            "coefficients": dict(self.coefficients),
            "coefficient_units": {k: COEFFICIENT_UNITS[k] for k in self.coefficients},
            "mass_matrix": self.mass_matrix.tolist(),
            "system_matrix": self.system_matrix.tolist(),
            "state_matrix_per_s": self.state_matrix.tolist(),
            **self.extra,
        }


@dataclass(frozen=True)
class Stability:
    """Open-loop stability of the straight level run of one design at one speed.

    Parameters
    ----------
    design_name, method : str
        The design's name and derivative method.
    speed_m_s : float
        The speed U of the straight run [m/s].
    derivatives_speed_m_s : float
        The speed the derivatives were estimated at [m/s].
    horizontal, vertical : PlaneStability
        Sway–yaw and heave–pitch.
    user_given : tuple[str, ...]
        Derivative names the design overrode.
    """

    design_name: str
    method: str
    speed_m_s: float
    derivatives_speed_m_s: float
    horizontal: PlaneStability
    vertical: PlaneStability
    user_given: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        """The JSON of ``auvsim stability --format json`` and ``GET /designs/{id}/stability``.

        Returns
        -------
        dict of str to Any
            The design, method, speeds, both planes (:meth:`PlaneStability.to_dict`), the
            user-given names and the model's assumptions in words.
        """
        return {
            "design": self.design_name,
            "method": self.method,
            "speed_m_s": self.speed_m_s,
            "derivatives_speed_m_s": self.derivatives_speed_m_s,
            "horizontal": self.horizontal.to_dict(),
            "vertical": self.vertical.to_dict(),
            "user_given": list(self.user_given),
            "model": MODEL_TEXT,
        }

    def to_text(self) -> str:
        """A plain-text table: per plane the roots, indices, neutral point and verdict.

        Returns
        -------
        str
            The table, the model's assumptions as comments at the end, ending in a newline.
        """
        lines = [
            f"# stability of the straight level run: {self.design_name} ({self.method}), "
            f"U = {self.speed_m_s:g} m/s (derivatives at {self.derivatives_speed_m_s:g} m/s)",
        ]
        if self.user_given:
            lines.append(f"# user-given derivatives: {', '.join(self.user_given)}")
        for plane in (self.horizontal, self.vertical):
            lines += ["", TITLES[plane.plane]]
            rows: list[tuple[str, str, str]] = [
                (f"eigenvalue {i + 1}", _root_text(z, pair=False).removesuffix(" /s"), "1/s")
                for i, z in enumerate(plane.eigenvalues)
            ]
            index_name = plane.index_name
            rows += [
                ("stable", "yes" if plane.stable else "no", ""),
                (f"index {index_name}", f"{plane.index:.6g}", INDEX_UNIT),
                (f"index {index_name}'", f"{plane.index_nondimensional:.6g}", "-"),
                *((f"hurwitz {k}", f"{v:.6g}", plane.hurwitz_units[k]) for k, v in plane.hurwitz.items()),
                ("neutral point from CB", f"{plane.neutral_point_m:+.4f}", "m"),
                ("static margin x_g - x_np", f"{plane.static_margin_m:+.4f}", "m"),
                ("static margin / L", f"{plane.static_margin_m / plane.length_m:+.4f}", "-"),
            ]
            lines += [f"  {label:<28} {value:>24}  {unit}" for label, value, unit in rows]
            lines += [f"  verdict: {plane.verdict}", f"  why: {plane.reason}"]
            if "with_roll" in plane.extra:
                roll = plane.extra["with_roll"]
                word = "stable" if roll["stable"] else "unstable"
                largest = roll["largest_real_part_per_s"]
                lines.append(f"  check with roll (v, p, r, phi): {word}, largest real part {largest:+.4g} /s")
        lines += ["", *(f"# {line}" for line in MODEL_TEXT)]
        return "\n".join(lines) + "\n"


TITLES = {"horizontal": "horizontal (sway-yaw: v, r)", "vertical": "vertical (heave-pitch: w, q, theta)"}

MODEL_TEXT = (
    "linearised about u = U, all else 0, fins at 0, propeller trimmed (docs/stability.md)",
    "horizontal: M_h [v' r'] = A_h [v r]; heading psi omitted (it only adds a root at 0); "
    "roll coupling not in the verdict (with_roll: the check with it)",
    "vertical: M_v [w' q' theta'] = A_v [w q theta], restoring -z_g W theta; depth z omitted (a root at 0), "
    "surge coupling omitted",
    "C_h = Y_v (N_r - m x_g U) - N_v (Y_r - m U); with a1 > 0: C_h > 0 <=> stable "
    "(2x2 Routh-Hurwitz: a2, a1, a0 > 0)",
    "C_v = Z_w (M_q - m x_g U) - M_w (Z_q + m U): speed-only index; a1 = C_v + z_g W (m - Zwdot) includes "
    "the restoring moment; stable <=> a3, a2, a1, a0 > 0 and a2 a1 - a3 a0 > 0",
    f"a root with |Re| <= {ZERO_ROOT_TOLERANCE:g} x max|root| of its plane counts as 0 (not stable)",
)


def stability(derivatives: Derivatives, design: Design, speed_m_s: float = 1.0) -> Stability:
    """Eigenvalues, indices, neutral points and verdicts of the straight level run at ``speed_m_s``.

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

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, §7.5
    and Eq. 4.6.

    Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
    autonomous underwater vehicle. MS thesis, MIT/WHOI, ch. 5.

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
    v = derivatives.values
    mp = derivatives.mass_properties
    m, xg, zg, weight = mp.mass_kg, mp.xg_m, mp.zg_m, mp.weight_n
    length = derivatives.geometry.length_m
    rho = design.fluid.density_kg_m3
    index_scale = (0.5 * rho) ** 2 * length**6 * u**2  # the prime system's (½ρL³U)²

    # sway-yaw (Fossen 2011 §7.5; Prestero 2001 ch. 5): totals at U, rigid-body Coriolis -m U r, -m x_g U r
    yv, yr = v["Yv"] + v["Yuv"] * u, v["Yur"] * u
    nv, nr = v["Nuv"] * u, v["Nr"] + v["Nur"] * u
    m_h = np.array([[m - v["Yvdot"], m * xg - v["Yrdot"]], [m * xg - v["Nvdot"], mp.izz_kg_m2 - v["Nrdot"]]])
    a_h = np.array([[yv, yr - m * u], [nv, nr - m * xg * u]])
    c_h = float(np.linalg.det(a_h))  # = Y_v (N_r − m x_g U) − N_v (Y_r − m U)
    poly_h = _char_poly(m_h, a_h)
    x_np_h = nv / yv  # N = x_np Y for a side slip v (moment-to-force ratio)
    horizontal = PlaneStability(
        plane="horizontal",
        states=HORIZONTAL_STATES,
        mass_matrix=m_h,
        system_matrix=a_h,
        coefficients={"Y_v": yv, "Y_r": yr, "N_v": nv, "N_r": nr},
        eigenvalues=_roots(m_h, a_h),
        polynomial=poly_h,
        index=c_h,
        index_nondimensional=c_h / index_scale,
        hurwitz={"a2": poly_h[0], "a1": poly_h[1], "a0": poly_h[2]},
        neutral_point_m=x_np_h,
        static_margin_m=xg - x_np_h,
        length_m=length,
        extra={
            "omitted": "heading psi (a root at 0); roll p, phi (see with_roll)",
            "with_roll": _with_roll(derivatives, m_h, a_h, u),
        },
    )

    # heave-pitch (Fossen 2011 §7.5): rigid-body Coriolis +m U q, −m x_g U q; restoring −z_g W θ (Eq. 4.6)
    zw, zq = v["Zw"] + v["Zuw"] * u, v["Zuq"] * u
    mw, mq = v["Muw"] * u, v["Mq"] + v["Muq"] * u
    k_theta = -zg * weight
    m_v = np.array(
        [
            [m - v["Zwdot"], -m * xg - v["Zqdot"], 0.0],
            [-m * xg - v["Mwdot"], mp.iyy_kg_m2 - v["Mqdot"], 0.0],
            [0.0, 0.0, 1.0],
        ]
    )
    a_v = np.array([[zw, zq + m * u, 0.0], [mw, mq - m * xg * u, k_theta], [0.0, 1.0, 0.0]])
    c_v = zw * (mq - m * xg * u) - mw * (zq + m * u)
    poly_v = _char_poly(m_v, a_v)
    a3, a2, a1, a0 = poly_v
    x_np_v = -mw / zw  # M = −x_np Z for a heave velocity w
    vertical = PlaneStability(
        plane="vertical",
        states=VERTICAL_STATES,
        mass_matrix=m_v,
        system_matrix=a_v,
        coefficients={"Z_w": zw, "Z_q": zq, "M_w": mw, "M_q": mq, "M_theta": k_theta},
        eigenvalues=_roots(m_v, a_v),
        polynomial=poly_v,
        index=c_v,
        index_nondimensional=c_v / index_scale,
        hurwitz={"a3": a3, "a2": a2, "a1": a1, "a0": a0, "a2*a1-a3*a0": a2 * a1 - a3 * a0},
        neutral_point_m=x_np_v,
        static_margin_m=xg - x_np_v,
        length_m=length,
        extra={
            "index_with_restoring": a1,
            "restoring_moment_n_m_per_rad": k_theta,
            "untrimmed_heave_force_n": weight - mp.buoyancy_n,
            "untrimmed_pitch_moment_n_m": xg * weight,
            "omitted": "depth z (a root at 0); surge u (coupled through m z_g and (W - B) theta)",
        },
    )
    return Stability(
        design_name=design.name,
        method=derivatives.method,
        speed_m_s=u,
        derivatives_speed_m_s=derivatives.speed_m_s,
        horizontal=horizontal,
        vertical=vertical,
        user_given=tuple(sorted(derivatives.user_given)),
    )


def _with_roll(derivatives: Derivatives, m_h: FloatArray, a_h: FloatArray, u: float) -> dict[str, Any]:
    """The sway–yaw model with roll, x = (v, p, r, φ): a check of the decoupling, not the verdict.

    M_RB couples sway and roll through −m z_g; linearised C_RB(ν)ν puts −m z_g U r on the left of K;
    g(η) for small φ gives Y = (W − B) φ, K = −z_g W φ, N = x_g W φ (Fossen 2011, Eq. 4.6); roll
    damping Kp p; φ̇ = p at θ = 0. C_A and the fin lift have no term linear in p about the run.
    """
    v, mp = derivatives.values, derivatives.mass_properties
    m, zg, w, b = mp.mass_kg, mp.zg_m, mp.weight_n, mp.buoyancy_n
    mass = np.zeros((4, 4))
    mass[np.ix_([0, 2], [0, 2])] = m_h
    mass[0, 1] = mass[1, 0] = -m * zg
    mass[1, 1] = mp.ixx_kg_m2 - v["Kpdot"]
    mass[3, 3] = 1.0
    system = np.zeros((4, 4))
    system[np.ix_([0, 2], [0, 2])] = a_h
    system[1, 1], system[1, 2] = v["Kp"], m * zg * u
    system[:3, 3] = (w - b, -zg * w, mp.xg_m * w)
    system[3, 1] = 1.0
    lam = _roots(mass, system)
    return {
        "states": ["v_m_s", "p_rad_s", "r_rad_s", "phi_rad"],
        "eigenvalues": _roots_json(lam),
        "stable": _all_decay(lam),
        "largest_real_part_per_s": float(lam.real.max()),
        "mass_matrix": mass.tolist(),
        "system_matrix": system.tolist(),
    }


def _checked_speed(speed_m_s: float) -> float:
    allowed = f"a number in [{MIN_SPEED_M_S:g}, {MAX_SPEED_M_S:g}] m/s"
    try:
        u = float(speed_m_s)
    except (TypeError, ValueError):
        raise DesignError("speed_m_s", speed_m_s, allowed) from None
    if not (math.isfinite(u) and MIN_SPEED_M_S <= u <= MAX_SPEED_M_S):
        raise DesignError("speed_m_s", speed_m_s, allowed)
    return u


def _zero_tolerance(lam: ComplexArray) -> float:
    """|Re λ| at or below which a root counts as 0: :data:`ZERO_ROOT_TOLERANCE` × max |λ| [1/s]."""
    return ZERO_ROOT_TOLERANCE * float(np.max(np.abs(lam), initial=0.0))


def _all_decay(lam: ComplexArray) -> bool:
    """Every root's real part below −tolerance (a root at 0 is not stable)."""
    return bool(np.all(lam.real < -_zero_tolerance(lam)))


def _roots_json(lam: ComplexArray) -> list[dict[str, float]]:
    """The roots as JSON objects ``{"re": …, "im": …}`` [1/s]."""
    return [{"re": float(z.real), "im": float(z.imag)} for z in lam]


def _roots(mass: FloatArray, system: FloatArray) -> ComplexArray:
    """Eigenvalues of M⁻¹A, sorted by real part, then imaginary part [1/s]."""
    lam = np.linalg.eigvals(np.linalg.solve(mass, system)).astype(complex)
    return np.sort_complex(lam)


def _char_poly(mass: FloatArray, system: FloatArray) -> tuple[float, ...]:
    """det(λM − A) = det M · det(λI − M⁻¹A), highest power first."""
    coeffs = np.linalg.det(mass) * np.poly(np.linalg.solve(mass, system))
    return tuple(float(c) for c in np.real(coeffs))


def _root_text(z: complex, pair: bool = True) -> str:
    """``-0.1 /s``, or ``+0.05 ± 0.3i /s`` for a pair (``+0.05 -0.3i /s`` for one root of it)."""
    if abs(z.imag) <= ZERO_ROOT_TOLERANCE * max(1.0, abs(z)):
        return f"{z.real:+.4g} /s"
    imag = f"± {abs(z.imag):.4g}" if pair else f"{z.imag:+.4g}"
    return f"{z.real:+.4g} {imag}i /s"


def _time_text(z: complex) -> str:
    """Time to double (Re λ > 0) or to halve (Re λ < 0) an amplitude: ln 2 / |Re λ| [s]."""
    if z.real == 0.0:
        return "no growth, no decay"
    what = "time to double" if z.real > 0 else "time to halve"
    return f"{what} {math.log(2.0) / abs(z.real):.3g} s"
