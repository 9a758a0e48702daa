"""Axial added mass of a body of revolution by ring sources on its meridian (an axisymmetric panel method).

The body moves along its axis at U = 1 m/s. Its surface is the meridian polyline of
``bem.meridian`` (nose to tail, disc caps on blunt ends) turned about the axis: conical bands, each
carrying a source density σ_j [m/s] constant over it. A source sheet gives the potential
φ(P) = −(1/4π) ∫ σ / |P − Q| dS, and on the outside of the surface the normal velocity
σ/2 + (1/4π) PV∫ σ (P − Q)·n_P / |P − Q|³ dS (Hess & Smith 1966). The boundary condition
∂φ/∂n = U n_x at each band's midpoint gives σ.

The θ integrals of a band's ring at (x', a), at a point (x, r), Δx = x − x', R±² = Δx² + (r ± a)²,
m = 4 r a / R₊², with the complete elliptic integrals K(m), E(m) (from ∫₀^{2π} dθ / |P − Q| =
4 K(m) / R₊; ``tests/test_hydro_ring_sources.py`` holds them to the θ quadrature):

    ∫ dθ / |P − Q| = 4 K(m) / R₊,
    ∫ (x − x') / |P − Q|³ dθ = 4 Δx E(m) / (R₊ R₋²),
    ∫ (r − a cos θ) / |P − Q|³ dθ = 2 / (r R₊) · [K(m) + (r² − a² − Δx²) E(m) / R₋²].

The added mass is the fluid's kinetic energy, m11 = −ρ ∮ φ ∂φ/∂n dS = −ρ ∮ φ n_x dS (n out of the
body; Newman 1977, §4.13), with φ at the bands' midpoints. (The sources' far-field dipole, Taylor's
m11 = ρ ∫ σ x dS − ρ∇ (Taylor 1928), needs their sum to vanish as it does on the closed body; the
bands' sum does not, to first order in their length, and the dipole then depends on the origin
of x: from the nose it was 2–8 % off on the six hulls of ``bench/axial_added_mass.py`` at 80 bands,
the energy 0.5–0.7 %.)

Constant-strength conical bands collocated at their midpoints converge to first order: the error
of m11 nearly halves when the bands double (the bench prints the meshes). The value returned is
Richardson's extrapolation of the two meshes, 2 m(2n) − m(n) (Richardson 1911), which removes that
first-order term.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from auvsim_core.hull.base import FloatArray, Hull
from auvsim_core.hydro.bem import meridian

GAUSS_POINTS = 4  # Gauss–Legendre points along a band for the other bands' influence
SELF_POINTS = 12  # and on each half of a band for its own (log-singular at the midpoint)
N_AXIAL = 40  # the finer mesh's bands along the meridian (the coarser has half)
_GAUSS = np.polynomial.legendre.leggauss(GAUSS_POINTS)
_SELF = np.polynomial.legendre.leggauss(SELF_POINTS)


def elliptic_ke(m: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Complete elliptic integrals K(m) and E(m) of the parameter m (0 ≤ m < 1) by the AGM.

    a₀ = 1, b₀ = √(1 − m), c₀ = √m; aₙ₊₁ = (aₙ + bₙ)/2, bₙ₊₁ = √(aₙ bₙ), cₙ₊₁ = (aₙ − bₙ)/2;
    K = π / (2 a_N), E = K (1 − Σ 2ⁿ⁻¹ cₙ²) (Abramowitz & Stegun 1964, 17.6.1–17.6.4). The
    arithmetic–geometric mean converges quadratically: a handful of steps to rounding.

    Parameters
    ----------
    m : float array
        The parameter m = k² [-].

    Returns
    -------
    tuple of float arrays
        K(m), E(m) [-].

    References
    ----------
    Abramowitz, M., Stegun, I. A. (1964). Handbook of Mathematical Functions, §17.6.
    """
    a, b, c = np.ones_like(m), np.sqrt(1.0 - m), np.sqrt(m)
    total, weight = 0.5 * c * c, 0.5
    while np.max(c) > 1e-15:
        a, b, c = 0.5 * (a + b), np.sqrt(a * b), 0.5 * (a - b)
        weight *= 2.0
        total += weight * c * c
    k = 0.5 * math.pi / a
    return k, k * (1.0 - total)


def ring_influence(
    x: FloatArray, r: FloatArray, xs: FloatArray, a: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Velocity (u_x, u_r) and potential φ at (x, r) of a ring of unit source density at (x', a).

    (1/4π) ∫₀^{2π} (P − Q) / |P − Q|³ a dθ and −(1/4π) ∫₀^{2π} a dθ / |P − Q|, per unit length of the
    meridian (module doc).

    Parameters
    ----------
    x, r : float arrays
        The point's axial station and radius [m] (broadcast together with ``xs``, ``a``).
    xs, a : float arrays
        The ring's axial station and radius [m].

    Returns
    -------
    tuple of float arrays
        u_x, u_r [m/s per (m/s of source density)] (u_r is 0 on the axis, r = 0) and φ [m²/s per (m/s)].

    References
    ----------
    Hess, J. L., Smith, A. M. O. (1966). Calculation of potential flow about arbitrary bodies.
    Progress in Aeronautical Sciences 8, 1–138.
    """
    dx = x - xs
    rp2 = dx * dx + (r + a) ** 2
    rm2 = dx * dx + (r - a) ** 2
    k, e = elliptic_ke(4.0 * r * a / rp2)
    rp = np.sqrt(rp2)
    ux = a * dx * e / (math.pi * rp * rm2)
    on_axis = r <= 0.0
    safe_r = np.where(on_axis, 1.0, r)
    ur = a * (k + (r * r - a * a - dx * dx) / rm2 * e) / (2.0 * math.pi * safe_r * rp)
    return ux, np.where(on_axis, 0.0, ur), -a * k / (math.pi * rp)


def panel_added_mass(x_m: FloatArray, r_m: FloatArray, rho: float) -> float:
    """m11 of the body of revolution whose meridian is the polyline (x, r), by ring-source bands.

    Parameters
    ----------
    x_m : float array
        Meridian stations from the nose, nose to tail, caps included [m] (``bem.meridian``).
    r_m : float array
        Their radii [m], 0 on the axis at both ends.
    rho : float
        Water density ρ [kg/m³].

    Returns
    -------
    float
        The axial added mass m11 = −Xudot on this mesh [kg] (module doc: first order in the band length).

    References
    ----------
    Hess, J. L., Smith, A. M. O. (1966). Calculation of potential flow about arbitrary bodies.
    Progress in Aeronautical Sciences 8, 1–138.

    Newman, J. N. (1977). Marine Hydrodynamics. MIT Press, §4.13.
    """
    x0, r0, x1, r1 = x_m[:-1], r_m[:-1], x_m[1:], r_m[1:]
    ds = np.hypot(x1 - x0, r1 - r0)
    band = ds > 1e-9 * (x_m.max() - x_m.min())  # no band from a join that meets a station to rounding
    x0, r0, x1, r1, ds = x0[band], r0[band], x1[band], r1[band], ds[band]
    nx, nr = -(r1 - r0) / ds, (x1 - x0) / ds  # outward: the meridian runs nose → tail above the axis
    cx, cr = 0.5 * (x0 + x1), 0.5 * (r0 + r1)
    # the other bands: Gauss–Legendre along each, every midpoint at once
    g, w = _GAUSS
    t = 0.5 * (g + 1.0)
    xs = x0[:, None] + t[None, :] * (x1 - x0)[:, None]  # (band, point)
    a = r0[:, None] + t[None, :] * (r1 - r0)[:, None]
    ux, ur, phi = ring_influence(cx[:, None, None], cr[:, None, None], xs[None], a[None])
    weights = 0.5 * w[None, :] * ds[:, None]
    normal = np.einsum("ijk,jk->ij", ux * nx[:, None, None] + ur * nr[:, None, None], weights)
    potential = np.einsum("ijk,jk->ij", phi, weights)
    # each band's own: its two halves (the singularity at their common end), and the sheet's jump σ/2
    gs, ws = _SELF
    ts = np.concatenate((0.25 * (gs + 1.0), 0.5 + 0.25 * (gs + 1.0)))
    wh = 0.25 * np.concatenate((ws, ws))[None, :] * ds[:, None]
    xh = x0[:, None] + ts[None, :] * (x1 - x0)[:, None]
    ah = r0[:, None] + ts[None, :] * (r1 - r0)[:, None]
    uxh, urh, phih = ring_influence(cx[:, None], cr[:, None], xh, ah)
    np.fill_diagonal(normal, 0.5 + np.sum((uxh * nx[:, None] + urh * nr[:, None]) * wh, axis=1))
    np.fill_diagonal(potential, np.sum(phih * wh, axis=1))
    sigma = np.linalg.solve(normal, nx)  # ∂φ/∂n = U n_x, U = 1 m/s
    area = 2.0 * math.pi * cr * ds
    return float(-rho * np.sum((potential @ sigma) * nx * area))  # −ρ ∮ φ n_x dS (Newman 1977, §4.13)


def axial_added_mass(hull: Hull, rho: float, n_axial: int = N_AXIAL) -> tuple[float, float, float]:
    """The hull's m11 = −Xudot by ring sources, extrapolated from n_axial/2 and n_axial bands (module doc).

    Parameters
    ----------
    hull : Hull
        The hull of revolution.
    rho : float
        Water density ρ [kg/m³].
    n_axial : int
        Bands along the meridian of the finer mesh, before the joins and caps (``bem.meridian``) [-].

    Returns
    -------
    tuple of float
        (m11 extrapolated, m11 on n_axial/2, m11 on n_axial bands) [kg].

    References
    ----------
    Richardson, L. F. (1911). The approximate arithmetical solution by finite differences of physical
    problems involving differential equations. Phil. Trans. R. Soc. Lond. A 210, 307–357.
    """
    extrapolated, coarse, fine = per_unit_density(hull, n_axial)
    return rho * extrapolated, rho * coarse, rho * fine


@functools.lru_cache(maxsize=256)
def per_unit_density(hull: Hull, n_axial: int) -> tuple[float, float, float]:
    """:func:`axial_added_mass` at ρ = 1 kg/m³ (m11 is linear in ρ), kept per hull: a study that varies
    anything but the hull estimates many designs of one hull (``cache_clear`` empties it).

    Parameters
    ----------
    hull : Hull
        The hull of revolution (a frozen dataclass: equal hulls share an entry).
    n_axial : int
        Bands along the meridian of the finer mesh [-].

    Returns
    -------
    tuple of float
        (m11 extrapolated, m11 on n_axial/2, m11 on n_axial bands) per unit density [m³].
    """
    coarse = panel_added_mass(*meridian(hull, n_axial // 2), 1.0)
    fine = panel_added_mass(*meridian(hull, n_axial), 1.0)
    return 2.0 * fine - coarse, coarse, fine
