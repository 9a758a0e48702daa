"""MSS (Fossen's Marine Systems Simulator): an Octave/MATLAB vehicle function in the layout of ``npsauv.m``.

``VESSELS/models/npsauv.m`` (cybergalactic/MSS) is a function ``[xdot, U, M] = npsauv(x, ui)``
holding a nondimensional (prime) SNAME set, scaled back with r2 = ½ρL², r3 = ½ρL³, r4 = ½ρL⁴,
r5 = ½ρL⁵ (Fossen 2021, Appendix D.2), the added mass as ``MA = r3 * Tinv * MA' * Tinv`` with
``Tinv = diag(1, 1, 1, L, L, L)``, and the equation of motion M ν̇ = τ solved for ν̇ with Euler-angle
kinematics. The export follows that layout with the kept model's force law in place of Healey and
Lienard's (1993) expansion: each residual term of ``dynamics/model.py`` as its prime with the scale of
its velocities (a force from two velocities: r2, times L for each rate; a moment: one L more), the
rigid-body and added-mass Coriolis and centripetal terms from M_RB and M_A (Fossen 2011, Theorem 3.2,
as MSS's ``m2c``), the restoring forces of MSS's ``gvect`` (Fossen 2011, Eq. 4.6) and the fins' lift
at their effective angles. The file is self-contained: its helpers are subfunctions.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

import numpy as np

from auvsim_core.dynamics.model import DAMPING_TERMS, FIN_TERMS, TERMS
from auvsim_core.export.simulators.vehicle import (
    CROSS_FLOW,
    FIN_LIFT,
    THRUST,
    ExportVehicle,
    dropped_shares,
    header_lines,
)

REDUCTIONS = (CROSS_FLOW, FIN_LIFT, THRUST)
"""What the MSS file cannot hold of AUVSIM's model, in the order applied (its force law is written
out in the file, so only what the prime set's polynomial form cannot say is dropped)."""

WRITTEN_FOR = (
    "MSS (cybergalactic/MSS, 2024 and later) under MATLAB or GNU Octave 7+: a vehicle function in the "
    "layout of VESSELS/models/npsauv.m, [xdot, U, M] = f(x, ui), self-contained (no MSS function called)"
)

RATES = "pqr"
AXIS_NAMES = "XYZKMN"
VELOCITY_NAMES = "uvwpqr"
VELOCITY_VARS = {"u": "u_r", "v": "v_r", "w": "w_r", "p": "p", "q": "q", "r": "r"}
FIN_FACTORS = {"Yuudr": "Ydr", "Nuudr": "Ndr", "Zuuds": "Zds", "Muuds": "Mds"}
"""The fins' dimensional coefficients and the primes the file holds (npsauv's names)."""


def function_name(design_name: str) -> str:
    """The MATLAB identifier of a design's function (and its file's stem).

    Parameters
    ----------
    design_name : str
        The design's name.

    Returns
    -------
    str
        Letters, digits and underscores, starting with a letter.
    """
    stem = re.sub(r"\W", "_", design_name)
    return stem if stem[:1].isalpha() else f"auv_{stem}"


def term_scale(name: str) -> tuple[int, bool]:
    """The power of L and whether the speed U0 scales a term's prime (Fossen 2021, Appendix D.2).

    Parameters
    ----------
    name : str
        A name of ``dynamics.model.TERMS`` (force letter, then its velocity letters; ``Yuudr``…).

    Returns
    -------
    power : int
        k in the dimensional coefficient = ½ρ L^k U0^s × prime.
    by_speed : bool
        True for a term linear in one velocity (Yv v…): s = 1, the prime taken at U0.
    """
    moment = name[0] in "KMN"
    if name in FIN_TERMS:
        return 2 + moment, False
    factors = name[1:]
    return 2 + moment + sum(f in RATES for f in factors), len(factors) == 1


def term_expression(name: str, variables: Mapping[str, str] = VELOCITY_VARS) -> str:
    """The term's velocity product as code (``u_r*abs(u_r)`` for the damping's a|a|).

    Parameters
    ----------
    name : str
        A hull term of ``dynamics.model.TERMS`` (not a fin term).
    variables : mapping of str to str
        The code's name of each velocity letter (u, v, w, p, q, r).

    Returns
    -------
    str
        The product, as ``rhs.hydrodynamic_forces`` forms it.
    """
    a = [variables[f] for f in name[1:]]
    if len(a) == 2 and a[0] == a[1] and name in DAMPING_TERMS:
        return f"{a[0]}*abs({a[1]})"
    return "*".join(a)


def _f(value: float) -> str:
    return f"{float(value) + 0.0:.12g}"


def _matrix(entries: dict[tuple[int, int], str]) -> str:
    rows = [" ".join(entries.get((i, j), "0") for j in range(6)) for i in range(6)]
    return "[ " + "\n        ".join(rows) + " ]"


def write_m(vehicle: ExportVehicle) -> str:
    """The MSS vehicle function of the kept model.

    Parameters
    ----------
    vehicle : ExportVehicle
        The design's kept model (:data:`REDUCTIONS`).

    Returns
    -------
    str
        The ``.m`` file: ``function [xdot, U, M, P] = <name>(x, ui)``, its header ``%`` comments.
    """
    k = vehicle.kept
    design = vehicle.design
    name = function_name(design.name)
    length, rho, u0 = design.hull.length_m, design.fluid.density_kg_m3, vehicle.speed_m_s
    c = k.coefficient
    prop = k.propulsion

    def prime(term: str, value: float) -> float:
        power, by_speed = term_scale(term)
        return value / (0.5 * rho * length**power * (u0 if by_speed else 1.0))

    hull = [t for t in TERMS if t not in FIN_TERMS and c(t) != 0.0]
    lines_coeff = [f"{t} = {_f(prime(t, c(t)))};" for t in hull]
    lines_coeff += [f"{p} = {_f(prime(t, c(t)))};" for t, p in FIN_FACTORS.items()]
    scale = {2: "r2", 3: "r3", 4: "r4", 5: "r5"}
    force: dict[str, list[str]] = {a: [] for a in AXIS_NAMES}
    for t in hull:
        power, by_speed = term_scale(t)
        force[t[0]].append(f"{scale[power]}{'*U0' if by_speed else ''}*{t}*{term_expression(t)}")

    def added(matrix: np.ndarray, suffix: str) -> tuple[list[str], str]:
        out, entries = [], {}
        for i in range(6):
            for j in range(6):
                if matrix[i, j] != 0.0:
                    var = f"{AXIS_NAMES[i]}{VELOCITY_NAMES[j]}dot{suffix}"
                    dim = 0.5 * rho * length ** (3 + (i >= 3) + (j >= 3))
                    out.append(f"{var} = {_f(-matrix[i, j] / dim)};")
                    entries[i, j] = var
        return out, _matrix(entries)

    ma_lines, ma_text = added(k.added_mass, "")
    fin_ma = k.added_mass - k.coupling_mass()
    fin_lines, fin_text = added(fin_ma, "_fin")
    io = k.rigid_body_mass()[3:, 3:]
    kt0, kt1, _ = prop.kt
    notes = (
        "frames: SNAME body axes (x forward, y starboard, z down), origin at the centre of buoyancy; "
        "NED positions, zyx Euler angles, as MSS",
        "state x = [u v w p q r xpos ypos zpos phi theta psi]' (12); input ui = [delta_r delta_s n]' "
        "(rad, rad, rpm): the fin angles the servo reached (the file saturates them at delta_max; the "
        "rate limit above is the caller's), n the propeller rate",
        f"primes: Fossen 2021, Appendix D.2 with L = {length:.6g} m; a term linear in one velocity "
        f"(Yv v, ...) is scaled with U0 = {u0:.6g} m/s, the export speed",
        "the fourth output P is every variable of the function (for inspection)",
    )
    shares = dropped_shares(vehicle)
    head = header_lines(vehicle, "mss", WRITTEN_FOR, shares, notes)
    n_trim_rpm = 60.0 * vehicle.trim_rps
    y_r, y_s = k.rudder_roll_arm_m, k.stern_roll_arm_m
    text = f"""function [xdot, U, M, P] = {name}(x, ui)
% [xdot, U, M, P] = {name}(x, ui): the AUV '{design.name}' for MSS, written by AUVSIM.
%
{chr(10).join("% " + line for line in head)}
%
% Example: xdot = {name}([{_f(u0)} zeros(1, 11)]', [0 0 {_f(n_trim_rpm)}]')

if nargin == 0, x = zeros(12, 1); ui = zeros(3, 1); end
if (length(x) ~= 12), error('x-vector must have dimension 12!'); end
if (length(ui) ~= 3), error('u-vector must have dimension 3!'); end

u_r = x(1); v_r = x(2); w_r = x(3);
p = x(4); q = x(5); r = x(6);
phi = x(10); theta = x(11); psi = x(12);
nu = x(1:6);
U = sqrt(u_r^2 + v_r^2 + w_r^2);

% Inputs: fin angles saturated, propeller rate in rev/s
delta_max = {_f(k.max_deflection_rad)};
delta_r = max(min(ui(1), delta_max), -delta_max);
delta_s = max(min(ui(2), delta_max), -delta_max);
n = ui(3) / 60;
n_trim = {_f(n_trim_rpm)};  % rpm of the straight run at U0

% AUV parameters (SI)
L = {_f(length)}; g = {_f(design.fluid.gravity_m_s2)}; rho = {_f(rho)}; U0 = {_f(u0)};
mass = {_f(k.mass_kg)}; W = {_f(k.weight_n)}; B = {_f(k.buoyancy_n)};
xG = {_f(k.xg_m)}; yG = 0; zG = {_f(k.zg_m)};
xB = 0; yB = 0; zB = 0;
Ix = {_f(io[0, 0])}; Iy = {_f(io[1, 1])}; Iz = {_f(io[2, 2])};  % about the CB
Ixy = {_f(-io[0, 1])}; Iyz = {_f(-io[1, 2])}; Ixz = {_f(-io[0, 2])};
r_bg = [xG yG zG]';
r_bb = [xB yB zB]';

% Prime-scaling variables (Fossen 2021, Appendix D.2)
Tinv = diag([1 1 1 L L L]);
r2 = (1/2) * rho * L^2;
r3 = (1/2) * rho * L^3;
r4 = (1/2) * rho * L^4;
r5 = (1/2) * rho * L^5;

% Nondimensional hydrodynamic derivatives (residuals: the Coriolis couple and the fins' incidence
% lift are in their own terms below)
{chr(10).join(lines_coeff)}

% Fins: lift points from the CB (m), roll arms (m), incidence over deflection ratios
x_r = {_f(k.x_rudder_m)}; y_r = {_f(y_r)}; kappa_r = {_f(k.rudder_incidence)};
x_s = {_f(k.x_stern_m)}; y_s = {_f(y_s)}; kappa_s = {_f(k.stern_incidence)};

% Propeller: T = (1 - t) rho D^4 (KT0 n|n| + KT1 |n| (1 - w) u / D)
D_prop = {_f(prop.diameter_m)}; t_prop = {_f(prop.thrust_deduction)}; w_prop = {_f(prop.wake_fraction)};
KT0 = {_f(kt0)}; KT1 = {_f(kt1)};

% Rigid-body and added mass matrices (Fossen 2021, Chapter 3); MA_fin: the fins' part, not in C_A
{chr(10).join(ma_lines + fin_lines)}
I_o = [ Ix -Ixy -Ixz
       -Ixy Iy -Iyz
       -Ixz -Iyz Iz ];
MRB = [ mass * eye(3)        -mass * skew3(r_bg)
        mass * skew3(r_bg)   I_o ];
MA = -{ma_text};
MA = r3 * Tinv * MA * Tinv;
MA_fin = -{fin_text};
MA_fin = r3 * Tinv * MA_fin * Tinv;
M = MRB + MA;

% Fin forces at the effective angles (Hasanvand and Seif 2026, Eq. 28-29), lift linear in the angle
delta_r_eff = delta_r + kappa_r * atan2(v_r + x_r * r, u_r);
delta_s_eff = delta_s + kappa_s * atan2(w_r - x_s * q, u_r);
tau_fins = [ 0
             r2 * Ydr * u_r^2 * delta_r_eff
             r2 * Zds * u_r^2 * delta_s_eff
             (r2 * Ydr * y_r^2 + r2 * Zds * y_s^2) * u_r * p
             r3 * Mds * u_r^2 * delta_s_eff
             r3 * Ndr * u_r^2 * delta_r_eff ];

% Propeller thrust on the axis
T = (1 - t_prop) * rho * D_prop^4 * (KT0 * n * abs(n) + KT1 * abs(n) * (1 - w_prop) * u_r / D_prop);
tau_prop = [T 0 0 0 0 0]';

% Hydrodynamic forces and moments (residual terms)
X_h = {" + ".join(force["X"]) or "0"};
Y_h = {" + ".join(force["Y"]) or "0"};
Z_h = {" + ".join(force["Z"]) or "0"};
K_h = {" + ".join(force["K"]) or "0"};
M_h = {" + ".join(force["M"]) or "0"};
N_h = {" + ".join(force["N"]) or "0"};
tau_hydrodynamic = [X_h Y_h Z_h K_h M_h N_h]';

% Coriolis and centripetal forces (Fossen 2021, Theorem 3.2), restoring forces (Eq. 4.6)
tau_coriolis = -coriolis(MRB, nu) * nu - coriolis(MA - MA_fin, nu) * nu;
tau_hydrostatic = -restoring(W, B, theta, phi, r_bg, r_bb);

J = eulerang_zyx(phi, theta, psi);
xdot = [ M \\ (tau_hydrodynamic + tau_fins + tau_prop + tau_coriolis + tau_hydrostatic)
         J * nu ];

if nargout > 3
    names = who;
    for i = 1:numel(names)
        P.(names{{i}}) = eval(names{{i}});
    end
end

end

function S = skew3(a)
% The cross-product matrix: skew3(a) * b = cross(a, b) (MSS's Smtrx)
S = [ 0 -a(3) a(2); a(3) 0 -a(1); -a(2) a(1) 0 ];
end

function C = coriolis(M, nu)
% C(nu) of a symmetric inertia matrix (Fossen 2021, Theorem 3.2; MSS's m2c)
M = 0.5 * (M + M');
a = M(1:3, :) * nu;
b = M(4:6, :) * nu;
C = [ zeros(3)   -skew3(a)
      -skew3(a)  -skew3(b) ];
end

function g = restoring(W, B, theta, phi, r_bg, r_bb)
% Restoring forces and moments (Fossen 2021, Eq. 4.6; MSS's gvect)
sth = sin(theta); cth = cos(theta); sphi = sin(phi); cphi = cos(phi);
g = [ (W - B) * sth
      -(W - B) * cth * sphi
      -(W - B) * cth * cphi
      -(r_bg(2) * W - r_bb(2) * B) * cth * cphi + (r_bg(3) * W - r_bb(3) * B) * cth * sphi
      (r_bg(3) * W - r_bb(3) * B) * sth + (r_bg(1) * W - r_bb(1) * B) * cth * cphi
      -(r_bg(1) * W - r_bb(1) * B) * cth * sphi - (r_bg(2) * W - r_bb(2) * B) * sth ];
end

function J = eulerang_zyx(phi, theta, psi)
% Euler-angle kinematics (Fossen 2021, Eq. 2.18 and 2.29; MSS's eulerang)
cphi = cos(phi); sphi = sin(phi); cth = cos(theta); sth = sin(theta); cpsi = cos(psi); spsi = sin(psi);
R = [ cpsi*cth  -spsi*cphi+cpsi*sth*sphi  spsi*sphi+cpsi*cphi*sth
      spsi*cth  cpsi*cphi+sphi*sth*spsi   -cpsi*sphi+sth*spsi*cphi
      -sth      cth*sphi                  cth*cphi ];
Tr = [ 1  sphi*sth/cth  cphi*sth/cth
       0  cphi          -sphi
       0  sphi/cth      cphi/cth ];
J = [ R zeros(3); zeros(3) Tr ];
end
"""
    return text
