"""``auvsim uncertainty DESIGN SCENARIO``: the result's public keys, the text report, its errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from auvsim_cli.main import main
from auvsim_core import library

CONTRACT = {"median", "p05", "p95", "mc_error", "undefined"}


def short_turn(tmp_path: Path) -> str:
    scenario = library.load("scenarios", "turning") | {"duration_s": 30.0}
    scenario["maneuver"]["start_s"] = 1.0
    path = tmp_path / "turn.json"
    path.write_text(json.dumps(scenario))
    return str(path)


def test_json_result_holds_the_public_contract(tmp_path: Path) -> None:
    out = tmp_path / "u.json"
    args = ["uncertainty", "fig5-myring", short_turn(tmp_path), "--samples", "8", "--seed", "2"]
    assert main([*args, "--format", "json", "--workers", "1", "--indices", "none", "-o", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert doc["samples"] == 8 and doc["seed"] == 2
    assert set(doc["metrics"]["tactical_diameter_L"]) == CONTRACT
    row = doc["metrics"]["tactical_diameter_L"]
    assert row["p05"] <= row["median"] <= row["p95"]
    assert set(doc["stable_share"]) == {"horizontal", "vertical"}
    assert all(0.0 <= v <= 1.0 for v in doc["stable_share"].values())
    assert {"name", "family", "distribution", "spread", "source"} <= set(doc["uncertainty_model"][0])
    assert doc["units"]["horizontal_slowest_root_re_per_s"] == "1/s"


def test_text_report_and_a_bad_sample_count(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    scenario = short_turn(tmp_path)
    assert (
        main(
            ["uncertainty", "fig5-myring", scenario, "--samples", "8", "--workers", "1", "--indices", "none"]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert text.startswith("uncertainty of fig5-myring: 8 samples (seed 0)\n")
    assert "tactical_diameter_L [L (hull lengths)]: " in text and "undefined " in text
    assert main(["uncertainty", "fig5-myring", scenario, "--samples", "3"]) == 2
    assert "samples = 3: must be an integer in [8, 100000]" in capsys.readouterr().err
