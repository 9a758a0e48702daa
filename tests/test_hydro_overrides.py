"""User-given derivatives (paper: "User imports them") replace computed ones downstream and are flagged."""

from __future__ import annotations

from typing import Any

import pytest

from auvsim_core import library
from auvsim_core.design import parse_design
from auvsim_core.errors import DesignError
from auvsim_core.export.derivatives import derivatives_to_csv, derivatives_to_text
from auvsim_core.hydro.derivatives import Derivatives, estimate_derivatives


def _estimate(override: dict[str, float], name: str = "fig5-myring", **extra: Any) -> Derivatives:
    doc: dict[str, Any] = library.load("designs", name) | extra
    doc["derivatives_override"] = override
    return estimate_derivatives(parse_design(doc))


def test_override_replaces_the_value_and_is_flagged() -> None:
    base = _estimate({})
    d = _estimate({"Yvv": -1310.0, "Nuv": -12.5})
    assert d.values["Yvv"] == -1310.0 and d.values["Nuv"] == -12.5
    assert d.user_given == frozenset({"Yvv", "Nuv"})
    assert base.user_given == frozenset()
    # Eq. 25 linear damping (the paper preset's) is downstream of Yvv (seed): Yv = 0.1 · Yvv · 1 m/s
    paper = _estimate({"Yvv": -1310.0}, hydro={"linear_damping": "eq25"})
    assert paper.values["Yv"] == pytest.approx(-131.0)
    # components stay the computed parts
    assert d.components == base.components
    # every output marks them
    doc = d.to_dict()
    assert doc["user_given"] == ["Nuv", "Yvv"] and doc["derivatives"]["Yvv"] == -1310.0
    rows = {line.split(",")[0]: line.split(",") for line in derivatives_to_csv(d).splitlines()}
    assert rows["Yvv"][3] == "1" and rows["Zww"][3] == "0"
    text_rows = {line.split()[0]: line for line in derivatives_to_text(d).splitlines() if line[:1].isalpha()}
    assert " * " in text_rows["Yvv"] and " * " not in text_rows["Zww"]


def test_added_mass_override_reaches_m_a_and_the_cross_terms() -> None:
    base = _estimate({})
    d = _estimate({"Yvdot": -50.0, "Xudot": -3.0})
    assert d.added_mass_matrix[1, 1] == 50.0 and d.added_mass_matrix[0, 0] == 3.0
    assert d.coupling["Xvr"] == 50.0 and d.values["Xvr"] == 50.0  # Xvr = −Yvdot
    assert d.coupling["Nuv"] == pytest.approx(-50.0 + 3.0)  # Munk: Yvdot − Xudot
    # the Munk part of the total Nuv moved by exactly the change of the coupling
    shift = d.coupling["Nuv"] - base.coupling["Nuv"]
    assert d.values["Nuv"] - base.values["Nuv"] == pytest.approx(shift)
    assert d.values["Yur"] - base.values["Yur"] == pytest.approx(-3.0 - base.values["Xudot"])


def test_control_override_reaches_the_fin_incidence() -> None:
    d = _estimate({"Yuudr": -40.0})
    kappa = d.fins["rudder"].incidence_ratio  # (K_W(B) + K_B(W)) / (k_W(B) + k_B(W)), NACA 1307
    assert d.fin_incidence["Yuv"] == pytest.approx(-40.0 * kappa, rel=1e-12)
    assert d.fin_incidence["Yur"] == pytest.approx(-40.0 * kappa * d.fins["rudder"].x_m, rel=1e-12)


def test_reciprocal_added_mass_is_mirrored() -> None:
    d = _estimate({"Yrdot": 2.5})
    assert d.values["Nvdot"] == 2.5 and d.user_given == frozenset({"Yrdot", "Nvdot"})
    assert d.added_mass_matrix[1, 5] == d.added_mass_matrix[5, 1] == -2.5
    with pytest.raises(DesignError, match=r"derivatives_override\.Mwdot"):
        _estimate({"Zqdot": 1.0, "Mwdot": 2.0})


def test_an_override_that_breaks_positive_definiteness_is_refused() -> None:
    with pytest.raises(DesignError, match="positive semi-definite"):
        _estimate({"Xudot": 5.0})  # negative added mass in surge


def test_unknown_override_names_the_field() -> None:
    doc = library.load("designs", "fig5-myring")
    doc["derivatives_override"] = {"yvv": -1.0}
    with pytest.raises(DesignError, match=r"derivatives_override\.yvv.*did you mean Yvv"):
        parse_design(doc)
