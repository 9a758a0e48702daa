"""The simulator export targets: one entry per file a target reads, as ``/catalog/export-targets`` serves it.

A target is one module of this package plus one line of :data:`TARGETS`; the CLI's ``--target``
choices, the service's routes and the GUI's download menu read this registry.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

from auvsim_core.design import MAX_SPEED_M_S, Design
from auvsim_core.errors import DesignError, SimulationError
from auvsim_core.export.simulators import gz_sim, holoocean, mss, pvs, stonefish, uuv
from auvsim_core.export.simulators.file import Export
from auvsim_core.export.simulators.vehicle import ExportVehicle, Reduction, export_vehicle


@dataclass(frozen=True)
class Target:
    """One simulator file format.

    Parameters
    ----------
    name : str
        The target's name (``--target``, the routes' ``{target}``).
    title : str
        The simulator and what the file is, in a few words.
    media_type : str
        The file's media type.
    extension : str
        The file name's extension, without the dot.
    docs : str
        The docs page of the target (where the file goes, how to launch it, what it drops).
    reductions : tuple of Reduction
        What the target cannot hold of AUVSIM's model.
    write : callable
        ``(vehicle) -> str``: the file.
    stem : callable
        ``(design name) -> str``: the file name without its extension (MSS: the function's name).
    """

    name: str
    title: str
    media_type: str
    extension: str
    docs: str
    reductions: tuple[Reduction, ...]
    write: Callable[[ExportVehicle], str]
    stem: Callable[[str], str] = str

    def to_dict(self) -> dict[str, object]:
        """The JSON of ``GET /catalog/export-targets`` for this target.

        Returns
        -------
        dict of str to object
            ``name``, ``title``, ``media_type``, ``extension``, ``docs`` and ``dropped`` (the labels
            of what the target drops).
        """
        return {
            "name": self.name,
            "title": self.title,
            "media_type": self.media_type,
            "extension": self.extension,
            "docs": self.docs,
            "dropped": [r.label for r in self.reductions],
        }


TARGETS: dict[str, Target] = {
    t.name: t
    for t in (
        Target(
            "gz-sim",
            "Gazebo (gz-sim 8 Harmonic and later, DART): SDF model with <fluid_added_mass>, the "
            "hydrodynamics, LiftDrag and thruster systems",
            "application/xml",
            "sdf",
            "exports.md#gz-sim",
            gz_sim.REDUCTIONS,
            gz_sim.write_sdf,
        ),
        Target(
            "gz-sim-legacy",
            "Gazebo (gz-sim, any physics engine): SDF model with the hydrodynamics system's own added-mass "
            "tags (explicit: conditionally stable)",
            "application/xml",
            "sdf",
            "exports.md#gz-sim-legacy",
            gz_sim.REDUCTIONS,
            partial(gz_sim.write_sdf, legacy=True),
        ),
        Target(
            "uuv",
            "uuv_simulator / DAVE (Gazebo classic): xacro robot with the fossen hydrodynamic model, fin and "
            "thruster plugins",
            "application/xml",
            "xacro",
            "exports.md#uuv",
            uuv.REDUCTIONS,
            uuv.write_xacro,
        ),
        Target(
            "mss",
            "MSS (Fossen's Marine Systems Simulator, MATLAB or GNU Octave): a vehicle function in the layout "
            "of npsauv.m, the nondimensional SNAME set",
            "text/x-matlab",
            "m",
            "exports.md#mss",
            mss.REDUCTIONS,
            mss.write_m,
            mss.function_name,
        ),
        Target(
            "pvs",
            "Python Vehicle Simulator: a vehicle module in the shape of vehicles/remus100.py (its dynamics "
            "method and the attributes simulate reads), dimensional coefficients",
            "text/x-python",
            "py",
            "exports.md#pvs",
            pvs.REDUCTIONS,
            pvs.write_py,
            mss.function_name,
        ),
        Target(
            "stonefish",
            "Stonefish: a robot scenario file for <include> (a submerged cylinder's mass, inertia, CG and "
            "drag weights, rudder actuators, a thruster); its body hydrodynamics are its own",
            "application/xml",
            "scn",
            "exports.md#stonefish",
            stonefish.REDUCTIONS,
            stonefish.write_scn,
        ),
        Target(
            "holoocean",
            "HoloOcean (its Fossen-based torpedo): the agent's dynamics and actuator parameters as a "
            "scenario fragment; its hull model is a spheroid's of the design's size",
            "application/json",
            "json",
            "exports.md#holoocean",
            holoocean.REDUCTIONS,
            holoocean.write_json,
        ),
    )
}
"""Every export target by name, in the catalog's order."""


def export(design: Design, target: str, speed_m_s: float | None = None) -> Export:
    """The design written for a simulator.

    Parameters
    ----------
    design : Design
        A validated design.
    target : str
        A name of :data:`TARGETS`.
    speed_m_s : float or None
        Straight-run speed of the trim and the linearised terms [m/s]; None: the design's.

    Returns
    -------
    Export
        The file.

    Raises
    ------
    DesignError
        An unknown target, a speed outside (0, 20] m/s, or a design whose model fails in the
        paper's 15° turn (the header's shares come from that run).
    """
    if target not in TARGETS:
        raise DesignError("target", target, f"one of {', '.join(TARGETS)}")
    speed = design.speed_m_s if speed_m_s is None else speed_m_s
    if not 0.0 < speed <= MAX_SPEED_M_S:
        raise DesignError("speed_m_s", speed, f"in (0, {MAX_SPEED_M_S:g}] m/s")
    entry = TARGETS[target]
    try:
        vehicle = export_vehicle(design, speed, entry.reductions)
        text = entry.write(vehicle)
    except SimulationError as exc:
        raise DesignError(
            "design", design.name, f"a design whose model runs the paper's 15 deg turn (the shares): {exc}"
        ) from exc
    return Export(text, f"{entry.stem(design.name)}.{entry.extension}", entry.media_type)
