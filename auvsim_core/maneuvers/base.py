"""What every maneuver is: one registered class (``maneuvers/catalog.py``) that declares it whole.

A maneuver's class gives its settings (each dataclass field declared with
:func:`~auvsim_core.maneuvers.setting.setting`: default, unit, range, label), its fin laws
(``_fins``), its metrics (``measure``, the names it puts in ``METRICS``), the metrics a
sensitivity study reads by default (``SENSITIVITY_METRICS``), and a title, a reference and a run's
typical duration for the catalog. The scenario reader, the metrics, the studies, the catalog and
the GUI's form all read the class: adding a maneuver is one file and one catalog line.

Angles are degrees in documents and radians in plans (README, Conventions).
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any, ClassVar, Self

import numpy as np

from auvsim_core.control.plan import DEPTH_PD, HEADING_PD, HOLD, SCHEDULE, Channel, ControlPlan
from auvsim_core.design import Design
from auvsim_core.maneuvers.setting import setting
from auvsim_core.validate import REQUIRED, Field, declared, join, read_fields, section

if TYPE_CHECKING:
    from auvsim_core.metrics.common import MetricSet
    from auvsim_core.simulation.trajectory import Columns


@dataclass(frozen=True)
class Maneuver(ABC):
    """A maneuver type: ``kind``, ``start_s`` (execute time for the metrics), a plan, its metrics.

    Each maneuver is a frozen dataclass of this class whose fields are its settings; it gives its
    fin laws (``_fins``) and its metrics (``measure``), and the public methods below serve them
    all. A setting whose default depends on the design or on another setting overrides
    ``_default``.
    """

    kind: ClassVar[str]
    """``maneuver.type`` in the scenario document."""
    TITLE: ClassVar[str]
    """The maneuver in a few words."""
    REFERENCE: ClassVar[str]
    """Where it is defined (the paper's section, a standard)."""
    DURATION_S: ClassVar[float]
    """A run long enough to measure it from the execute time [s] (a form's time for it)."""
    METRICS: ClassVar[tuple[str, ...]]
    """The metrics that :meth:`measure` puts, beside those of every run."""
    SENSITIVITY_METRICS: ClassVar[tuple[str, ...]]
    """The metrics a sensitivity study of this maneuver reads when it names none."""

    @property
    @abstractmethod
    def start_s(self) -> float:
        """The execute time the metrics measure from [s]."""

    @classmethod
    def from_document(cls, doc: Mapping[str, Any], path: str, design: Design) -> Self:
        """The maneuver of a scenario's ``maneuver`` object, each absent key at its default.

        Parameters
        ----------
        doc : mapping
            The ``maneuver`` object.
        path : str
            Its dotted path, for messages.
        design : Design
            The vehicle (its fins' ``max_deflection_deg`` bounds the angles).

        Returns
        -------
        Maneuver
            The validated maneuver, of this type.

        Raises
        ------
        DesignError
            A value out of its range, naming the field.
        """
        read: dict[str, Any] = {}
        for spec in cls.settings():  # in the order of the fields: a default may depend on those before
            default = cls._default(spec, read, design)
            read[spec.name] = spec.read(doc, path, default=default, limit=design.fins.max_deflection_deg)
        return cls(**read)

    @classmethod
    def settings(cls) -> tuple[Field, ...]:
        """The settings of this maneuver's document (beside ``type`` and ``gains``).

        Returns
        -------
        tuple of Field
            One per field, in the order of the fields.
        """
        return declared(cls)

    @classmethod
    def keys(cls) -> tuple[str, ...]:
        """The keys of this maneuver's document beside ``type`` and ``gains``: its settings' names.

        Returns
        -------
        tuple of str
            The settings' names, in the order of the fields.
        """
        return tuple(s.name for s in cls.settings())

    @classmethod
    def _default(cls, spec: Field, read: Mapping[str, Any], design: Design) -> Any:
        """The value of ``spec`` when the document leaves it out: its field's default (:data:`REQUIRED`
        when required). ``read`` holds the settings read before it."""
        return REQUIRED if spec.required else getattr(cls, spec.name)

    def default_initial_depth_m(self) -> float | None:
        """The scenario's initial depth when its document gives none [m]; None: the scenario's own."""
        return None

    def plan(self, gains: Gains, initial_depth_m: float, initial_heading_rad: float) -> ControlPlan:
        """The fin laws of this maneuver from a start condition.

        Parameters
        ----------
        gains : Gains
            Autopilot gains, for the closed-loop channels.
        initial_depth_m : float
            Depth at t = 0 [m], held where the maneuver holds depth.
        initial_heading_rad : float
            Heading at t = 0 [rad], held where the maneuver holds heading.

        Returns
        -------
        ControlPlan
            The rudder and stern-plane laws, in radians.
        """
        rudder, stern = self._fins(initial_depth_m, initial_heading_rad)
        return gains.apply(rudder, stern, **self._zigzag())

    @abstractmethod
    def _fins(self, initial_depth_m: float, initial_heading_rad: float) -> tuple[Channel, Channel]:
        """The rudder's and the stern planes' laws of :meth:`plan`, in radians."""

    def _zigzag(self) -> dict[str, tuple[float, float, float]]:
        """``Gains.apply``'s zigzag law of a ``ZIGZAG`` channel (none here)."""
        return {}

    @abstractmethod
    def measure(self, traj: Columns, length_m: float, out: MetricSet) -> None:
        """Put this maneuver's metrics (:attr:`METRICS`) of a run into ``out``.

        Parameters
        ----------
        traj : Columns
            The run's columns (``simulation.trajectory.COLUMNS``).
        length_m : float
            The vehicle's length [m], for the figures in lengths.
        out : MetricSet
            Where the metrics are put (every run's are already there).
        """

    def to_dict(self) -> dict[str, Any]:
        """The maneuver as the scenario document writes it, defaults filled in.

        Returns
        -------
        dict
            ``type`` and the maneuver's settings by their names, in the order of the fields
            (angles [deg], times [s], a table as a list of row objects).
        """
        return {
            "type": self.kind,
            **{s.name: s.write(getattr(self, s.name)) for s in self.settings()},
        }


@dataclass(frozen=True)
class Gains:
    """Autopilot gains (paper §6.2 PD depth on the stern planes with pitch damping; heading PD).

    Parameters
    ----------
    heading_kp : float
        Rudder per heading error [deg/deg].
    heading_kd_s : float
        Rudder per yaw rate [deg/(deg/s)] = [s].
    depth_kp_deg_m : float
        Pitch reference per depth error [deg/m].
    depth_kd_deg_s_m : float
        Pitch reference per heave rate ż [deg/(m/s)].
    pitch_kp : float
        Stern plane per pitch error [deg/deg].
    pitch_kd_s : float
        Stern plane per pitch rate [s].
    max_pitch_deg : float
        Limit of the pitch reference [deg].
    """

    heading_kp: float = setting("number", 1.0, "Heading gain", "deg/deg", ge=0.0, le=100.0)
    heading_kd_s: float = setting("number", 2.0, "Yaw-rate gain", "s", ge=0.0, le=100.0)
    depth_kp_deg_m: float = setting("number", 15.0, "Depth gain", "deg/m", ge=0.0, le=1000.0)
    depth_kd_deg_s_m: float = setting("number", 0.0, "Heave-rate gain", "deg/(m/s)", ge=0.0, le=1000.0)
    pitch_kp: float = setting("number", 2.0, "Pitch gain", "deg/deg", ge=0.0, le=100.0)
    pitch_kd_s: float = setting("number", 2.0, "Pitch-rate gain", "s", ge=0.0, le=100.0)
    max_pitch_deg: float = setting("number", 20.0, "Pitch reference limit", "deg", gt=0.0, le=80.0)

    def to_dict(self) -> dict[str, float]:
        """The gains as the scenario's ``maneuver.gains`` writes them.

        Returns
        -------
        dict[str, float]
            Every gain by its field name, in its document unit.
        """
        return asdict(self)

    def apply(self, rudder: Channel, stern: Channel, **zigzag: Any) -> ControlPlan:
        """The plan of two fin laws with these gains, in radians.

        Parameters
        ----------
        rudder : Channel
            The rudder's law.
        stern : Channel
            The stern planes' law.
        **zigzag : tuple[float, float, float]
            ``zigzag_rudder`` or ``zigzag_stern``: (amplitude [rad], switch [rad], start [s]).

        Returns
        -------
        ControlPlan
            The laws with the gains converted to radians.
        """
        return ControlPlan(
            rudder=rudder,
            stern=stern,
            heading_kp=self.heading_kp,
            heading_kd_s=self.heading_kd_s,
            depth_kp_rad_m=math.radians(self.depth_kp_deg_m),
            depth_kd_rad_s_m=math.radians(self.depth_kd_deg_s_m),
            pitch_kp=self.pitch_kp,
            pitch_kd_s=self.pitch_kd_s,
            max_pitch_rad=math.radians(self.max_pitch_deg),
            **zigzag,
        )


def parse_gains(doc: Mapping[str, Any], maneuver_path: str = "maneuver") -> Gains:
    """The maneuver's optional ``gains`` object; every gain has its :class:`Gains` default.

    Parameters
    ----------
    doc : mapping
        The maneuver document.
    maneuver_path : str
        Its dotted path, for messages.

    Returns
    -------
    Gains
        The gains.

    Raises
    ------
    DesignError
        ``gains`` not an object, or a gain not a number in its range.
    """
    g = section(doc, "gains", maneuver_path, required=False)
    path = join(maneuver_path, "gains")
    return Gains(**read_fields(g, declared(Gains), path))


def constant(value: float) -> Channel:
    """An open-loop channel holding one fin angle.

    Parameters
    ----------
    value : float
        The fin angle [rad].

    Returns
    -------
    Channel
        A one-point held schedule.
    """
    return Channel(SCHEDULE, np.zeros(1), np.array([value]), HOLD)


def step(start_s: float, value: float) -> Channel:
    """A fin at 0 until ``start_s``, then at ``value`` (the actuator's rate limit makes the ramp).

    Parameters
    ----------
    start_s : float
        Time of the step [s].
    value : float
        The fin angle after it [rad].

    Returns
    -------
    Channel
        A two-point held schedule.
    """
    return Channel(SCHEDULE, np.array([0.0, start_s]), np.array([0.0, value]), HOLD)


def hold_heading(heading_rad: float) -> Channel:
    """The heading autopilot on the rudder, holding one heading.

    Parameters
    ----------
    heading_rad : float
        The heading to hold [rad].

    Returns
    -------
    Channel
        A ``HEADING_PD`` channel.
    """
    return Channel(HEADING_PD, np.zeros(1), np.array([heading_rad]), HOLD)


def hold_depth(depth_m: float) -> Channel:
    """The depth autopilot on the stern planes, holding one depth.

    Parameters
    ----------
    depth_m : float
        The depth to hold, positive down [m].

    Returns
    -------
    Channel
        A ``DEPTH_PD`` channel.
    """
    return Channel(DEPTH_PD, np.zeros(1), np.array([depth_m]), HOLD)
