"""``auvsim sweep|sensitivity|compare|optimize`` and ``auvsim studies`` on the shipped studies."""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import pytest

from auvsim_cli.main import main
from auvsim_core import api


def test_sweep_writes_the_csv_and_prints_the_summary(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "results.csv"
    assert main(["sweep", "fin-rudder-sweep", "--out", str(out)]) == 0
    captured = capsys.readouterr()
    assert captured.out == ""
    assert re.fullmatch(
        r"fin-rudder-sweep: 9 points, 0 failed, [0-9.e+-]+ s, [0-9.e+-]+ points/s, 1 worker\n", captured.err
    )
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 9
    assert list(rows[0])[:3] == ["index", "design.fins.rudder.area_m2", "maneuver.rudder_deg"]
    # 0.0084 m², 10 deg: the model's figure (19.976895 with the spheroid's Xudot, model version 2)
    assert float(rows[4]["tactical_diameter_m"]) == pytest.approx(20.149688, rel=1e-6)


def test_sweep_to_stdout_keeps_the_metrics_asked_and_json_has_the_points(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["sweep", "fin-rudder-sweep", "--metrics", "tactical_diameter_m,fin_area_m2", "-q"]) == 0
    captured = capsys.readouterr()
    assert captured.err == ""
    lines = captured.out.splitlines()
    assert (
        lines[0]
        == "index,design.fins.rudder.area_m2,maneuver.rudder_deg,tactical_diameter_m,fin_area_m2,status,error"
    )
    assert len(lines) == 10
    out = tmp_path / "results.json"
    assert main(["sweep", "fin-rudder-sweep", "--out", str(out), "-q"]) == 0
    doc = json.loads(out.read_text())
    assert doc["n_points"] == 9 and doc["points"][0]["units"]["tactical_diameter_m"] == "m"


def test_studies_list_and_show(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["studies", "list"]) == 0
    listed = [line.split()[:2] for line in capsys.readouterr().out.splitlines()]
    assert [name for name, _ in listed] == api.study_names()
    assert dict(listed)["rudder-optimization"] == "optimization"
    assert main(["studies", "show", "fin-rudder-sweep"]) == 0
    assert json.loads(capsys.readouterr().out)["kind"] == "sweep"


def test_sensitivity_prints_the_tornado_table(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["sensitivity", "turning-sensitivity", "--top", "2", "-q"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("# one at a time, each parameter x (1 - 5 %) and x (1 + 5 %)")
    assert "tactical_diameter_m [m], base 13.8923" in out  # 13.7785 with the spheroid's Xudot (model 2)
    assert "(5 smaller not shown)" in out


def test_compare_prints_the_designs_side_by_side(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "table.csv"
    assert (
        main(["compare", "demo-comparison", "--metrics", "tactical_diameter_m", "--out", str(out), "-q"]) == 0
    )
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split() == ["metric", "[unit]", "fig5-myring", "remus100", "drdc-auv"]
    assert lines[1].split()[:2] == ["tactical_diameter_m", "[m]"] and len(lines) == 2
    assert out.read_text().splitlines()[0] == "metric,unit,fig5-myring,remus100,drdc-auv"


def test_optimize_writes_the_best_design(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    best, results = tmp_path / "best.json", tmp_path / "results.json"
    assert main(["optimize", "rudder-optimization", "--out", str(best), "--results", str(results), "-q"]) == 0
    printed = capsys.readouterr().out
    assert printed.startswith(
        "minimise tactical_diameter_m [m] over 2 variables: 40 evaluations, 4 generations"
    )
    design = api.load_design(json.loads(best.read_text()))
    assert design.name == "fig5-myring-optimized"
    doc = json.loads(results.read_text())
    assert doc["optimization"]["feasible"] is True and len(doc["optimization"]["history"]) == 40


def test_errors_exit_with_code_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["sensitivity", "fin-rudder-sweep"]) == 2
    assert (
        "kind = 'sweep': must be sensitivity (the document is read as a sensitivity study)"
        in capsys.readouterr().err
    )
    assert main(["sweep", "no-such-study"]) == 2
    assert "no such file, nor a shipped study" in capsys.readouterr().err
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"scenario": "turning", "axes": [{"path": "maneuver.rudder", "values": [1]}]}))
    assert main(["sweep", str(bad)]) == 2
    assert "axes[0].path = 'maneuver.rudder': must be a numeric field" in capsys.readouterr().err
    assert main(["sweep", "fin-rudder-sweep", "--out", str(tmp_path / "x.txt"), "-q"]) == 2
    assert "must end in .csv or .json" in capsys.readouterr().err
