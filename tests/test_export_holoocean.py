"""The HoloOcean export: the parameters its Fossen torpedo reads, and what its equations make of them.

Transcribed from byu-holoocean's ``holoocean/fossen_dynamics/torpedo.py``: ``configure_torpedo_from_scenario``
(the agent found by ``agent_name``, its ``dynamics`` and ``actuator`` dictionaries updating the
defaults), the keys ``set_torpedo_parameters`` and ``set_torpedo_actuator_parameters`` read, and
``calculate_vehicle_parameters`` (a spheroid's M_RB and Lamb's added mass, moved to the CO by
H(r_bg); CD_0 = Cd πb²/S; D_66 = M_66/T_yaw, D_55 = 2 ζ_pitch ω_pitch M_55, ω = √(W z_g/M_ii)); the
thrust is the Python Vehicle Simulator's ``remus100.py`` propeller (HoloOcean's torpedo is its port):
X = ρD⁴(KT_0 |n| n + (KT_max − KT_0)/Ja_max · V_a/D · |n|), V_a = (1 − w) u, n in rev/s.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from auvsim_core.api import library, load_design
from auvsim_core.dynamics.rhs import propeller_thrust
from auvsim_core.errors import DesignError
from auvsim_core.export.simulators import holoocean
from auvsim_core.export.simulators.catalog import export
from auvsim_core.export.simulators.vehicle import ExportVehicle, export_vehicle

DYNAMICS_READ = {"rho", "mass", "r_bg", "r_bb", "diam", "length", "T_surge", "T_sway", "zeta_roll",
                 "zeta_pitch", "T_yaw", "K_nomoto", "e", "Cd", "area_fraction", "r44"}  # fmt: skip
"""``set_torpedo_parameters``'s ``dynamics_parameters.get`` keys."""
ACTUATOR_READ = {"fin_count", "fin_offset_deg", "fin_area", "T_delta", "CL_delta", "fin_center",
                 "deltaMax_fin_deg", "T_n", "nMax", "D_prop", "t_prop", "KT_0", "KQ_0", "KT_max", "KQ_max",
                 "w", "Ja_max"}  # fmt: skip
"""``set_torpedo_actuator_parameters``'s ``actuator_parameters.get`` keys (``x_fin`` and
``fin_speed_max`` are in the defaults but not read)."""


def torpedo_mass(d: dict) -> np.ndarray:
    """calculate_vehicle_parameters: the diagonal of M = H(r_bg)ᵀ M_RB,CG H(r_bg) + M_A."""
    m, a, b = d["mass"], d["length"] / 2, d["diam"] / 2
    ix, iy = 2 / 5 * m * b**2, 1 / 5 * m * (a**2 + b**2)
    e = math.sqrt(1 - (b / a) ** 2)
    alpha_0 = (2 * (1 - e**2) / e**3) * (0.5 * math.log((1 + e) / (1 - e)) - e)
    beta_0 = 1 / e**2 - (1 - e**2) / (2 * e**3) * math.log((1 + e) / (1 - e))
    k1, k2 = alpha_0 / (2 - alpha_0), beta_0 / (2 - beta_0)
    k_prime = e**4 * (beta_0 - alpha_0) / ((2 - e**2) * (2 * e**2 - (2 - e**2) * (beta_0 - alpha_0)))
    x, y, z = d["r_bg"]
    rb = np.array([m, m, m, ix + m * (y**2 + z**2), iy + m * (x**2 + z**2), iy + m * (x**2 + y**2)])
    return rb + np.array([m * k1, m * k2, m * k2, d["r44"] * ix, k_prime * iy, k_prime * iy])


@pytest.fixture(scope="module")
def fig5() -> tuple[ExportVehicle, dict]:
    design = load_design(library.load("designs", "fig5-myring"))
    vehicle = export_vehicle(design, 1.0, holoocean.REDUCTIONS)
    return vehicle, json.loads(holoocean.write_json(vehicle))


def test_the_agent_is_what_holooceans_torpedo_reads(fig5: tuple) -> None:
    _, doc = fig5
    assert any("export for holoocean" in line for line in doc["auvsim_export"])
    (agent,) = doc["agents"]
    assert agent["agent_name"] == "fig5-myring" and agent["agent_type"] == "TorpedoAUV"
    assert set(agent["dynamics"]) <= DYNAMICS_READ, set(agent["dynamics"]) - DYNAMICS_READ
    assert set(agent["actuator"]) <= ACTUATOR_READ, set(agent["actuator"]) - ACTUATOR_READ
    assert all(
        isinstance(v, float | int | list) for v in [*agent["dynamics"].values(), *agent["actuator"].values()]
    )


def test_holooceans_equations_fed_from_the_file_are_the_kept_models_at_the_export_speed(fig5: tuple) -> None:
    vehicle, doc = fig5
    d, a = doc["agents"][0]["dynamics"], doc["agents"][0]["actuator"]
    k, u0 = vehicle.kept, vehicle.speed_m_s
    c = k.coefficient
    b = d["diam"] / 2
    area = d["area_fraction"] * d["length"] * d["diam"]
    cd_0 = d["Cd"] * math.pi * b**2 / area
    assert 0.5 * d["rho"] * u0**2 * area * cd_0 == pytest.approx(
        -c("Xuu") * u0**2, rel=1e-12
    )  # drag at alpha 0
    m = torpedo_mass(d)
    assert m[5] / d["T_yaw"] == pytest.approx(-c("Nur") * u0, rel=1e-12)  # D_66
    w_pitch = math.sqrt(d["mass"] * 9.81 * (d["r_bg"][2] - d["r_bb"][2]) / m[4])
    assert m[4] * 2 * d["zeta_pitch"] * w_pitch == pytest.approx(-c("Muq") * u0, rel=1e-12)  # D_55
    assert d["r44"] * 2 / 5 * d["mass"] * b**2 == pytest.approx(k.added_mass[3, 3], rel=1e-12)
    assert 0.5 * d["rho"] * a["fin_area"] * a["CL_delta"] == pytest.approx(abs(c("Yuudr")) / 2, rel=1e-12)
    assert a["fin_count"] == 4 and a["fin_center"] == pytest.approx(k.rudder_roll_arm_m)
    n = vehicle.trim_rps
    va = (1 - a["w"]) * u0
    thrust = (
        d["rho"]
        * a["D_prop"] ** 4
        * (a["KT_0"] * abs(n) * n + (a["KT_max"] - a["KT_0"]) / a["Ja_max"] * va / a["D_prop"] * abs(n))
    )
    assert thrust == pytest.approx(propeller_thrust(k, n, u0), rel=1e-9)  # the secant at the trim


def test_a_design_holoocean_cannot_express_is_named() -> None:
    doc = library.load("designs", "fig5-myring")
    level = load_design({**doc, "mass": {**doc["mass"], "zg_m": 0.0}})
    with pytest.raises(DesignError, match="zg_m"):
        export(level, "holoocean")
    undamped = load_design({**doc, "derivatives_override": {"Nur": 0.0}})  # the hull's Nur then > 0
    with pytest.raises(DesignError, match="Nur < 0"):
        export(undamped, "holoocean")
