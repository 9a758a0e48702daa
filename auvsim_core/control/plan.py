"""A maneuver's control plan as the kernel reads it: the channels' modes (open-loop schedule, PD
heading, PD depth, zigzag), their gains, the schedules and the memory carried from step to step.
Plain numpy (numba compiles the controllers that read them: ``control/controllers.py``), so that a
maneuver's document is read without loading the compiler.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

# channel modes
SCHEDULE, HEADING_PD, DEPTH_PD, ZIGZAG = 0, 1, 2, 3
# schedule interpolation
LINEAR, HOLD = 0, 1

# gains[] layout
(G_HEADING_KP, G_HEADING_KD, G_DEPTH_KP, G_DEPTH_KD, G_PITCH_KP, G_PITCH_KD, G_MAX_PITCH,
 G_ZIG_R_AMP, G_ZIG_R_SWITCH, G_ZIG_R_START,
 G_ZIG_S_AMP, G_ZIG_S_SWITCH, G_ZIG_S_START) = range(13)  # fmt: skip
N_GAINS = G_ZIG_S_START + 1
# mem[] layout: controller and actuator state carried from step to step
M_ZIG_R_SIGN, M_ZIG_S_SIGN, M_ZIG_R_REF, M_ZIG_S_REF, M_RUDDER, M_STERN, M_ZIG_R_ON, M_ZIG_S_ON = range(8)
N_MEM = M_ZIG_S_ON + 1


class PlanArrays(NamedTuple):
    """A :class:`ControlPlan` as the compiled kernel reads it.

    Parameters
    ----------
    modes : (4,) int array
        (rudder mode, stern mode, rudder interpolation, stern interpolation).
    gains : (N_GAINS,) float array
        The gains, ``G_*`` layout (SI, radians).
    rudder_times, rudder_values, stern_times, stern_values : float arrays
        The channels' schedules: times [s], values [rad] or [m] (:class:`Channel`).
    """

    modes: IntArray
    gains: FloatArray
    rudder_times: FloatArray
    rudder_values: FloatArray
    stern_times: FloatArray
    stern_values: FloatArray


@dataclass(frozen=True, eq=False)
class Channel:
    """One fin pair's command law.

    Parameters
    ----------
    mode : int
        ``SCHEDULE`` (fin angles), ``HEADING_PD`` or ``DEPTH_PD`` (references), ``ZIGZAG``.
    times_s : float array
        Schedule times, non-decreasing [s].
    values : float array
        Scheduled fin angle [rad], heading [rad] or depth [m].
    interpolation : int
        ``LINEAR``, or ``HOLD`` (the value of the last point passed).
    """

    mode: int
    times_s: FloatArray = field(default_factory=lambda: np.zeros(1))
    values: FloatArray = field(default_factory=lambda: np.zeros(1))
    interpolation: int = HOLD


@dataclass(frozen=True, eq=False)
class ControlPlan:
    """The rudder and stern-plane laws of a maneuver, with the gains (SI, radians).

    The gains have no defaults here: they are ``maneuvers.base.Gains``' (in degrees), converted
    by ``Gains.apply``.

    Parameters
    ----------
    rudder : Channel
        The rudder's law.
    stern : Channel
        The stern planes' law.
    heading_kp : float
        Rudder per heading error [rad/rad].
    heading_kd_s : float
        Rudder per yaw rate [s].
    depth_kp_rad_m : float
        Pitch reference per depth error [rad/m].
    depth_kd_rad_s_m : float
        Pitch reference per heave rate ż [rad/(m/s)].
    pitch_kp : float
        Stern plane per pitch error [rad/rad].
    pitch_kd_s : float
        Stern plane per pitch rate [s].
    max_pitch_rad : float
        Limit of the pitch reference [rad].
    zigzag_rudder, zigzag_stern : tuple[float, float, float]
        A zigzag channel's amplitude [rad], switch [rad] and start [s]; zeros when unused.
    """

    rudder: Channel
    stern: Channel
    heading_kp: float
    heading_kd_s: float
    depth_kp_rad_m: float
    depth_kd_rad_s_m: float
    pitch_kp: float
    pitch_kd_s: float
    max_pitch_rad: float
    zigzag_rudder: tuple[float, float, float] = (0.0, 0.0, 0.0)
    zigzag_stern: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def arrays(self) -> PlanArrays:
        """The plan as the kernel's arrays.

        Returns
        -------
        PlanArrays
            The modes, the gains in ``G_*`` order and the channels' schedules, C-contiguous.
        """
        modes = np.array(
            [self.rudder.mode, self.stern.mode, self.rudder.interpolation, self.stern.interpolation],
            dtype=np.int64,
        )
        gains = np.array(
            [
                self.heading_kp,
                self.heading_kd_s,
                self.depth_kp_rad_m,
                self.depth_kd_rad_s_m,
                self.pitch_kp,
                self.pitch_kd_s,
                self.max_pitch_rad,
                *self.zigzag_rudder,
                *self.zigzag_stern,
            ],
            dtype=np.float64,
        )
        f = lambda a: np.ascontiguousarray(a, dtype=np.float64)  # noqa: E731
        return PlanArrays(
            modes,
            gains,
            f(self.rudder.times_s),
            f(self.rudder.values),
            f(self.stern.times_s),
            f(self.stern.values),
        )


def initial_memory(rudder_rad: float = 0.0, stern_rad: float = 0.0) -> FloatArray:
    """Controller and actuator memory at t = 0: fins at the given angles, zigzags not started.

    Parameters
    ----------
    rudder_rad : float
        Rudder angle [rad].
    stern_rad : float
        Stern-plane angle [rad].

    Returns
    -------
    (N_MEM,) float array
        The memory, ``M_*`` layout: fin angles and zigzag references [rad], signs and flags [-].
    """
    mem = np.zeros(N_MEM)
    mem[M_ZIG_R_SIGN] = 1.0
    mem[M_ZIG_S_SIGN] = 1.0
    mem[M_RUDDER] = rudder_rad
    mem[M_STERN] = stern_rad
    return mem
