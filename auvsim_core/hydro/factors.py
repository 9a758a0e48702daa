"""Factors on the physical inputs of the estimation: what an uncertainty study samples.

Each factor multiplies one physical input where the estimate forms it (``estimate_derivatives``), so
that every term built from that input moves with it and the set stays consistent: signs are kept
(a factor is positive), the reciprocal added-mass pairs move together, and M_A stays positive
semi-definite (a positive factor on the hull's PSD added mass, plus the fins'). The default,
:data:`NOMINAL`, is the estimate itself, bit for bit: every factor is 1.0, and ``x * 1.0 == x``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields

LATERAL_ADDED_MASS = ("Yvdot", "Zwdot", "Kpdot", "Mqdot", "Nrdot", "Yrdot", "Nvdot", "Zqdot", "Mwdot")
"""The hull's added-mass names that ``added_mass_lateral`` scales (``added_mass_axial``: Xudot)."""


@dataclass(frozen=True)
class InputFactors:
    """Multiplicative factors on the estimation's physical inputs (all 1.0: the estimate itself).

    Parameters
    ----------
    hull_lift : float
        On the hull's linear lift (slender-body with separation, or Hoerner's constant): Yuv, Zuw,
        Nuv, Muw and the slender-body rotary terms of the hull [-].
    cross_flow_cd : float
        On the cross-flow drag coefficient c_d of the hull (Allen & Perkins' c_d(Re_c)) [-].
    cross_flow_eta : float
        On the finite-length factor η of the hull's cross flow [-].
    fin_lift_slope : float
        On each fin's 3-D lift slope C_Lα (and so its control, incidence and roll terms) [-].
    fin_interference : float
        On the fin–body interference increment: K → 1 + f (K − 1) for the incidence and the
        deflection factors of NACA Report 1307 (no effect with ``hydro.fin_interference = none``) [-].
    added_mass_lateral : float
        On the hull's sway, heave, roll, pitch and yaw added mass and their couplings [-].
    added_mass_axial : float
        On the hull's surge added mass Xudot [-].
    propeller_kt : float
        On the propeller's thrust coefficient K_T(J) (all three of its coefficients) [-].
    """

    hull_lift: float = 1.0
    cross_flow_cd: float = 1.0
    cross_flow_eta: float = 1.0
    fin_lift_slope: float = 1.0
    fin_interference: float = 1.0
    added_mass_lateral: float = 1.0
    added_mass_axial: float = 1.0
    propeller_kt: float = 1.0

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """The factors' names, in order.

        Returns
        -------
        tuple of str
            The field names.
        """
        return tuple(f.name for f in fields(cls))

    def interference(self, k: float) -> float:
        """An interference factor K with its increment scaled: 1 + f (K − 1) (K itself at f = 1).

        Parameters
        ----------
        k : float
            K_W(B) + K_B(W), k_W(B) + k_B(W), or 1 [-].

        Returns
        -------
        float
            The scaled factor [-].
        """
        return k if self.fin_interference == 1.0 else 1.0 + self.fin_interference * (k - 1.0)

    def hull_added_mass(self, parts: Mapping[str, float]) -> dict[str, float]:
        """The hull's added-mass parts with the lateral and axial factors applied.

        Parameters
        ----------
        parts : Mapping[str, float]
            The hull's added-mass derivatives [kg, kg m, kg m²].

        Returns
        -------
        dict of str to float
            The same names, scaled.
        """
        scale = {name: self.added_mass_lateral for name in LATERAL_ADDED_MASS} | {
            "Xudot": self.added_mass_axial
        }
        return {name: value * scale.get(name, 1.0) for name, value in parts.items()}


NOMINAL = InputFactors()
"""No factor: the estimate as it is."""
