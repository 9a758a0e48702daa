"""One plane's linear model M ẋ = A x and what its roots say: the criteria and the verdict."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from auvsim_core.stability.roots import (
    ComplexArray,
    FloatArray,
    all_decay,
    root_text,
    roots_json,
    time_text,
    zero_tolerance,
)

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
        return zero_tolerance(self.eigenvalues)

    @property
    def stable(self) -> bool:
        """Every root's real part < 0 (a root at 0 within the tolerance is not stable)."""
        return all_decay(self.eigenvalues)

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
            return f"{self.words[0]}: slowest root {root_text(slowest)} ({time_text(slowest)}{period})"
        unstable = lam[lam.real > tol]
        if unstable.size == 0:
            return f"{self.words[2]}: a root at 0 /s (no restoring: a disturbance stays)"
        worst = unstable[np.argmax(unstable.real)]
        real = unstable[np.abs(unstable.imag) <= tol]
        if abs(worst.imag) <= tol:
            count = {1: "one real root", 2: "two real roots"}.get(real.size, f"{real.size} real roots")
            what = (
                f"{count} at {root_text(worst)}"
                if real.size == 1
                else f"{count}, the largest {root_text(worst)}"
            )
        else:
            what = f"oscillatory, roots {root_text(worst)} (period {2 * math.pi / abs(worst.imag):.3g} s)"
        return f"{self.words[1]}: {what} ({time_text(worst)})"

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
            "eigenvalues": roots_json(self.eigenvalues),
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
