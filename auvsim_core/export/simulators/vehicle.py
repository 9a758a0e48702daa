"""What every simulator export carries: the vehicle model a target can hold, and what it drops.

A target cannot hold all of AUVSIM's model (``dynamics/model.py``). Each export is written from a
*kept* model, AUVSIM's own with the terms the target cannot express taken out one reduction at a
time (:data:`REDUCTIONS`): the round-trip tests compare a target's force law, fed from the file,
against AUVSIM's run of that kept model, and the header gives each reduction's share of the force
over the paper's 15° turn (:func:`dropped_shares`).

Frames: AUVSIM's body axes are SNAME's (x forward, y starboard, z down, origin at the CB);
Gazebo's links are x forward, y left, z up (FLU). :func:`to_flu` is the one conversion.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import lru_cache, partial
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from auvsim_core import __version__
from auvsim_core.dynamics.model import FinLift, VehicleModel

if TYPE_CHECKING:
    from auvsim_core.design import Design
    from auvsim_core.hydro.derivatives import Derivatives

FloatArray = NDArray[np.float64]

FLU_FLIP = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])
"""Sign of each axis (x, y, z, roll, pitch, yaw) from SNAME's FRD body axes to FLU."""

AXES = "xyzkmn"
"""Force/moment index letters (X, Y, Z, K, M, N), as Gazebo's tags spell them."""
VELOCITIES = "UVWPQR"
"""Velocity index letters (u, v, w, p, q, r), as Gazebo's tags spell them."""


def to_flu(tensor: FloatArray, signed_axes: int | None = None) -> FloatArray:
    """A tensor over the 6 body axes from SNAME's FRD to FLU (x forward, y left, z up).

    y and z are reversed, and with them the rotations about them (q, r): a component changes sign
    when it carries an odd number of the indices y, z, pitch, yaw (v, w, q, r; Y, Z, M, N), an
    index inside an absolute value not counted (Yvv v|v| keeps its sign: Y and v flip, |v| does
    not). The map is its own inverse.

    Parameters
    ----------
    tensor : float array of shape (6,), (6, 6), (6, 6, 6), …
        Components on the axes (x, y, z, roll, pitch, yaw) in FRD [SI].
    signed_axes : int or None
        How many leading axes of ``tensor`` are signed indices; the rest are inside absolute
        values (None: all are signed).

    Returns
    -------
    float array
        The same components in FLU [SI].

    References
    ----------
    Fossen, T. I. (2011). Handbook of Marine Craft Hydrodynamics and Motion Control. Wiley,
    Section 2.1 (the SNAME body axes; a change of axes by the reflection diag(1, −1, −1)).
    """
    out = np.array(tensor, dtype=float)
    for axis in range(out.ndim if signed_axes is None else signed_axes):
        shape = [1] * out.ndim
        shape[axis] = 6
        out = out * FLU_FLIP.reshape(shape)
    return out


def damping_tensors(model: VehicleModel) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The model's hull force law as Gazebo's three coefficient tensors, SNAME FRD.

    F_i = Σ_j ν_j (L_ij + Σ_k A_ijk |ν_k| + Q_ijk ν_k), the form of gz-sim's
    ``hydrodynamics::buildDampingMatrix`` (Fossen's sign: damping negative), with the model's
    residual coefficients (``VehicleModel.coefficient``: the fins' lift taken out, split cross flow
    when the model is split).

    Parameters
    ----------
    model : VehicleModel
        The kept model.

    Returns
    -------
    linear : (6, 6) float array
        L_ij [kg/s, kg m/s, kg m²/s].
    quadratic_abs : (6, 6, 6) float array
        A_ijk, the ν_j |ν_k| terms [kg/m, kg, kg m].
    quadratic : (6, 6, 6) float array
        Q_ijk, the ν_j ν_k terms [kg/m, kg, kg m].
    """
    c = model.coefficient
    lin, qa, q = np.zeros((6, 6)), np.zeros((6, 6, 6)), np.zeros((6, 6, 6))
    for i, name in ((1, "Yv"), (2, "Zw"), (3, "Kp"), (4, "Mq"), (5, "Nr")):
        lin[i, i] = c(name)
    # X = Xuu u|u| …, Y = Yvv v|v| + Yrr r|r| …: (force, velocity, |velocity|); model.py's module doc
    for (i, j, k), name in {
        (0, 0, 0): "Xuu", (1, 1, 1): "Yvv", (1, 5, 5): "Yrr", (2, 2, 2): "Zww", (2, 4, 4): "Zqq",
        (3, 3, 3): "Kpp", (4, 2, 2): "Mww", (4, 4, 4): "Mqq", (5, 1, 1): "Nvv", (5, 5, 5): "Nrr",
    }.items():  # fmt: skip
        qa[i, j, k] = c(name)
    for (i, j, k), name in {
        (0, 1, 5): "Xvr", (0, 2, 4): "Xwq", (0, 5, 5): "Xrr", (0, 4, 4): "Xqq",
        (1, 0, 1): "Yuv", (1, 0, 5): "Yur", (1, 2, 3): "Ywp", (1, 3, 4): "Ypq",
        (2, 0, 2): "Zuw", (2, 0, 4): "Zuq", (2, 1, 3): "Zvp", (2, 5, 3): "Zrp",
        (3, 0, 3): "Kup",
        (4, 0, 2): "Muw", (4, 0, 4): "Muq", (4, 1, 3): "Mvp", (4, 5, 3): "Mrp",
        (5, 0, 1): "Nuv", (5, 0, 5): "Nur", (5, 2, 3): "Nwp", (5, 3, 4): "Npq",
    }.items():  # fmt: skip
        q[i, j, k] = c(name)
    return lin, qa, q


def coriolis_tensor(mass: FloatArray) -> FloatArray:
    """C(M)(ν)ν as a quadratic form: T_ijk with (C(M)(ν)ν)_i = Σ_jk T_ijk ν_j ν_k.

    C(M)(ν) is linear in ν (Fossen 2011, Theorem 3.2), so T_ijk = C(M)(e_k)_ij.

    Parameters
    ----------
    mass : (6, 6) float array
        A symmetric inertia matrix [kg, kg m, kg m²].

    Returns
    -------
    (6, 6, 6) float array
        T_ijk [kg, kg m, kg m²].
    """
    from auvsim_core.dynamics.rhs import coriolis_matrix  # the simulator's module: loaded when written

    return np.stack([coriolis_matrix(mass, e) for e in np.eye(6)], axis=-1)


def coupling_correction(model: VehicleModel, target_coriolis_mass: FloatArray) -> FloatArray:
    """Quadratic terms that turn a target's added-mass Coriolis into the model's, SNAME FRD.

    A target that builds −C_A(ν)ν from ``target_coriolis_mass`` (gz-sim's DART from the full
    ``fluid_added_mass``; its legacy plugin from the diagonal) differs from the model's couple
    −C(M_c)(ν)ν (``VehicleModel.coupling_mass``, M_A less the fins' with ``hydro.fin_coupling =
    lift``) by a quadratic form: +C(M_t − M_c)(ν)ν, exported as plain quadratic terms.

    Parameters
    ----------
    model : VehicleModel
        The kept model.
    target_coriolis_mass : (6, 6) float array
        The added mass the target's Coriolis term is built from, FRD [kg, kg m, kg m²].

    Returns
    -------
    (6, 6, 6) float array
        Q_ijk to add to the ν_j ν_k terms [kg/m, kg, kg m].
    """
    return coriolis_tensor(np.asarray(target_coriolis_mass) - model.coupling_mass())


def fin_roll_damping(model: VehicleModel) -> float:
    """The fins' roll damping of a model with linear fin lift: Kup_fins = Yuudr y_r² + Zuuds y_s².

    With c(α) = α, the pairs' K = y_r (F₊ − F₋) + y_s (G₊ − G₋) of ``dynamics/model.py`` (each fin
    of a pair at ± p y_p/u) is exactly this times u p.

    Parameters
    ----------
    model : VehicleModel
        A model with linear fin lift (:func:`linear_fin_lift`).

    Returns
    -------
    float
        Kup of the fins, K = Kup u p [kg m/rad].
    """
    c = model.coefficient
    return c("Yuudr") * model.rudder_roll_arm_m**2 + c("Zuuds") * model.stern_roll_arm_m**2


# ---------------------------------------------------------------- reductions


def split_cross_flow(model: VehicleModel) -> VehicleModel:
    """The cross-flow drag in its split Taylor form (Yvv v|v|, Yrr r|r|, …), not the station sums.

    Parameters
    ----------
    model : VehicleModel
        A model.

    Returns
    -------
    VehicleModel
        The same with both planes ``split`` (the derivative set's split-form coefficients).
    """
    return replace(model, cross_flow={"horizontal": "split", "vertical": "split"})


def linear_fin_lift(model: VehicleModel) -> VehicleModel:
    """Fin lift linear in the effective angle: no cubic term, no stall.

    Parameters
    ----------
    model : VehicleModel
        A model.

    Returns
    -------
    VehicleModel
        The same with c(α) = α for both pairs.
    """
    linear = FinLift(0.0, math.inf)
    return replace(model, rudder_lift=linear, stern_lift=linear)


def linear_thrust(model: VehicleModel, speed_m_s: float) -> VehicleModel:
    """K_T(J) as its tangent at the self-propulsion J, and no propeller torque.

    Parameters
    ----------
    model : VehicleModel
        A model.
    speed_m_s : float
        The straight-run speed whose trim gives J₀ [m/s].

    Returns
    -------
    VehicleModel
        The same propeller with K_T = (k0 − k2 J₀²) + (k1 + 2 k2 J₀) J and K_Q = 0.
    """
    prop = model.propulsion
    j0 = prop.advance_ratio(model.trim_rps(speed_m_s), speed_m_s)
    k0, k1, k2 = prop.kt
    return replace(
        model, propulsion=replace(prop, kt=(k0 - k2 * j0**2, k1 + 2.0 * k2 * j0, 0.0), kq=(0.0, 0.0, 0.0))
    )


def thrust_at_trim(model: VehicleModel, speed_m_s: float) -> VehicleModel:
    """K_T(J) held at its value at the self-propulsion J, and no propeller torque.

    Parameters
    ----------
    model : VehicleModel
        A model.
    speed_m_s : float
        The straight-run speed whose trim gives J₀ [m/s].

    Returns
    -------
    VehicleModel
        The same propeller with K_T = K_T(J₀) and K_Q = 0 (thrust with n² alone).
    """
    prop = model.propulsion
    j0 = prop.advance_ratio(model.trim_rps(speed_m_s), speed_m_s)
    kt0 = float(np.polyval(prop.kt[::-1], j0))
    return replace(model, propulsion=replace(prop, kt=(kt0, 0.0, 0.0), kq=(0.0, 0.0, 0.0)))


def without_terms(*names: str) -> Callable[[VehicleModel, float], VehicleModel]:
    """A reduction that zeroes force-model coefficients.

    Parameters
    ----------
    *names : str
        Names of ``dynamics.model.TERMS``.

    Returns
    -------
    callable
        ``(model, speed_m_s) -> model`` with those residual coefficients 0.
    """

    def reduce(model: VehicleModel, speed_m_s: float) -> VehicleModel:
        return replace(model, coefficients={**model.coefficients, **dict.fromkeys(names, 0.0)})

    return reduce


@dataclass(frozen=True)
class Reduction:
    """One thing a target cannot hold: what it is, and the model without it.

    Parameters
    ----------
    label : str
        What is dropped, in words.
    apply : callable
        ``(model, speed_m_s) -> model``: the model with it replaced by what the target holds.
    """

    label: str
    apply: Callable[[VehicleModel, float], VehicleModel]


CROSS_FLOW = Reduction(
    "cross-flow drag integrated along the hull at the local (v + x r, w - x q): written in its split form "
    "Yvv v|v|, Yrr r|r|, Nvv v|v|, Nrr r|r| (and Zww, Zqq, Mww, Mqq)",
    lambda m, u: split_cross_flow(m),
)
FIN_LIFT = Reduction(
    "fin lift beyond linear (the section's cubic term and stall): lift linear in the effective angle",
    lambda m, u: linear_fin_lift(m),
)
THRUST = Reduction(
    "K_T(J)'s J^2 term (K_T as its tangent at the trim J) and the propeller's torque K_Q",
    linear_thrust,
)


# ---------------------------------------------------------------- the exported vehicle


@dataclass(frozen=True, eq=False)
class ExportVehicle:
    """A design's model as an export holds it, at the speed its speed-dependent terms assume.

    Parameters
    ----------
    design : Design
        The design.
    derivatives : Derivatives
        Its derivative set.
    full : VehicleModel
        AUVSIM's model of the design.
    kept : VehicleModel
        The model the file carries (``full`` after ``reductions``).
    reductions : tuple of Reduction
        What the target drops, in the order applied.
    speed_m_s : float
        Straight-run speed of the trim (propeller rate, K_T's tangent) [m/s].
    trim_rps : float
        Self-propulsion propeller rate of ``kept`` at that speed [1/s].
    """

    design: Design
    derivatives: Derivatives
    full: VehicleModel
    kept: VehicleModel
    reductions: tuple[Reduction, ...]
    speed_m_s: float
    trim_rps: float

    @property
    def volume_m3(self) -> float:
        """Displaced volume ∇ [m³]."""
        return float(self.derivatives.mass_properties.volume_m3)

    def fin_pairs(self) -> dict[str, tuple[float, float, float, float]]:
        """Each pair's lift point, roll arm and lift per u² and effective angle, SNAME.

        Returns
        -------
        dict
            ``rudder`` / ``stern_plane`` → (x from the CB [m], roll arm y_p [m], the pair's
            Yuudr or Zuuds [kg/m], incidence ratio κ [-]) of the kept model.
        """
        k = self.kept
        return {
            "rudder": (k.x_rudder_m, k.rudder_roll_arm_m, k.coefficient("Yuudr"), k.rudder_incidence),
            "stern_plane": (k.x_stern_m, k.stern_roll_arm_m, k.coefficient("Zuuds"), k.stern_incidence),
        }


def export_vehicle(design: Design, speed_m_s: float, reductions: tuple[Reduction, ...]) -> ExportVehicle:
    """The model a target holds: AUVSIM's, with ``reductions`` applied in turn.

    Parameters
    ----------
    design : Design
        A validated design.
    speed_m_s : float
        Straight-run speed of the trim [m/s].
    reductions : tuple of Reduction
        What the target cannot hold.

    Returns
    -------
    ExportVehicle
        The full and kept models and the trim.
    """
    from auvsim_core.hydro.derivatives import estimate_derivatives

    derivatives = estimate_derivatives(design)
    full = VehicleModel.from_derivatives(derivatives, design)
    kept = full
    for reduction in reductions:
        kept = reduction.apply(kept, speed_m_s)
    return ExportVehicle(design, derivatives, full, kept, reductions, speed_m_s, kept.trim_rps(speed_m_s))


def hydrodynamic_wrench(model: VehicleModel, row: FloatArray, n_rps: float) -> FloatArray:
    """Every fluid force of the model at one state: hull, cross flow, fins, propeller, C_A couple.

    Parameters
    ----------
    model : VehicleModel
        The model.
    row : (7,) float array
        u, v, w [m/s], p, q, r [rad/s] (through the water: no current), rudder and stern-plane
        angles [rad] packed as (ν, δr, δs).
    n_rps : float
        Propeller rate [1/s].

    Returns
    -------
    (6,) float array
        X, Y, Z [N], K, M, N [N m], FRD.
    """
    from auvsim_core.dynamics.rhs import (  # the simulator's module: loaded when written
        coriolis_matrix,
        cross_flow_forces,
        fin_forces,
        hydrodynamic_forces,
        propeller_roll_moment,
        propeller_thrust,
    )

    nu, dr, ds = row[:6], float(row[6]), float(row[7])
    prop = np.array(
        [
            propeller_thrust(model, n_rps, nu[0]),
            0.0,
            0.0,
            propeller_roll_moment(model, n_rps, nu[0]),
            0.0,
            0.0,
        ]
    )
    return (
        hydrodynamic_forces(model, nu)
        + cross_flow_forces(model, nu)
        + fin_forces(model, nu, dr, ds)
        + prop
        - coriolis_matrix(model.coupling_mass(), nu) @ nu
    )


def turning_states(design: Design, every: int = 25) -> tuple[FloatArray, float]:
    """The states of AUVSIM's run of the paper's 15° turning circle (``scenarios/turning.json``).

    The run is kept for the last designs asked (an export's shares and a target's own figures ask
    it of the same design): a design's document determines it.

    Parameters
    ----------
    design : Design
        The design (replacing the scenario's).
    every : int
        Keep every k-th step of 0.01 s.

    Returns
    -------
    rows : (n, 8) float array
        u, v, w, p, q, r, δr, δs [SI, rad] through the water (a copy).
    n_rps : float
        The run's propeller rate [1/s].
    """
    rows, n_rps = _turning_run(json.dumps(design.document, sort_keys=True), every)
    return rows.copy(), n_rps


@lru_cache(maxsize=16)
def _turning_run(document: str, every: int) -> tuple[FloatArray, float]:
    from auvsim_core import library
    from auvsim_core.maneuvers.scenario import parse_scenario
    from auvsim_core.simulation.runner import run

    doc = library.load("scenarios", "turning")
    scenario = parse_scenario({**doc, "design": json.loads(document), "output_every": every})
    done = run(scenario)
    c = done.columns
    rows = np.column_stack([c.kernel(n) for n in ("ur", "vr", "wr", "p", "q", "r", "rudder", "stern")])
    return rows, float(done.model["trim_rps"])


@dataclass(frozen=True)
class Share:
    """One dropped item's share of the force over the paper's 15° turn.

    Parameters
    ----------
    label : str
        What is dropped.
    per_axis : tuple of float
        RMS over the run of the force/moment it would have carried, over the RMS of the kept
        model's, for X, Y, Z, K, M, N [-]; nan where the kept model's is 0.
    """

    label: str
    per_axis: tuple[float, ...]

    def text(self) -> str:
        """The share as a header line: the six ratios in percent."""
        cells = " ".join(
            f"{a.upper()} {100 * s:.2g} %" if np.isfinite(s) else f"{a.upper()} -"
            for a, s in zip(AXES, self.per_axis, strict=True)
        )
        return f"{self.label}: {cells}"


def dropped_shares(
    vehicle: ExportVehicle, extra: tuple[tuple[str, Callable[[FloatArray], FloatArray]], ...] = ()
) -> list[Share]:
    """Each reduction's share of the force over the paper's 15° turn, from AUVSIM's full run.

    The states are the full model's run of ``scenarios/turning.json``; at each, a reduction's
    force is the difference of the fluid forces (:func:`hydrodynamic_wrench`) of the model before
    and after it, compared with the kept model's, axis by axis, as RMS over the run.

    Parameters
    ----------
    vehicle : ExportVehicle
        The exported vehicle.
    extra : tuple of (label, function)
        Further dropped items of a target, each a function of the (n, 8) states giving the (n, 6)
        force it drops (e.g. a quadratic term a format has no place for) [N, N m].

    Returns
    -------
    list of Share
        One per reduction, then one per extra item.
    """
    rows, n_rps = turning_states(vehicle.design)
    models = [vehicle.full]
    for reduction in vehicle.reductions:
        models.append(reduction.apply(models[-1], vehicle.speed_m_s))
    wrenches = [np.array([hydrodynamic_wrench(m, row, n_rps) for row in rows]) for m in models]
    kept_rms = np.sqrt(np.mean(wrenches[-1] ** 2, axis=0))

    def share(label: str, force: FloatArray) -> Share:
        rms = np.sqrt(np.mean(force**2, axis=0))
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(kept_rms > 0.0, rms / kept_rms, np.nan)
        return Share(label, tuple(float(x) for x in ratio))

    out = [share(r.label, wrenches[i] - wrenches[i + 1]) for i, r in enumerate(vehicle.reductions)]
    return out + [share(label, fn(rows)) for label, fn in extra]


FLOW_NORMAL_FIN_LIFT = (
    "the fins' lift normal to the local flow in the fin's plane and going with that flow's speed squared "
    "(AUVSIM's is normal to the axis and goes with u^2): a forward or backward component L sin(beta) at "
    "the flow's angle beta, and (1 + tan^2 beta) on the side force"
)
"""A difference of the target's fin law (gz-sim's LiftDrag, uuv_simulator's TwoLines), not a term it drops."""
SWEPT_FIN_LIFT = "; LiftDrag's cos^2 of the flow's angle to the fin's plane on the incidence's lift"
"""gz-sim's LiftDrag also scales the incidence's lift by cos²Λ of the flow along the span."""


def flow_normal_fin_lift(model: VehicleModel, rows: FloatArray, sweep: bool = False) -> FloatArray:
    """What a fin lift normal to the local flow, with that flow's speed squared, adds to the model's.

    gz-sim's LiftDrag (``LiftDrag.cc``) and uuv_simulator's TwoLines (``LiftDragModel.cc``) give a
    fin's lift ½ρV²A C_L normal to the flow V in the fin's plane; AUVSIM's is C u² α_eff normal to the
    axis (``dynamics/rhs.fin_forces``). At a pair's lift point the flow in the pair's plane is
    (u, v + x_r r) for the rudder and (u, w − x_s q) for the stern plane, at β = atan2(·, u); the
    same lift coefficient normal to it is the axis-normal lift Y times (1 + tan²β), turned by β:
    (−Y' sin β, Y' cos β) (a lift does no work on the flow). With ``sweep``, LiftDrag's
    ``cla α cos²Λ``: the incidence's part of α_eff scaled by cos²Λ, sin Λ the flow along the span
    (w − x_r q at the rudder, v + x_s r at the stern plane) over the flow's speed.

    Parameters
    ----------
    model : VehicleModel
        A model with linear fin lift (:func:`linear_fin_lift`).
    rows : (n, 8) float array
        States u, v, w, p, q, r, δr, δs [SI, rad] through the water.
    sweep : bool
        LiftDrag's cos²Λ on the incidence's lift (gz-sim), or not (uuv_simulator's TwoLines).

    Returns
    -------
    (n, 6) float array
        The target's fin force less AUVSIM's, X, Y, Z [N], K, M, N [N m], FRD.
    """
    from auvsim_core.dynamics.rhs import effective_angles  # the simulator's module: loaded when written

    c = model.coefficient
    out = np.zeros((len(rows), 6))
    for i, row in enumerate(rows):
        u, v, w, _, q, r = row[:6]
        dr, ds = float(row[6]), float(row[7])
        er, es = effective_angles(model, row[:6], dr, ds)
        xr, xs = model.x_rudder_m, model.x_stern_m
        for side, moment, coefficient, arm, delta, eff, flow, span in (
            (1, 5, c("Yuudr"), c("Nuudr") / c("Yuudr"), dr, er, v + xr * r, w - xr * q),
            (2, 4, c("Zuuds"), c("Muuds") / c("Zuuds"), ds, es, w - xs * q, v + xs * r),
        ):  # fmt: skip
            beta = math.atan2(flow, u)
            cos2 = 1.0 - span**2 / (u**2 + flow**2 + span**2) if sweep else 1.0
            lift = coefficient * u**2 * eff
            target = coefficient * (u**2 + flow**2) * (delta + (eff - delta) * cos2)
            out[i, 0] -= target * math.sin(beta)
            out[i, side] += target * math.cos(beta) - lift
            out[i, moment] += arm * (target * math.cos(beta) - lift)
    return out


def flow_normal_fin_lift_note(vehicle: ExportVehicle, sweep: bool = False) -> tuple[list[Share], str]:
    """The dropped items' shares and the header line of the fin law's difference (its share alike).

    Parameters
    ----------
    vehicle : ExportVehicle
        The exported vehicle of a target with LiftDrag's or TwoLines' fin law.
    sweep : bool
        LiftDrag's cos²Λ too (:func:`flow_normal_fin_lift`).

    Returns
    -------
    shares : list of Share
        :func:`dropped_shares`.
    note : str
        What :func:`flow_normal_fin_lift` adds to the kept model, with its share over the turn.
    """
    label = FLOW_NORMAL_FIN_LIFT + (SWEPT_FIN_LIFT if sweep else "")
    *shares, added = dropped_shares(
        vehicle, ((label, partial(flow_normal_fin_lift, vehicle.kept, sweep=sweep)),)
    )
    note = (
        "added by the target's fin law (not a dropped term; the round trip's reference, AUVSIM's run of the "
        f"kept model, lacks it), its share as the dropped items': {added.text()}"
    )
    return shares, note


def header_lines(
    vehicle: ExportVehicle, target: str, written_for: str, shares: list[Share], notes: tuple[str, ...]
) -> list[str]:
    """The lines every export starts with (each target wraps them in its comment syntax).

    Parameters
    ----------
    vehicle : ExportVehicle
        The exported vehicle.
    target : str
        The target's name (``export.simulators.catalog``).
    written_for : str
        The target version and the behaviour the file assumes.
    shares : list of Share
        The dropped items and their shares (:func:`dropped_shares`).
    notes : tuple of str
        The target's own statements (frames, reference point, warnings).

    Returns
    -------
    list of str
        Lines without comment markers.
    """
    design = vehicle.design
    switches = ", ".join(f"{k}={v}" for k, v in design.hydro.to_dict().items() if v is not None)
    lines = [
        f"AUVSIM {__version__} export for {target}: design '{design.name}' (method {design.method})",
        f"switches: {switches}",
        f"written for: {written_for}",
        f"speed of the linearised terms: {vehicle.speed_m_s:.6g} m/s; propeller trim "
        f"{vehicle.trim_rps:.6g} rev/s = {2 * math.pi * vehicle.trim_rps:.6g} rad/s",
        f"fins: +-{math.degrees(vehicle.kept.max_deflection_rad):.6g} deg at "
        f"{math.degrees(vehicle.kept.max_rate_rad_s):.6g} deg/s; rudder > 0 turns to starboard, "
        "stern plane > 0 pitches the nose down (AUVSIM's convention)",
        *notes,
        "dropped (share over the paper's 15 deg turn: RMS of the force it carried / RMS of the kept force, "
        "per axis):",
        *(f"  - {s.text()}" for s in shares),
    ]
    if design.derivatives_override:
        lines.append(f"user-given derivatives: {', '.join(sorted(design.derivatives_override))}")
    return lines
