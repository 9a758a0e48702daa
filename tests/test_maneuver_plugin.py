"""A maneuver added in one file (tests/toy_maneuver.py, a rudder pulse) is seen everywhere a shipped
one is: the CLI, the API's catalog and jobs, a sweep's metric check and points, and the GUI's form
(in Chromium), with no other file touched."""

from __future__ import annotations

import importlib
import json
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from api_support import FINAL, Server, assert_problem, running, wait_final, wait_for
from browser_support import Page, chromium

from auvsim_cli.main import main
from auvsim_core.maneuvers.catalog import MANEUVERS

HERE = Path(__file__).resolve().parent
PULSE = {"design": "fig5-myring", "maneuver": {"type": "pulse", "rudder_deg": 10.0}, "duration_s": 8.0}


@pytest.fixture(name="pulse")
def registered_pulse() -> Iterator[type]:
    """The toy registered in this process, as AUVSIM_PLUGINS does in the server's; removed after."""
    module = importlib.import_module("toy_maneuver")
    yield module.Pulse
    MANEUVERS.pop("pulse", None)
    sys.modules.pop("toy_maneuver", None)


@pytest.fixture(scope="module", name="server")
def plugin_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    with running(
        tmp_path_factory.mktemp("plugin"), AUVSIM_PLUGINS="toy_maneuver", PYTHONPATH=str(HERE)
    ) as srv:
        yield srv


def test_the_cli_runs_the_toy_and_prints_its_metric(
    pulse: type, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    doc = tmp_path / "pulse.json"
    doc.write_text(json.dumps(PULSE))
    assert main(["simulate", str(doc), "--out", str(tmp_path / "t.txt"), "--metrics", "-"]) == 0
    metrics = json.loads(capsys.readouterr().out)
    # a 10 deg pulse of 3 s to starboard turns the heading the same way (rudder > 0: psi grows)
    assert metrics["maneuver"] == "pulse" and metrics["heading_change_deg"] > 1.0


def test_the_api_serves_runs_and_sweeps_the_toy(server: Server) -> None:
    client = server.client()
    entry = next(m for m in client.get("/catalog/maneuvers").json() if m["type"] == "pulse")
    assert [(s["name"], s["unit"], s["default"]) for s in entry["settings"]] == [
        ("rudder_deg", "deg", 10.0),
        ("start_s", "s", 2.0),
        ("pulse_s", "s", 3.0),
    ]
    assert entry["metrics"][-3:] == ["heading_change_deg", "stop_reason", "stop_time_s"]
    job = client.post("/jobs", json={"scenario": PULSE})
    assert job.status_code == 202, job.text
    assert wait_final(client, job.json()["id"])["status"] == "succeeded"
    single = client.get(f"/jobs/{job.json()['id']}/metrics").json()["heading_change_deg"]
    # a metric the toy does not have is refused before any run, naming the one it has
    refused = client.post(
        "/sensitivities",
        json={"scenario": PULSE, "parameters": ["maneuver.rudder_deg"], "metrics": ["advance_m"]},
    )
    assert "heading_change_deg" in assert_problem(refused, 422, "metrics[0]")["detail"]
    axes = [{"path": "maneuver.rudder_deg", "values": [-10.0, 10.0]}]
    sweep = client.post("/sweeps", json={"scenario": PULSE, "mode": "list", "axes": axes})
    assert sweep.status_code == 202, sweep.text
    link = sweep.json()["links"]["self"]
    done = wait_for(lambda: (s := client.get(link).json())["status"] in FINAL and s, 60.0, "the sweep")
    assert (done["status"], done["n_done"]) == ("succeeded", 2)
    rows = client.get(f"{link}/results?format=json").json()["rows"]
    # the +10 deg point is the job's run; the pulse mirrored turns the heading back as much
    assert rows[1]["heading_change_deg"] == pytest.approx(single, rel=1e-12)
    assert rows[0]["heading_change_deg"] == pytest.approx(-single, rel=1e-6)


def test_the_guis_form_builds_the_toys_inputs_from_the_catalog(server: Server) -> None:
    with chromium() as browser:
        gui = Page(browser, server.url)
        try:
            gui.field("scenario:maneuver.type").select_option("pulse")
            labels: dict[str, Any] = gui.page.evaluate(
                """() => Object.fromEntries([...document.querySelectorAll('[data-maneuver="pulse"] input')]
                    .map((i) => [i.dataset.path,
                                 [document.querySelector(`label[for="${i.id}"]`).textContent, i.value]]))"""
            )
            assert labels == {
                "scenario:maneuver.pulse.rudder_deg": ["Pulse rudder [deg]", "10"],
                "scenario:maneuver.pulse.start_s": ["Pulse start [s]", "2"],
                "scenario:maneuver.pulse.pulse_s": ["Pulse length [s]", "3"],
            }
            assert gui.field("scenario:duration_s").input_value() == "12"  # the toy's DURATION_S
            assert not gui.console_errors and not gui.page_errors
        finally:
            gui.close()
