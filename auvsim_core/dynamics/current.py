"""Ocean current: given in NED (constant, or a depth profile), irrotational.

Convention: ``direction_deg`` is the direction the water flows *towards*, clockwise from north
(the paper's β_c, Eq. 17; Fossen 2011 §8.3), so 90° is a current setting east. The NED velocity
is ``v_c = V [cos β_c, sin β_c, 0]``; in body axes ``ν_c = R(Θ)ᵀ v_c`` (Fossen 2011, Eq. 8.2 –
not the paper's Eq. 16 shorthand) and ν_c has no angular part. A depth profile interpolates the
north and east components linearly in depth and holds the end values outside the table.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Current:
    """A horizontal current, constant or varying with depth.

    Parameters
    ----------
    depth_m : tuple[float, ...]
        Depths of the profile points, increasing [m] (one point: a constant current).
    speed_m_s : tuple[float, ...]
        Current speed at each depth [m/s].
    direction_deg : tuple[float, ...]
        Direction the current flows towards, clockwise from north, at each depth [deg].
    """

    depth_m: tuple[float, ...] = (0.0,)
    speed_m_s: tuple[float, ...] = (0.0,)
    direction_deg: tuple[float, ...] = (0.0,)

    @property
    def is_zero(self) -> bool:
        return all(s == 0.0 for s in self.speed_m_s)

    @property
    def max_speed_m_s(self) -> float:
        return max(self.speed_m_s)

    def table(self) -> FloatArray:
        """The profile as the kernel reads it (``current_ned``).

        Returns
        -------
        (k, 3) float array
            Rows (depth [m], north [m/s], east [m/s]), C-contiguous.
        """
        beta = np.radians(self.direction_deg)
        speed = np.asarray(self.speed_m_s)
        return np.ascontiguousarray(
            np.column_stack([self.depth_m, speed * np.cos(beta), speed * np.sin(beta)]), dtype=np.float64
        )

    def ned_velocity(self, depth_m: float) -> tuple[float, float]:
        """The current's NED velocity at a depth.

        Parameters
        ----------
        depth_m : float
            Depth z, positive down [m].

        Returns
        -------
        north, east : float
            The current's north and east components [m/s].

        Examples
        --------
        >>> north, east = Current(speed_m_s=(0.5,), direction_deg=(90.0,)).ned_velocity(3.0)
        >>> round(north, 12), east  # a current setting east
        (0.0, 0.5)
        """
        vn, ve, _, _ = current_ned(self.table(), depth_m)
        return vn, ve

    def to_dict(self) -> dict[str, Any]:
        """The current as the scenario document writes it (``maneuvers.scenario.parse_current``).

        Returns
        -------
        dict
            ``{"speed_m_s", "direction_deg"}`` for a constant current, else ``{"profile": [...]}``.
        """
        if len(self.depth_m) == 1:
            return {"speed_m_s": self.speed_m_s[0], "direction_deg": self.direction_deg[0]}
        return {
            "profile": [
                {"depth_m": d, "speed_m_s": s, "direction_deg": b}
                for d, s, b in zip(self.depth_m, self.speed_m_s, self.direction_deg, strict=True)
            ]
        }


@njit(cache=True)
def current_ned(table: FloatArray, z: float) -> tuple[float, float, float, float]:
    """NED current and its depth gradient at depth ``z``, linear between the profile's points.

    Parameters
    ----------
    table : (k, 3) float array
        Rows (depth [m], north [m/s], east [m/s]) with increasing depths (``Current.table``).
    z : float
        Depth, positive down [m]; outside the table the end values hold.

    Returns
    -------
    v_n, v_e : float
        North and east current [m/s].
    dvn_dz, dve_dz : float
        Their gradients in depth [1/s] (0 outside the table and for one point).
    """
    k = table.shape[0]
    if k == 1 or z <= table[0, 0]:
        return table[0, 1], table[0, 2], 0.0, 0.0
    if z >= table[k - 1, 0]:
        return table[k - 1, 1], table[k - 1, 2], 0.0, 0.0
    i = np.searchsorted(table[:, 0], z) - 1
    dz = table[i + 1, 0] - table[i, 0]
    gn = (table[i + 1, 1] - table[i, 1]) / dz
    ge = (table[i + 1, 2] - table[i, 2]) / dz
    s = z - table[i, 0]
    return table[i, 1] + gn * s, table[i, 2] + ge * s, gn, ge
