"""ZYX Euler kinematics (Fossen 2011, §2.2.1): body velocities → NED rates.

The paper's Eq. 3 misprints rows 1–2 of J1; these are the standard matrices.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


def rotation_matrix(phi: float, theta: float, psi: float) -> FloatArray:
    """R_b^n(Θ) = J1 [-]: body-frame vector → NED (Fossen 2011, Eq. 2.18).

    Parameters
    ----------
    phi : float
        Roll angle φ [rad].
    theta : float
        Pitch angle θ [rad].
    psi : float
        Yaw angle ψ [rad].

    Returns
    -------
    (3, 3) float array
        The rotation matrix [-], orthonormal: its transpose maps NED to body axes.

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, Eq. 2.18.

    Examples
    --------
    >>> import math
    >>> (rotation_matrix(0.0, 0.0, math.pi / 2) @ [1.0, 0.0, 0.0]).round(12)  # heading east
    array([0., 1., 0.])
    """
    cf, sf = np.cos(phi), np.sin(phi)
    ct, st = np.cos(theta), np.sin(theta)
    cp, sp = np.cos(psi), np.sin(psi)
    return np.array(
        [
            [cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st],
            [sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf],
            [-st, ct * sf, ct * cf],
        ]
    )


def euler_rate_matrix(phi: float, theta: float) -> FloatArray:
    """T_Θ(Θ) = J2 [-]: (p, q, r) → (φ̇, θ̇, ψ̇), singular at θ = ±90° (Fossen 2011, Eq. 2.29).

    Parameters
    ----------
    phi : float
        Roll angle φ [rad].
    theta : float
        Pitch angle θ [rad], |θ| < 90°.

    Returns
    -------
    (3, 3) float array
        The Euler-angle rate matrix [-].

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, Eq. 2.29.
    """
    cf, sf = np.cos(phi), np.sin(phi)
    ct, tt = np.cos(theta), np.tan(theta)
    return np.array([[1.0, sf * tt, cf * tt], [0.0, cf, -sf], [0.0, sf / ct, cf / ct]])


def skew(a: FloatArray) -> FloatArray:
    """S(a) with S(a) b = a × b (Fossen 2011, Eq. 2.10).

    Parameters
    ----------
    a : (3,) float array
        The vector, in any unit [-].

    Returns
    -------
    (3, 3) float array
        The skew-symmetric matrix S(a), in the unit of ``a``.

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley, Eq. 2.10.
    """
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
