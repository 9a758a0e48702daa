"""Stability of the straight run: the linear models against the simulator's own RHS, the indices, verdicts.

The independent check linearises the numpy reference RHS (``dynamics/rhs.py``, built from
``VehicleModel``: residual coefficients + C_A from M_A + fin lift from effective angles) by central
differences about the straight level run, and compares the sway–yaw and heave–pitch blocks and
their roots with ``auvsim_core.stability`` (which reads only ``Derivatives.values`` and the mass
properties).
"""

from __future__ import annotations

import dataclasses
import doctest
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from api_support import cli
from conftest import design_doc, load_design

import auvsim_core.stability
from auvsim_core import api, library
from auvsim_core.design import parse_design
from auvsim_core.dynamics.current import Current
from auvsim_core.dynamics.model import VehicleModel
from auvsim_core.dynamics.rhs import reference_rhs
from auvsim_core.errors import DesignError
from auvsim_core.hydro.derivatives import estimate_derivatives
from auvsim_core.sname import NAMES
from auvsim_core.stability import Stability, stability

STEP = 1e-7  # central-difference step [m/s, rad/s, rad]; the v|v| terms add an error Yvv·STEP ≈ 2e-5 kg/s


def force_jacobian(design_name: str, speed_m_s: float) -> tuple[np.ndarray, np.ndarray]:
    """(∂(Mν̇)/∂y (6×12), M) of the reference RHS about u = U, all else 0, at 5 m depth, trimmed."""
    design = load_design(design_name)
    model = VehicleModel.from_derivatives(estimate_derivatives(design), design)
    n_rps, table, mass = model.trim_rps(speed_m_s), Current().table(), model.mass_matrix()
    y0 = np.zeros(12)
    y0[0], y0[8] = speed_m_s, 5.0

    def force(y: np.ndarray) -> np.ndarray:
        return np.asarray(mass @ reference_rhs(model, y, 0.0, 0.0, n_rps, table)[0][:6])

    jac = np.zeros((6, 12))
    for k in range(12):
        e = np.zeros(12)
        e[k] = STEP
        jac[:, k] = (force(y0 + e) - force(y0 - e)) / (2 * STEP)
    return jac, mass


def reduced_planes(jac: np.ndarray, mass: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """(M, A) of sway–yaw (v, r), heave–pitch (w, q, θ) and (v, p, r, φ), cut from the 6-DOF linearisation."""
    h = [1, 5]
    a_v = np.zeros((3, 3))
    a_v[:2, :2] = jac[np.ix_([2, 4], [2, 4])]
    a_v[:2, 2] = jac[[2, 4], 10]  # θ is state 10
    a_v[2, 1] = 1.0  # θ̇ = q at φ = θ = 0
    m_v = np.eye(3)
    m_v[:2, :2] = mass[np.ix_([2, 4], [2, 4])]
    lat = [1, 3, 5]  # v, p, r; φ is state 9
    a_l = np.zeros((4, 4))
    a_l[:3, :3] = jac[np.ix_(lat, lat)]
    a_l[:3, 3] = jac[lat, 9]
    a_l[3, 1] = 1.0  # φ̇ = p at θ = 0
    m_l = np.eye(4)
    m_l[:3, :3] = mass[np.ix_(lat, lat)]
    return {
        "horizontal": (mass[np.ix_(h, h)], jac[np.ix_(h, h)]),
        "vertical": (m_v, a_v),
        "with_roll": (m_l, a_l),
    }


@pytest.mark.parametrize("speed_m_s", [1.0, 2.0])
def test_linear_models_match_the_reference_rhs(demo_name: str, speed_m_s: float) -> None:
    design = load_design(demo_name)
    result = stability(estimate_derivatives(design), design, speed_m_s)
    planes = reduced_planes(*force_jacobian(demo_name, speed_m_s))
    for name, plane in (("horizontal", result.horizontal), ("vertical", result.vertical)):
        m_fd, a_fd = planes[name]
        np.testing.assert_allclose(plane.mass_matrix, m_fd, rtol=1e-12, atol=1e-12)
        scale = np.abs(a_fd).max()
        np.testing.assert_allclose(plane.system_matrix, a_fd, rtol=0, atol=1e-6 * scale)
        roots_fd = np.sort_complex(np.linalg.eigvals(np.linalg.solve(m_fd, a_fd)))
        np.testing.assert_allclose(plane.eigenvalues, roots_fd, rtol=1e-3)
    m_fd, a_fd = planes["with_roll"]
    with_roll = result.horizontal.to_dict()["with_roll"]
    np.testing.assert_allclose(with_roll["mass_matrix"], m_fd, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(with_roll["system_matrix"], a_fd, rtol=0, atol=1e-6 * np.abs(a_fd).max())
    roots = [complex(z["re"], z["im"]) for z in with_roll["eigenvalues"]]
    roots_fd = np.sort_complex(np.linalg.eigvals(np.linalg.solve(m_fd, a_fd)))
    np.testing.assert_allclose(roots, roots_fd, rtol=1e-3)


def test_rigid_body_coriolis_terms_are_in_the_system_matrix() -> None:
    # A_h = [[Y_v, Y_r − mU], [N_v, N_r − m x_g U]] (Fossen 2011 §7.5): change m alone and A moves by −U δm
    design = load_design("fig5-myring")
    d = estimate_derivatives(design)
    heavier = dataclasses.replace(d, mass_properties=dataclasses.replace(d.mass_properties, mass_kg=40.0))
    u = 1.5
    a, b = stability(d, design, u), stability(heavier, design, u)
    dm = 40.0 - d.mass_properties.mass_kg
    assert b.horizontal.system_matrix[0, 1] - a.horizontal.system_matrix[0, 1] == pytest.approx(-u * dm)
    assert b.vertical.system_matrix[0, 1] - a.vertical.system_matrix[0, 1] == pytest.approx(u * dm)
    assert b.horizontal.mass_matrix[0, 0] - a.horizontal.mass_matrix[0, 0] == pytest.approx(dm)


def no_rudder_designs() -> dict[str, Stability]:
    """fig5 without fins (``null``), with the rudders' lift removed (override), and its bare body."""
    bare_doc = design_doc("fig5-myring")
    bare_doc["fins"] |= {"rudder": None, "stern_plane": None}
    bare_hull = parse_design(bare_doc)
    doc = design_doc("fig5-myring")
    doc["derivatives_override"] = {"Yuudr": 0.0, "Nuudr": 0.0}
    no_lift = parse_design(doc)
    base = load_design("fig5-myring")
    d = estimate_derivatives(base)
    bare = dataclasses.replace(d, values=dict(d.components["body"]))
    return {
        "no fins": stability(estimate_derivatives(bare_hull), bare_hull, 1.0),
        "rudder lift overridden to 0": stability(estimate_derivatives(no_lift), no_lift, 1.0),
        "bare body component": stability(bare, base, 1.0),
    }


@pytest.mark.parametrize("speed_m_s", [0.5, 1.0, 2.0])
def test_a_design_without_rudders_is_directionally_unstable(speed_m_s: float) -> None:
    # a bare body of revolution: the Munk moment turns it broadside, whatever its speed
    doc = design_doc("fig5-myring")
    doc["fins"] |= {"rudder": None, "stern_plane": None}
    design = parse_design(doc)
    result = stability(estimate_derivatives(design), design, speed_m_s)
    assert not result.horizontal.stable
    assert result.horizontal.index < 0.0
    assert result.horizontal.eigenvalues[-1].real > 0.0
    assert result.horizontal.verdict.startswith("directionally unstable: one real root at +")
    assert result.horizontal.static_margin_m < 0.0  # the neutral point ahead of the CG: the Munk moment
    for result in no_rudder_designs().values():
        assert not result.horizontal.stable
        assert result.horizontal.verdict.startswith("directionally unstable")


def test_rudder_lift_moves_the_neutral_point_aft() -> None:
    base = load_design("fig5-myring")
    with_rudders = stability(estimate_derivatives(base), base, 1.0).horizontal
    for result in no_rudder_designs().values():
        assert with_rudders.neutral_point_m < result.horizontal.neutral_point_m
        assert with_rudders.index > result.horizontal.index


def cases() -> list[Stability]:
    """Every demo at three speeds, the no-rudder variants and a z_g sweep: roots of both signs."""
    out = [no_rudder_designs()[k] for k in sorted(no_rudder_designs())]
    for name in ("fig5-myring", "remus100", "series58-auv", "pirajuba"):
        design = load_design(name)
        d = estimate_derivatives(design)
        for u in (0.3, 1.0, 3.0):
            out.append(stability(d, design, u))
        for zg in (0.002, 0.05, 0.2):
            heavy = dataclasses.replace(d, mass_properties=dataclasses.replace(d.mass_properties, zg_m=zg))
            out.append(stability(heavy, design, 1.0))
    return out


def test_index_signs_agree_with_the_roots() -> None:
    # 2×2: det(λM − A) = a2 λ² + a1 λ + a0 with a2 = det M > 0 and a0 = C_h. Both roots in the left
    # half plane ⇔ a1 > 0 and a0 > 0 (Routh–Hurwitz); a0 < 0 ⇔ a real root of each sign. So with the
    # damping term a1 > 0 (every case here), C_h > 0 ⇔ stable. Cubic: a3, a2, a1, a0 > 0, a2 a1 > a3 a0.
    seen = {True: 0, False: 0}
    for result in cases():
        h, v = result.horizontal, result.vertical
        assert h.hurwitz["a2"] > 0 and h.hurwitz["a1"] > 0
        assert h.hurwitz["a0"] == pytest.approx(h.index, rel=1e-9)
        assert h.stable == (h.index > 0)
        assert (h.index < 0) == (h.eigenvalues.real > 0).any()
        assert np.prod(h.eigenvalues).real == pytest.approx(h.index / h.hurwitz["a2"], rel=1e-9)
        assert v.stable == all(x > 0 for x in v.hurwitz.values())
        assert v.hurwitz["a1"] == pytest.approx(v.to_dict()["index_with_restoring"], rel=1e-12)
        seen[h.stable] += 1
        seen[v.stable] += 1
    assert seen[True] > 3 and seen[False] > 3  # both signs were exercised


def test_a_vertical_plane_without_restoring_has_a_root_at_zero() -> None:
    design = load_design("fig5-myring")
    d = estimate_derivatives(design)
    level = dataclasses.replace(d, mass_properties=dataclasses.replace(d.mass_properties, zg_m=0.0))
    vertical = stability(level, design, 1.0).vertical
    assert vertical.hurwitz["a0"] == 0.0
    assert not vertical.stable
    zero = vertical.eigenvalues[np.argmin(np.abs(vertical.eigenvalues))]
    assert abs(zero) <= vertical.tolerance_per_s
    assert vertical.to_dict()["zero_root_tolerance_per_s"] == pytest.approx(
        1e-9 * np.abs(vertical.eigenvalues).max()
    )


def test_neutral_point_is_the_moment_to_force_ratio() -> None:
    design = load_design("fig5-myring")
    d = estimate_derivatives(design)
    v, u = d.values, 1.3
    h = stability(d, design, u).horizontal
    x_np = v["Nuv"] * u / (v["Yv"] + v["Yuv"] * u)
    assert h.neutral_point_m == pytest.approx(x_np, rel=1e-12)
    assert h.static_margin_m == pytest.approx(d.mass_properties.xg_m - x_np, rel=1e-12)
    out = h.to_dict()
    assert out["static_margin_fraction_of_length"] == pytest.approx(h.static_margin_m / d.geometry.length_m)


def test_json_contract_and_text_table() -> None:
    result = api.stability(load_design("remus100"), speed_m_s=1.5)
    doc = json.loads(json.dumps(result.to_dict(), allow_nan=False))
    assert doc["speed_m_s"] == 1.5
    for plane, n in (("horizontal", 2), ("vertical", 3)):
        assert len(doc[plane]["eigenvalues"]) == n
        assert set(doc[plane]["eigenvalues"][0]) == {"re", "im"}
        assert isinstance(doc[plane]["stable"], bool)
        res = [e["re"] for e in doc[plane]["eigenvalues"]]
        assert res == sorted(res)
    text = api.formatted(result, "txt")
    assert "horizontal (sway-yaw: v, r)" in text and "verdict: " in text and "C_h" in text


@pytest.mark.parametrize("bad", [0.0, -1.0, 25.0, float("nan"), float("inf")])
def test_speed_outside_the_range_is_refused(bad: float) -> None:
    with pytest.raises(DesignError, match="speed_m_s"):
        api.stability(load_design("fig5-myring"), speed_m_s=bad)


def test_docstring_examples_run() -> None:
    failed, attempted = doctest.testmod(auvsim_core.stability)
    assert attempted > 0 and failed == 0


def test_cli_json_txt_and_bad_speed(tmp_path: Path) -> None:
    def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
        return cli(tmp_path, "stability", *args)

    out = run_cli("fig5-myring", "--format", "json", "--speed-m-s", "1.0")
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    expected = api.stability(load_design("fig5-myring"), 1.0).to_dict()
    assert doc["horizontal"]["eigenvalues"] == expected["horizontal"]["eigenvalues"]
    assert doc["vertical"]["verdict"] == expected["vertical"]["verdict"]
    txt = run_cli("fig5-myring", "--format", "txt")
    assert txt.returncode == 0, txt.stderr
    assert expected["horizontal"]["verdict"] in txt.stdout
    bad = run_cli("fig5-myring", "--speed-m-s", "-2")
    assert bad.returncode == 2
    assert "speed_m_s = -2.0" in bad.stderr and "Traceback" not in bad.stderr
    missing = run_cli("no-such-design")
    assert missing.returncode == 2 and "no such file" in missing.stderr


# ---------------------------------------------------------------------------------------------
# PINNED: every demo's verdicts and roots as they come out of today's physics. The physics is
# being changed (fin lift slopes, added mass, body lift): when it changes on purpose, regenerate
# this table with `python bench/stability_table.py --pin` and explain the change in the commit.
# Columns: design, horizontal stable, horizontal roots, vertical stable, vertical roots [1/s].
PINNED = [
    # BEGIN PINNED (bench/stability_table.py --pin)
    (
        "drdc-auv",
        True,
        [complex(-2.21989, 0), complex(-0.757968, 0)],
        True,
        [complex(-1.8236, 0), complex(-0.652611, 0), complex(-0.189708, 0)],
    ),
    (
        "fig5-myring",
        True,
        [complex(-2.30962, 0), complex(-0.742083, 0)],
        True,
        [complex(-1.90994, 0), complex(-0.651268, 0), complex(-0.175574, 0)],
    ),
    (
        "offsets-demo",
        True,
        [complex(-2.34841, 0), complex(-0.807912, 0)],
        True,
        [complex(-1.93874, 0), complex(-0.7129, 0), complex(-0.197693, 0)],
    ),
    (
        "pirajuba",
        True,
        [complex(-1.88521, 0), complex(-0.684981, 0)],
        True,
        [complex(-1.75133, 0), complex(-0.689156, 0), complex(-0.129709, 0)],
    ),
    (
        "remus100",
        True,
        [complex(-2.71574, 0), complex(-0.879198, 0)],
        True,
        [complex(-2.36609, 0), complex(-0.889667, 0), complex(-0.33919, 0)],
    ),
    (
        "series58-auv",
        True,
        [complex(-2.34455, 0), complex(-0.822437, 0)],
        True,
        [complex(-1.91412, 0), complex(-0.713528, 0), complex(-0.188474, 0)],
    ),
    (
        "suboff-auv",
        True,
        [complex(-2.27729, 0), complex(-0.782238, 0)],
        True,
        [complex(-1.8845, 0), complex(-0.698691, 0), complex(-0.179812, 0)],
    ),
    # END PINNED
]


@pytest.mark.parametrize(("name", "h_stable", "h_roots", "v_stable", "v_roots"), PINNED)
def test_demo_verdicts_pinned(
    name: str, h_stable: bool, h_roots: list[complex], v_stable: bool, v_roots: list[complex]
) -> None:
    result = api.stability(load_design(name), speed_m_s=1.0)
    assert result.horizontal.stable == h_stable
    assert result.vertical.stable == v_stable
    np.testing.assert_allclose(result.horizontal.eigenvalues, h_roots, rtol=1e-3, atol=1e-5)
    np.testing.assert_allclose(result.vertical.eigenvalues, v_roots, rtol=1e-3, atol=1e-5)


def test_every_demo_is_pinned() -> None:
    assert [row[0] for row in PINNED] == library.names("designs")


def test_horizontal_roots_scale_with_speed_without_speed_independent_damping() -> None:
    # prestero has no Eq. 25 terms (Yv = Nr = 0): then A_h ∝ U and M_h is fixed, so λ ∝ U exactly
    design = parse_design(design_doc("fig5-myring") | {"method": "prestero"})
    d = estimate_derivatives(design)
    assert d.values["Yv"] == 0.0 and d.values["Nr"] == 0.0
    slow, fast = stability(d, design, 0.5), stability(d, design, 2.0)
    np.testing.assert_allclose(fast.horizontal.eigenvalues, 4.0 * slow.horizontal.eigenvalues, rtol=1e-9)
    assert fast.horizontal.stable == slow.horizontal.stable
    assert fast.horizontal.index_nondimensional == pytest.approx(slow.horizontal.index_nondimensional)


def test_overridden_derivatives_without_a_sway_force_are_refused_naming_the_override() -> None:
    # schemathesis posted every derivative overridden to 0: Y_v = 0 divided the neutral point, a 500
    doc = library.load("designs", "fig5-myring") | {"derivatives_override": dict.fromkeys(NAMES, 0.0)}
    with pytest.raises(
        DesignError, match=r"derivatives_override = 0.0: must be derivatives whose Y_v = Yv \+ Yuv U is not 0"
    ):
        api.stability(api.load_design(doc), speed_m_s=1.0)
