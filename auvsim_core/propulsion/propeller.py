"""Propeller thrust from K_T(J) (paper Eq. 13–14) with wake and thrust deduction, and the trim rps."""

from __future__ import annotations

import math
from dataclasses import dataclass

from auvsim_core.design import PropellerSpec
from auvsim_core.errors import DesignError


@dataclass(frozen=True)
class Propeller:
    """Open-water propeller behind the hull.

    Parameters
    ----------
    diameter_m : float
        Propeller diameter D [m].
    kt : tuple[float, float, float]
        (k0, k1, k2) of K_T(J) = k0 + k1 J + k2 J² (Eq. 14) [-].
    wake_fraction : float
        Taylor wake w: advance speed u_a = (1 − w) u [-].
    thrust_deduction : float
        t: net thrust (1 − t) T [-].
    density_kg_m3 : float
        Water density ρ [kg/m³].
    kq : tuple[float, float, float]
        (q0, q1, q2) of K_Q(J) = q0 + q1 J + q2 J², Q = K_Q ρ n² D⁵ [-]; zeros: no torque.
    hand : str
        ``right`` or ``left`` (``PropellerSpec.hand``): the sign of the torque on the vehicle.
    """

    diameter_m: float
    kt: tuple[float, float, float]
    wake_fraction: float
    thrust_deduction: float
    density_kg_m3: float
    kq: tuple[float, float, float] = (0.0, 0.0, 0.0)
    hand: str = "right"

    @classmethod
    def from_spec(
        cls, spec: PropellerSpec, density_kg_m3: float, torque: bool = True, kt_factor: float = 1.0
    ) -> Propeller:
        """The propeller of a design's ``propeller`` object in water of density ρ.

        Parameters
        ----------
        spec : PropellerSpec
            The design's propeller (diameter, K_T(J), K_Q(J), hand, wake fraction, thrust deduction).
        density_kg_m3 : float
            Water density ρ [kg/m³].
        torque : bool
            Keep the design's K_Q(J); False (``hydro.propeller_torque = none``, the paper's) drops it.
        kt_factor : float
            A factor on K_T(J) (an uncertainty sample; 1: the design's) [-].

        Returns
        -------
        Propeller
            The thrust (and torque) model.
        """
        kq = spec.kq if torque else (0.0, 0.0, 0.0)
        k0, k1, k2 = spec.kt
        kt = (k0 * kt_factor, k1 * kt_factor, k2 * kt_factor)
        return cls(
            spec.diameter_m, kt, spec.wake_fraction, spec.thrust_deduction, density_kg_m3, kq, spec.hand
        )

    @property
    def roll_sign(self) -> float:
        """The sign of the torque on the vehicle about x: −1 for a right-handed propeller, +1 for a left.

        A right-handed propeller turns clockwise seen from astern (about +x) when driving ahead; the
        water's reaction on it, which the shaft passes to the hull, is about −x (Carlton 2019:
        the torque absorbed by the propeller; Prestero 2001 measured K_prop < 0 on REMUS).
        """
        return -1.0 if self.hand == "right" else 1.0

    @property
    def torque_coefficients(self) -> dict[str, float]:
        """Roll moment on the vehicle K = Qnn n|n| + Qnu |n| u + Quu u|u| [N m] for n [rev/s], u [m/s].

        Q = K_Q(J) ρ n² D⁵ with J = u_a/(nD), u_a = (1 − w) u, times :attr:`roll_sign`:
        Qnn = ± ρ D⁵ q0 [kg m²], Qnu = ± (1−w) ρ D⁴ q1 [kg m], Quu = ± (1−w)² ρ D³ q2 [kg].
        """
        rho, d, sign = self.density_kg_m3, self.diameter_m, self.roll_sign
        q0, q1, q2 = self.kq
        w = self.wake_fraction
        return {
            "Qnn": sign * rho * d**5 * q0,
            "Qnu": sign * (1.0 - w) * rho * d**4 * q1,
            "Quu": sign * (1.0 - w) ** 2 * rho * d**3 * q2,
        }

    def roll_moment_n_m(self, n_rps: float, u_m_s: float) -> float:
        """The propeller's torque on the vehicle about x, K_prop = ∓ K_Q(J) ρ n² D⁵.

        Written with :attr:`torque_coefficients`, as :meth:`thrust_n` is.

        Parameters
        ----------
        n_rps : float
            Propeller speed n [rev/s].
        u_m_s : float
            Surge speed u [m/s].

        Returns
        -------
        float
            K_prop [N m]: < 0 for a right-handed propeller driving ahead.

        References
        ----------
        Carlton, J. (2019). Marine Propellers and Propulsion, 4th ed. (K_Q = Q/(ρ n² D⁵)).
        """
        c = self.torque_coefficients
        return c["Qnn"] * n_rps * abs(n_rps) + c["Qnu"] * abs(n_rps) * u_m_s + c["Quu"] * u_m_s * abs(u_m_s)

    @property
    def coefficients(self) -> dict[str, float]:
        """Net thrust T_net = Tnn n|n| + Tnu |n| u + Tuu u|u| [N] for n [rev/s], u [m/s].

        Eq. 13–14 expanded with J = u_a/(nD), u_a = (1 − w) u:
        Tnn = (1−t) ρ D⁴ k0 [kg m], Tnu = (1−t)(1−w) ρ D³ k1 [kg], Tuu = (1−t)(1−w)² ρ D² k2 [kg/m].
        """
        rho, d = self.density_kg_m3, self.diameter_m
        k0, k1, k2 = self.kt
        t, w = self.thrust_deduction, self.wake_fraction
        return {
            "Tnn": (1.0 - t) * rho * d**4 * k0,
            "Tnu": (1.0 - t) * (1.0 - w) * rho * d**3 * k1,
            "Tuu": (1.0 - t) * (1.0 - w) ** 2 * rho * d**2 * k2,
        }

    def advance_ratio(self, n_rps: float, u_m_s: float) -> float:
        """Advance ratio J = u_a / (n D), u_a = (1 − w) u.

        Parameters
        ----------
        n_rps : float
            Propeller speed n [rev/s].
        u_m_s : float
            Surge speed u [m/s].

        Returns
        -------
        float
            J [-]; inf when n = 0.
        """
        if n_rps == 0.0:
            return math.inf
        return (1.0 - self.wake_fraction) * u_m_s / (n_rps * self.diameter_m)

    def gross_thrust_n(self, n_rps: float, u_m_s: float) -> float:
        """Gross thrust T = K_T(J) ρ n² D⁴ (Eq. 13).

        Written as ρ(k0 D⁴ n|n| + k1 D³ |n| u_a + k2 D² u_a|u_a|), which equals Eq. 13–14 for n, u ≥ 0,
        stays finite at n = 0 and keeps the sign of n for a reversed propeller (not a four-quadrant model).

        Parameters
        ----------
        n_rps : float
            Propeller speed n [rev/s].
        u_m_s : float
            Surge speed u [m/s].

        Returns
        -------
        float
            T [N].

        References
        ----------
        Hasanvand, A., Seif, M. S. (2026). SUT-AUVSIM. Modares Mechanical Engineering
        26(12), 935–947, Eq. 13–14.
        """
        return self.thrust_n(n_rps, u_m_s) / (1.0 - self.thrust_deduction)

    def thrust_n(self, n_rps: float, u_m_s: float) -> float:
        """Net thrust (1 − t) T = Tnn n|n| + Tnu |n| u + Tuu u|u| (:attr:`coefficients`).

        Parameters
        ----------
        n_rps : float
            Propeller speed n [rev/s].
        u_m_s : float
            Surge speed u [m/s].

        Returns
        -------
        float
            (1 − t) T [N].
        """
        c = self.coefficients
        return c["Tnn"] * n_rps * abs(n_rps) + c["Tnu"] * abs(n_rps) * u_m_s + c["Tuu"] * u_m_s * abs(u_m_s)

    def trim_rps(self, speed_m_s: float, xuu: float) -> float:
        """The rps n > 0 at which the net thrust balances the axial drag −Xuu u|u|.

        Closed form: the positive root of Tnn n² + Tnu u n + (Tuu u² + Xuu u²) = 0 (u > 0).

        Parameters
        ----------
        speed_m_s : float
            Forward speed u of the straight run [m/s].
        xuu : float
            Axial drag derivative Xuu of the whole vehicle [kg/m].

        Returns
        -------
        float
            n [rev/s].

        Raises
        ------
        DesignError
            When K_T(J) never reaches the drag (``propeller.kt``).
        """
        u = speed_m_s
        drag = -xuu * u * abs(u)
        c = self.coefficients
        a, b, cc = c["Tnn"], c["Tnu"] * u, c["Tuu"] * u * abs(u) - drag
        disc = b * b - 4.0 * a * cc
        roots: list[float] = []
        if disc >= 0.0:
            q = -0.5 * (b + math.copysign(math.sqrt(disc), b))  # stable quadratic roots
            roots = [q / a, cc / q] if q != 0.0 else [0.0]
        n = max(roots, default=-1.0)
        if not n > 0.0 or not math.isfinite(n):
            raise DesignError(
                "propeller.kt",
                list(self.kt),
                f"coefficients for which the net thrust reaches the drag {drag:.4g} N at {u:g} m/s "
                "(K_T(J) = k0 + k1 J + k2 J² never balances it for any n > 0)",
            )
        # One Newton step removes the last rounding of the closed form.
        f = a * n * n + b * n + cc
        n -= f / (2.0 * a * n + b)
        return n

    def trim(self, speed_m_s: float, xuu: float) -> dict[str, float]:
        """The self-propulsion point at ``speed_m_s`` for the axial drag derivative ``xuu``.

        Parameters
        ----------
        speed_m_s : float
            Forward speed u of the straight run [m/s].
        xuu : float
            Axial drag derivative Xuu of the whole vehicle [kg/m].

        Returns
        -------
        dict of str to float
            Speed, rps, rpm, J, K_T, advance speed, gross and net thrust, drag, K_Q and the
            propeller's roll moment on the vehicle (units in :data:`TRIM_UNITS`).

        Raises
        ------
        DesignError
            When K_T(J) never reaches the drag (:meth:`trim_rps`).
        """
        n = self.trim_rps(speed_m_s, xuu)
        j = self.advance_ratio(n, speed_m_s)
        k0, k1, k2 = self.kt
        k_q = self.kq[0] + self.kq[1] * j + self.kq[2] * j * j
        return {
            "speed_m_s": speed_m_s,
            "rps": n,
            "rpm": 60.0 * n,
            "advance_ratio_j": j,
            "kt": k0 + k1 * j + k2 * j * j,
            "advance_speed_m_s": (1.0 - self.wake_fraction) * speed_m_s,
            "thrust_n": self.gross_thrust_n(n, speed_m_s),
            "net_thrust_n": self.thrust_n(n, speed_m_s),
            "drag_n": -xuu * speed_m_s * abs(speed_m_s),
            "kq": k_q,
            "roll_moment_n_m": self.roll_moment_n_m(n, speed_m_s),
        }

    def to_dict(self) -> dict[str, object]:
        """The JSON of the propeller (``Derivatives.to_dict()["propeller"]``).

        Returns
        -------
        dict of str to object
            The fields above but the density, and the net thrust coefficients ``Tnn``, ``Tnu``,
            ``Tuu`` (:data:`COEFFICIENT_UNITS`).
        """
        return {
            "diameter_m": self.diameter_m,
            "kt": list(self.kt),
            "wake_fraction": self.wake_fraction,
            "thrust_deduction": self.thrust_deduction,
            "kq": list(self.kq),
            "hand": self.hand,
            **self.coefficients,
            **self.torque_coefficients,
        }


TRIM_UNITS: dict[str, str] = {
    "speed_m_s": "m/s",
    "rps": "1/s",
    "rpm": "1/min",
    "advance_ratio_j": "-",
    "kt": "-",
    "advance_speed_m_s": "m/s",
    "thrust_n": "N",
    "net_thrust_n": "N",
    "drag_n": "N",
    "kq": "-",
    "roll_moment_n_m": "N m",
}

COEFFICIENT_UNITS: dict[str, str] = {
    "Tnn": "kg m",
    "Tnu": "kg",
    "Tuu": "kg/m",
    "Qnn": "kg m^2",
    "Qnu": "kg m",
    "Quu": "kg",
}
