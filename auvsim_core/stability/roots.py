"""The roots of a linear model M ẋ = A x: eigenvalues, characteristic polynomial, decay, their text."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

ZERO_ROOT_TOLERANCE = 1e-9
"""A root with |Re λ| ≤ this × max |λ| of its plane counts as a root at 0 (marginal, not stable)."""


def roots(mass: FloatArray, system: FloatArray) -> ComplexArray:
    """Eigenvalues of M⁻¹A, sorted by real part, then imaginary part.

    Parameters
    ----------
    mass : (n, n) array
        M [SI].
    system : (n, n) array
        A [SI].

    Returns
    -------
    (n,) complex array
        The roots λ [1/s].
    """
    lam = np.linalg.eigvals(np.linalg.solve(mass, system)).astype(complex)
    return np.sort_complex(lam)


def characteristic_polynomial(mass: FloatArray, system: FloatArray) -> tuple[float, ...]:
    """det(λM − A) = det M · det(λI − M⁻¹A), highest power first.

    Parameters
    ----------
    mass : (n, n) array
        M [SI].
    system : (n, n) array
        A [SI].

    Returns
    -------
    tuple of float
        The n + 1 coefficients [SI].
    """
    coeffs = np.linalg.det(mass) * np.poly(np.linalg.solve(mass, system))
    return tuple(float(c) for c in np.real(coeffs))


def zero_tolerance(lam: ComplexArray) -> float:
    """|Re λ| at or below which a root counts as 0: :data:`ZERO_ROOT_TOLERANCE` × max |λ|.

    Parameters
    ----------
    lam : complex array
        The roots of one plane [1/s].

    Returns
    -------
    float
        The tolerance [1/s].
    """
    return ZERO_ROOT_TOLERANCE * float(np.max(np.abs(lam), initial=0.0))


def all_decay(lam: ComplexArray) -> bool:
    """Every root's real part below −tolerance (a root at 0 is not stable).

    Parameters
    ----------
    lam : complex array
        The roots of one plane [1/s].

    Returns
    -------
    bool
        True when every root decays.
    """
    return bool(np.all(lam.real < -zero_tolerance(lam)))


def roots_json(lam: ComplexArray) -> list[dict[str, float]]:
    """The roots as JSON objects ``{"re": …, "im": …}``.

    Parameters
    ----------
    lam : complex array
        The roots [1/s].

    Returns
    -------
    list of dict
        One object per root [1/s].
    """
    return [{"re": float(z.real), "im": float(z.imag)} for z in lam]


def root_text(z: complex, pair: bool = True) -> str:
    """``-0.1 /s``, or ``+0.05 ± 0.3i /s`` for a pair (``+0.05 -0.3i /s`` for one root of it).

    Parameters
    ----------
    z : complex
        The root [1/s].
    pair : bool
        Write a complex root as its conjugate pair (± the imaginary part).

    Returns
    -------
    str
        The root in words.
    """
    if abs(z.imag) <= ZERO_ROOT_TOLERANCE * max(1.0, abs(z)):
        return f"{z.real:+.4g} /s"
    imag = f"± {abs(z.imag):.4g}" if pair else f"{z.imag:+.4g}"
    return f"{z.real:+.4g} {imag}i /s"


def time_text(z: complex) -> str:
    """Time to double (Re λ > 0) or to halve (Re λ < 0) an amplitude: ln 2 / |Re λ|.

    Parameters
    ----------
    z : complex
        The root [1/s].

    Returns
    -------
    str
        The time in words [s].
    """
    if z.real == 0.0:
        return "no growth, no decay"
    what = "time to double" if z.real > 0 else "time to halve"
    return f"{what} {math.log(2.0) / abs(z.real):.3g} s"
