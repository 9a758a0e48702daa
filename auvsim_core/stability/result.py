"""The result of the stability analysis: both planes of one design at one speed, and its JSON (the
text table is ``export/stability.py``'s)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from auvsim_core.stability.linear import MODEL_TEXT
from auvsim_core.stability.plane import PlaneStability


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
