"""Prime (non-dimensional) derivatives, SNAME 1950 scaling with the hull length L and the speed U.

Forces are scaled by ½ρU²L², moments by ½ρU²L³; velocities by U, rates by U/L, accelerations by
U²/L (linear) and U²/L² (angular); fin angles are already dimensionless. A derivative C multiplying
a product of n_v velocities, n_ω rates, n_a linear and n_α angular accelerations is therefore

    C′ = C / (½ ρ L^(2 + m + n_ω + n_a + 2 n_α) U^(2 − n_v − n_ω − 2 n_a − 2 n_α)),   m = 1 for K, M, N.

Examples: Yvdot′ = Yvdot/(½ρL³), Nrdot′ = Nrdot/(½ρL⁵), Yuv′ = Yuv/(½ρL²), Yv′ = Yv/(½ρL²U),
Nr′ = Nr/(½ρL⁴U), Nuudr′ = Nuudr/(½ρL³).
"""

from __future__ import annotations

from collections.abc import Mapping

LINEAR = "uvw"
ANGULAR = "pqr"


def scaling(name: str) -> tuple[int, int]:
    """Exponents (of L, of U) of the ½ρ L^a U^b that makes ``name`` dimensionless.

    Parameters
    ----------
    name : str
        A derivative's SNAME name (``Yvdot``, ``Nuv``, ``Nuudr``, …).

    Returns
    -------
    tuple of int
        (a, b).

    Raises
    ------
    ValueError
        A name whose variables are not u, v, w, p, q, r (and a trailing ``dot``, ``dr``, ``ds``).
    """
    moment = name[0] in "KMN"
    rest = name[1:]
    n_v = n_w = n_a = n_alpha = 0
    if rest.endswith("dot"):
        var = rest[-4]
        if var in LINEAR:
            n_a += 1
        else:
            n_alpha += 1
        rest = rest[:-4]
    if rest.endswith(("dr", "ds")):
        rest = rest[:-2]  # a fin angle [rad]: no scale
    for ch in rest:
        if ch in LINEAR:
            n_v += 1
        elif ch in ANGULAR:
            n_w += 1
        else:
            raise ValueError(f"cannot read the variables of {name!r}")
    l_exp = 2 + int(moment) + n_w + n_a + 2 * n_alpha
    u_exp = 2 - n_v - n_w - 2 * n_a - 2 * n_alpha
    return l_exp, u_exp


def scaling_text(name: str) -> str:
    """The scale of ``name`` as text.

    Parameters
    ----------
    name : str
        A derivative's SNAME name.

    Returns
    -------
    str
        e.g. ``1/2 rho L^3`` or ``1/2 rho L^4 U``.
    """
    l_exp, u_exp = scaling(name)
    u = "" if u_exp == 0 else (" U" if u_exp == 1 else f" U^{u_exp}")
    return f"1/2 rho L^{l_exp}{u}"


def nondimensional(
    values: Mapping[str, float], rho: float, length_m: float, speed_m_s: float
) -> dict[str, float]:
    """Prime form of every derivative in ``values`` (SNAME 1950), with L the hull length and U the speed.

    Parameters
    ----------
    values : Mapping[str, float]
        Dimensional derivatives by name [SI, see sname.UNITS].
    rho : float
        Water density ρ [kg/m³].
    length_m : float
        Reference length L, the hull's [m].
    speed_m_s : float
        Reference speed U [m/s].

    Returns
    -------
    dict of str to float
        C′ = C / (½ρ L^a U^b) by name [-].
    """
    out = {}
    for name, value in values.items():
        l_exp, u_exp = scaling(name)
        out[name] = value / (0.5 * rho * length_m**l_exp * speed_m_s**u_exp)
    return out
