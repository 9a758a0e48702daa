"""JSON, text and CSV tables of a :class:`Derivatives` (the JSON is ``Derivatives.to_dict()``)."""

from __future__ import annotations

import csv
import io
import json
import math

from auvsim_core.hydro.derivatives import Derivatives
from auvsim_core.hydro.nondimensional import scaling_text
from auvsim_core.mass import UNITS as MASS_UNITS
from auvsim_core.propulsion.propeller import COEFFICIENT_UNITS, TRIM_UNITS

PART_COLUMNS = ("body", "rudders", "stern_planes")

CSV_COLUMNS = (
    "name",
    "value",
    "unit",
    "user_given",
    "body",
    "rudders",
    "stern_planes",
    "coupling",
    "fin_incidence",
    "nondimensional",
    "nondimensional_scaling",
)
"""Columns of :func:`derivatives_to_csv`; the parts are in the unit of ``unit``."""


def derivatives_to_json(d: Derivatives) -> str:
    """``d.to_dict()`` as indented JSON; a NaN anywhere is a bug and raises ValueError.

    Parameters
    ----------
    d : Derivatives
        The derivative set.

    Returns
    -------
    str
        The JSON, ending in a newline.
    """
    return json.dumps(d.to_dict(), indent=2, allow_nan=False) + "\n"


def derivatives_to_csv(d: Derivatives) -> str:
    """One row per derivative: value, unit, user-given (1/0), parts, C_A and fin-incidence parts, prime.

    Parameters
    ----------
    d : Derivatives
        The derivative set.

    Returns
    -------
    str
        The CSV, header :data:`CSV_COLUMNS`, values as ``repr`` (round-trip exact).
    """
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    prime = d.nondimensional
    for name, value in d.values.items():
        writer.writerow(
            [
                name,
                repr(value),
                d.units[name],
                int(name in d.user_given),
                *(repr(d.components[c][name]) for c in PART_COLUMNS),
                repr(d.coupling.get(name, 0.0)),
                repr(d.fin_incidence.get(name, 0.0)),
                repr(prime[name]),
                scaling_text(name),
            ]
        )
    return buf.getvalue()


def _switches(d: Derivatives) -> str:
    """The ``hydro`` switches in force, one line."""
    return ", ".join(f"{key} {value}" for key, value in d.assumptions.get("hydro", {}).items())


def derivatives_to_text(d: Derivatives) -> str:
    """A readable report: the derivative table with units and user-given marks, M_A, mass and trim.

    Parameters
    ----------
    d : Derivatives
        The derivative set.

    Returns
    -------
    str
        The report, ending in a newline.
    """
    prime = d.nondimensional
    out = [
        f"# hydrodynamic derivatives of {d.design_name!r} (method {d.method}, U = {d.speed_m_s:g} m/s)",
        f"# sign convention: {_sign_summary()}",
        f"# hydro switches: {_switches(d)}",
        "# given: * = user-given (derivatives_override); parts computed per source, in the unit of the value",
        "# prime: non-dimensional value, scaled by the 'scale' column (L = hull length, U = speed)",
        f"# {'name':<7} {'value':>13}  {'unit':<15} given {'body':>12} {'rudders':>12} {'stern_planes':>12}"
        f" {'prime':>12}  scale",
    ]
    for name, value in d.values.items():
        parts = " ".join(f"{d.components[c][name]:>12.5g}" for c in PART_COLUMNS)
        mark = "*" if name in d.user_given else ""
        row = f"{name:<9} {value:>13.6g}  {d.units[name]:<15} {mark:^5} {parts} {prime[name]:>12.5g}"
        out.append(f"{row}  {scaling_text(name)}")
    out.append("")
    out.append("# added-mass matrix M_A (6x6) [kg, kg m, kg m^2], rows/columns u v w p q r")
    out.extend("  " + " ".join(f"{x:>12.5g}" for x in row) for row in d.added_mass_matrix)
    out.append("")
    out.append("# mass properties")
    mp = d.mass_properties.to_dict()
    for key, unit in MASS_UNITS.items():
        out.append(f"{key:<24} {mp[key]:>13.6g}  {unit}")
    out.append(f"{'mass_given':<24} {mp['mass_given']!s:>13}")
    out.append(f"{'inertia_given':<24} {mp['inertia_given']!s:>13}")
    out.append("")
    out.append(f"# propeller trim (self-propulsion at {d.speed_m_s:g} m/s)")
    for key, unit in TRIM_UNITS.items():
        out.append(f"{key:<24} {d.trim[key]:>13.6g}  {unit}")
    for key, unit in COEFFICIENT_UNITS.items():
        kind = "net thrust" if key.startswith("T") else "roll moment"
        out.append(f"{key:<24} {d.propeller.to_dict()[key]:>13.6g}  {unit}  ({kind} coefficient)")
    out.append("")
    out.append("# fins")
    for fin in d.fins.values():
        out.append(
            f"{fin.name:<12} x = {fin.x_m:.4g} m, S = {fin.area_m2:.4g} m^2 x {fin.n_fins}, "
            f"C_Lalpha = {fin.lift_slope_per_rad:.4g} /rad, cubic = {fin.cubic_per_rad3:g} /rad^3, "
            f"stall = {math.degrees(fin.stall_angle_rad):.3g} deg ({fin.section}), "
            f"interference x {fin.incidence_factor:.4g} (incidence), "
            f"x {fin.deflection_factor:.4g} (deflection), "
            f"roll arm {fin.roll_arm_m:.4g} m"
        )
    return "\n".join(out) + "\n"


def _sign_summary() -> str:
    return (
        "SNAME, SI, body axes at the CB (x fwd, y stbd, z down); rudder + turns to starboard "
        "(Yuudr < 0, Nuudr > 0); stern planes + dive (Zuuds < 0, Muuds < 0)"
    )
