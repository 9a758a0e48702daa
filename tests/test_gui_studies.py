"""The Studies tab in headless Chromium against a real ``auvsim serve``: a 3 × 3 sweep built in the
page and run to its end (its lines, its map and its table against the results route, the CSV
download), a sensitivity's tornado ranked as the API ranks it, a running sweep cancelled from the
page, a comparison of two saved designs overlaid in the result view, and an optimisation's history
and best design. Every study is small: 30 s turns at dt 0.05 s (600 steps a point).

Uncertainty, on the same server and browser (its own file would start both again): RUN "with
uncertainty" on a short turn starts an uncertainty study beside the job (its sample input bounded
by the service's limit; more is refused at the input before anything runs), and when it ends the
Results tab shows each metric's interval as the API gives it, the fan's bands with the result's
values, the share stable per plane (also beside each verdict of "Design & run") and the families
ranked per metric as the indices rank them; a comparison "with uncertainty" of the form's design
and a saved one ranks them on a metric with their difference's interval and verdict as the API
gives them, beside the comparison's runs and opened again from the list of studies. The studies
are tiny: 24 samples (RBD-FAST needs 21 defined) and 8 samples of a 20 s turn at dt 0.05 s (400
steps a run)."""

from __future__ import annotations

import copy
import csv
import io
import json
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from api_support import Server
from browser_support import Page, gui_server, launched_browser, screenshot  # noqa: F401 (fixtures)

from auvsim_core import api, library

pytestmark = pytest.mark.server  # starts a real `auvsim serve` process and a browser

STUDY_TIMEOUT_MS = 120_000  # the first study of a fresh server waits for its worker's warm-up
AREA = "design.fins.rudder.area_m2"
RUDDER = "maneuver.rudder_deg"
SAMPLES = 24  # an uncertainty study's, RBD-FAST needing 21 defined
VIRIDIS_ENDS = ((0x44, 0x01, 0x54), (0xFD, 0xE7, 0x25))  # the map's colours of its lowest and highest value


@pytest.fixture
def gui(browser: Any, server: Server) -> Iterator[Page]:
    page = Page(browser, server.url)
    yield page
    assert not page.page_errors and not page.console_errors, (page.page_errors, page.console_errors)
    page.close()


def short_turn(gui: Page, rudder_deg: float = 10.0) -> None:
    """The form's turning maneuver cut to 60 s at dt 0.05 s (a 5 deg turn then passes 90 deg), then
    the Studies tab."""
    gui.field("scenario:maneuver.type").select_option("turning")
    gui.fill("scenario:maneuver.turning.rudder_deg", rudder_deg)
    gui.fill("scenario:duration_s", 60)
    gui.fill("scenario:dt_s", 0.05)
    gui.page.click('.tab[data-tab="studies"]')


def run_to_end(gui: Page, kind: str) -> str:
    """Click the kind's run button; the final status line once the study has ended."""
    gui.page.click(f"#{kind}-run")
    gui.page.wait_for_function(
        f"/succeeded|failed|cancelled/.test(document.querySelector('#{kind}-status').textContent)",
        timeout=STUDY_TIMEOUT_MS,
    )
    status: str = gui.page.inner_text(f"#{kind}-status")
    return status


def study_id(gui: Page, kind: str) -> str:
    """The id of the study the view shows (from its results link)."""
    href = gui.page.get_attribute(f"#{kind}-results-json", "href")
    assert href, f"no results link in the {kind} view"
    return href.split("/")[2]


def axis(gui: Page, n: int) -> Any:
    return gui.page.locator("#sweep-axes .path-row").nth(n)


def pixel(gui: Page, canvas: str, x: float, y: float) -> tuple[int, int, int]:
    """The colour of the canvas at CSS pixel (x, y)."""
    rgb = gui.page.evaluate(
        """([sel, x, y]) => {
        const c = document.querySelector(sel);
        const k = c.width / c.getBoundingClientRect().width;
        const d = c.getContext('2d').getImageData(Math.round(x * k), Math.round(y * k), 1, 1).data;
        return [d[0], d[1], d[2]]; }""",
        [canvas, x, y],
    )
    return (int(rgb[0]), int(rgb[1]), int(rgb[2]))


def test_a_3x3_sweep_built_in_the_page_draws_its_lines_map_and_table(
    gui: Page, server: Server, tmp_path: Path
) -> None:
    short_turn(gui)
    first = axis(gui, 0)
    first.locator(".row-path").select_option(AREA)
    first.locator(".axis-kind").select_option("values")
    first.locator(".axis-values").fill("0.006, 0.0084, 0.011")
    gui.page.click("#add-axis")
    second = axis(gui, 1)
    second.locator(".row-path").select_option(RUDDER)
    second.locator(".axis-kind").select_option("range")
    for cls, value in ((".axis-start", 5), (".axis-stop", 15), (".axis-num", 3)):
        second.locator(cls).fill(str(value))
    assert gui.page.inner_text("#sweep-count") == "9 points (3 × 3)"
    modes = gui.page.eval_on_selector_all("#sweep-mode option", "(os) => os.map((o) => [o.value, o.text])")
    with server.client() as client:  # the menu is the core's modes, its default chosen
        served = client.get("/catalog/sweep-modes").json()
    assert modes == [[m["name"], f"{m['name']}: {m['description']}"] for m in served]
    assert gui.page.input_value("#sweep-mode") == served[0]["name"] == "grid"
    status = run_to_end(gui, "sweep")
    assert "succeeded: 9 points" in status, status
    ident = study_id(gui, "sweep")
    with server.client() as client:
        results = client.get(f"/sweeps/{ident}/results", params={"format": "json"}).json()
    assert [r["status"] for r in results["rows"]] == ["ok"] * 9, results["rows"]

    gui.page.select_option("#sweep-metric", "advance_m")
    gui.page.select_option("#sweep-x", RUDDER)
    gui.page.wait_for_selector(f'#sweep-view[data-drawn="{RUDDER} advance_m"]')
    lines = gui.page.locator("#sweep-lines")
    assert lines.get_attribute("data-series") == "3"
    # a line per rudder area, each through the three rudder angles: 3 uPlot series beside x
    assert gui.page.locator("#sweep-lines .u-legend .u-series").count() == 4
    assert lines.get_attribute("data-points") == "9"
    legend = gui.page.locator("#sweep-lines .u-legend").inner_text()
    for area in ("0.006", "0.0084", "0.011"):
        assert f"= {area}" in legend, legend
    assert gui.page.locator("#sweep-table tbody tr").count() == 9
    table = [row.inner_text().split("\t") for row in gui.page.locator("#sweep-table tbody tr").all()]
    by_index = {r["index"]: r for r in results["rows"]}
    for cells in table:
        assert float(cells[3]) == pytest.approx(by_index[int(cells[0])]["advance_m"], rel=1e-4)

    # the map: a cell per point, its value the row's, coloured along the scale
    cells = json.loads(gui.page.get_attribute("#sweep-map", "data-cells") or "[]")
    assert len(cells) == 9
    for cell in cells:
        (row,) = [r for r in results["rows"] if r[RUDDER] == cell["x"] and r[AREA] == cell["y"]]
        assert cell["value"] == pytest.approx(row["advance_m"], rel=1e-12)
    values = [r["advance_m"] for r in results["rows"]]
    assert len({c["left"] for c in cells}) == 3 and len({c["top"] for c in cells}) == 3
    for target, colour in zip((min(values), max(values)), VIRIDIS_ENDS, strict=True):
        (cell,) = [c for c in cells if c["value"] == target]
        drawn = pixel(gui, "#sweep-map", cell["left"] + 4, cell["top"] + 4)
        assert all(abs(a - b) <= 3 for a, b in zip(drawn, colour, strict=True)), (drawn, colour)
    screenshot(gui.page, "sweep-page")
    screenshot(gui.page, "sweep-views", "#sweep-view")  # docs/gui-sweep.png

    # the CSV link: fetched with the tab's key, saved as a file of a header and 9 rows
    with gui.page.expect_download() as download:
        gui.page.click("#sweep-results-csv")
    saved = tmp_path / "sweep.csv"
    download.value.save_as(saved)
    rows = list(csv.DictReader(io.StringIO(saved.read_text())))
    assert len(rows) == 9
    assert sorted(float(r["advance_m"]) for r in rows) == pytest.approx(sorted(values), rel=1e-12)
    href = gui.page.get_attribute("#sweep-results-csv", "href")
    with server.client() as client:
        assert len(client.get(str(href)).text.strip().splitlines()) == 1 + 9


def test_a_sensitivity_tornado_ranks_its_bars_as_the_api_does(gui: Page, server: Server) -> None:
    short_turn(gui, rudder_deg=10.0)  # ±10 % stays within the ±15° fins
    gui.page.check("#kind-sensitivity")
    parameters = [AREA, "design.speed_m_s", RUDDER]
    for path in parameters:
        gui.page.check(f'#sens-params input[value="{path}"]')
    gui.page.fill("#sens-step", "10")
    status = run_to_end(gui, "sensitivity")
    assert "succeeded: 7 points" in status, status  # the base and two points per parameter
    gui.page.select_option("#tornado-metric", "advance_m")
    gui.page.wait_for_selector('#tornado[data-metric="advance_m"]')
    drawn = json.loads(gui.page.get_attribute("#tornado", "data-bars") or "[]")
    with server.client() as client:
        out = client.get(f"/sensitivities/{study_id(gui, 'sensitivity')}/summary").json()
    (entry,) = [m for m in out["tornado"]["metrics"] if m["metric"] == "advance_m"]
    assert [b["parameter"] for b in drawn] == [b["parameter"] for b in entry["bars"]]
    assert sorted(b["parameter"] for b in drawn) == sorted(parameters)
    deltas = [abs(b["delta"]) for b in drawn]
    assert deltas == sorted(deltas, reverse=True) and deltas[0] > deltas[-1] > 0.0, deltas
    tops = [b["top"] for b in drawn]
    assert tops == sorted(tops)  # the largest on top
    ranked = gui.page.locator("#tornado-table tr[data-parameter]")
    order = [r.get_attribute("data-parameter") for r in ranked.all()]
    assert order == [b["parameter"] for b in entry["bars"]]
    first = ranked.first.locator("td")
    assert float(first.nth(3).inner_text()) == pytest.approx(entry["bars"][0]["delta"], rel=1e-4)
    head = gui.page.locator("#tornado-table thead th").all_inner_texts()
    assert head[-1] == "S [–]" and out["tornado"]["sensitivity_unit"] == "-"  # the core's unit of S
    assert out["tornado"]["sensitivity_definition"] in gui.page.inner_text("#tornado-note")
    screenshot(gui.page, "tornado-page")


def test_a_running_sweep_is_cancelled_from_the_page(gui: Page, server: Server) -> None:
    gui.field("scenario:maneuver.type").select_option("straight")
    gui.fill("scenario:duration_s", 2000)  # 200,000 steps a point, seconds each: time to cancel
    gui.fill("scenario:dt_s", 0.01)
    gui.fill("scenario:output_every", 100)
    gui.page.click('.tab[data-tab="studies"]')
    first = axis(gui, 0)
    first.locator(".row-path").select_option("design.speed_m_s")
    first.locator(".axis-kind").select_option("range")
    for cls, value in ((".axis-start", 0.8), (".axis-stop", 1.5), (".axis-num", 8)):
        first.locator(cls).fill(str(value))
    gui.page.click("#sweep-run")
    gui.page.wait_for_selector("#sweep-cancel:not([hidden])")
    gui.page.wait_for_selector("#sweep-status:has-text('running')", timeout=STUDY_TIMEOUT_MS)
    gui.page.click("#sweep-cancel")
    gui.page.wait_for_function(
        "/cancelled|succeeded|failed/.test(document.querySelector('#sweep-status').textContent)",
        timeout=STUDY_TIMEOUT_MS,
    )
    status = gui.page.inner_text("#sweep-status")
    assert "cancelled" in status, status
    assert gui.page.locator("#sweep-cancel").is_hidden()
    assert gui.page.locator("#sweep-run").is_enabled()
    with server.client() as client:
        study = client.get(f"/sweeps/{study_id(gui, 'sweep')}").json()
    assert study["status"] == "cancelled" and study["n_done"] < study["n_points"] == 8, study
    assert f"{study['n_done']} of 8 points done" in status
    # the points done before the cancel are in the view's table
    gui.page.wait_for_function(
        f"document.querySelectorAll('#sweep-table tbody tr').length === {study['n_done']}"
    )


def saved_design(server: Server, name: str, rudder_area_m2: float) -> str:
    doc = copy.deepcopy(library.load("designs", "fig5-myring"))
    doc["name"] = name
    doc["fins"]["rudder"]["area_m2"] = rudder_area_m2
    with server.client() as client:
        made = client.post("/designs", json=doc)
    assert made.status_code == 201, made.text
    return str(made.json()["id"])


def test_a_comparison_of_two_saved_designs_is_overlaid_in_the_result_view(gui: Page, server: Server) -> None:
    tag = uuid.uuid4().hex[:6]
    names = [f"small-rudder-{tag}", f"big-rudder-{tag}"]
    for name, area in zip(names, (0.006, 0.011), strict=True):
        saved_design(server, name, area)
    short_turn(gui)
    gui.page.check("#kind-comparison")
    for name in names:
        gui.page.locator("#cmp-designs .radio", has_text=name).locator("input").check()
    gui.page.click("#comparison-run")
    shown = "#tab-results:not([hidden]) #result-title:has-text('Comparison of 2 designs')"
    gui.page.wait_for_selector(shown, timeout=STUDY_TIMEOUT_MS)
    gui.page.wait_for_function("document.querySelectorAll('#charts .chart[data-points]').length === 4")
    for panel in gui.page.locator("#charts .chart").all():
        assert int(panel.get_attribute("data-points") or 0) > 100
    legend = gui.page.locator("#charts .chart").first.locator(".u-legend").inner_text()
    assert all(name in legend for name in names), legend
    gui.page.wait_for_selector("#plan[data-points]")
    assert int(gui.page.get_attribute("#plan", "data-points") or 0) > 200  # both paths
    header = [th.inner_text() for th in gui.page.locator("#metrics-table thead th").all()]
    assert header[2:] == names
    assert gui.page.locator("#dl-csv").is_disabled()  # a comparison has no single trajectory
    gui.page.click('.tab[data-tab="studies"]')
    with server.client() as client:
        out = client.get(f"/comparisons/{study_id(gui, 'comparison')}/summary").json()["comparison"]
    assert out["designs"] == names
    (advance,) = [r for r in out["rows"] if r["metric"] == "advance_m"]
    # each design's own run (which of the two turns tighter is the model's balance of rudder moment
    # against the fins' yaw damping, which the fins' interference with the hull tipped: not a law)
    assert advance["values"][0] != advance["values"][1] and min(advance["values"]) > 0
    gui.page.click("#cmp-show")
    row = gui.page.locator('#metrics-table tr[data-metric="advance_m"] td')
    values = [float(row.nth(i).inner_text()) for i in (1, 2)]
    assert values == pytest.approx(advance["values"], rel=1e-4)
    screenshot(gui.page, "comparison-page")


def test_an_optimisation_shows_its_history_and_opens_its_best_design(gui: Page, server: Server) -> None:
    short_turn(gui)
    gui.page.check("#kind-optimization")
    variable = gui.page.locator("#opt-variables .path-row").first
    variable.locator(".row-path").select_option(AREA)
    variable.locator(".var-lower").fill("0.006")
    variable.locator(".var-upper").fill("0.012")
    gui.page.fill("#opt-metric", "advance_m")
    gui.page.select_option("#opt-sense", "min")
    gui.page.fill("#opt-max", "10")  # two generations of five
    gui.page.fill("#opt-pop", "5")
    status = run_to_end(gui, "optimization")
    assert "succeeded: 10 points" in status, status
    gui.page.wait_for_selector('#opt-history[data-points="10"]')
    assert gui.page.locator("#opt-history .u-legend .u-series").count() == 4
    with server.client() as client:
        out = client.get(f"/optimizations/{study_id(gui, 'optimization')}/summary").json()
    best = out["best"]
    assert out["n_evaluations"] == 10 and best is not None
    assert out["plot_data"]["best_so_far"][-1] == pytest.approx(best["objective"])
    gui.page.click("#opt-open")
    gui.page.wait_for_selector("#tab-design:not([hidden])")
    area = float(gui.field("design:fins.rudder.area_m2").input_value())
    assert area == pytest.approx(best["values"][AREA], rel=1e-9)
    assert 0.006 <= area <= 0.012


def test_a_bad_axis_value_is_shown_beside_its_input(gui: Page) -> None:
    short_turn(gui)
    first = axis(gui, 0)
    first.locator(".axis-kind").select_option("values")
    first.locator(".axis-values").fill("5, ten")
    gui.page.click("#sweep-run")
    error = first.locator(".field.values .field-error")
    error.wait_for(state="visible")
    assert "axes[0].values[1]" in error.inner_text() and "must be a number" in error.inner_text()
    assert first.locator(".axis-values").get_attribute("aria-invalid") == "true"
    assert "axes[0].values[1]" in gui.page.inner_text("#study-error")
    first.locator(".axis-values").fill("5, 10")
    status = run_to_end(gui, "sweep")  # the error goes with the next submission
    assert "succeeded: 2 points" in status, status
    assert error.is_hidden() and gui.page.locator("#study-error").is_hidden()
    # the browser logs the 422 answer itself; nothing else may reach the console
    gui.console_errors[:] = [e for e in gui.console_errors if "status of 422" not in e]


def js_number(v: float, digits: int = 4) -> str:
    """A number as the page's ``fmt`` writes it: ``digits`` significant digits, no trailing zeros."""
    rounded = float(f"{v:.{digits}g}")
    return str(int(rounded)) if rounded == int(rounded) else repr(rounded)


def saved_bigger_rudder(server: Server) -> tuple[str, str]:
    """fig5-myring with twice the rudder area, saved: its id and name."""
    doc = copy.deepcopy(library.load("designs", "fig5-myring"))
    doc["name"] = f"twice the rudder {uuid.uuid4().hex[:6]}"
    doc["fins"]["rudder"]["area_m2"] *= 2
    with server.client() as client:
        made = client.post("/designs", json=doc)
    assert made.status_code == 201, made.text
    return str(made.json()["id"]), doc["name"]


def test_uncertainty_in_the_gui_intervals_bands_shares_ranking_and_a_comparison(
    gui: Page, server: Server
) -> None:
    run_with_uncertainty(gui, server)
    compare_with_uncertainty(gui, server, *saved_bigger_rudder(server))


def run_with_uncertainty(gui: Page, server: Server) -> None:
    """RUN with uncertainty: the table's intervals, the fan's bands, the shares, the ranking."""
    with server.client() as client:
        limits = client.get("/uncertainties/limits").json()
    assert limits["max_samples"] == 4096  # AUVSIM_UNCERTAINTY_MAX_SAMPLES's default (docs/uncertainty.md)
    assert limits["indices_methods"][0] == "rbd_fast"  # the request's default estimator
    gui.page.wait_for_selector('#unc-samples[max="4096"]', state="attached")

    gui.field("scenario:maneuver.type").select_option("turning")
    gui.fill("scenario:maneuver.turning.rudder_deg", 15)
    gui.fill("scenario:duration_s", 20)
    gui.fill("scenario:dt_s", 0.05)
    gui.page.check("#with-uncertainty")
    # more samples than the service's bound: its 422 at the input, and nothing runs
    gui.page.fill("#unc-samples", "5000")
    gui.page.click("#run")
    gui.page.wait_for_selector('#unc-samples[aria-invalid="true"]')
    refused = gui.page.inner_text("#unc-samples-err")
    assert "5000 samples" in refused and "more than the limit of 4096" in refused, refused
    assert gui.page.evaluate("window.auvsim.job") is None  # no job either
    gui.console_errors[:] = [e for e in gui.console_errors if "status of 422" not in e]
    gui.page.fill("#unc-samples", str(SAMPLES))
    gui.page.click("#run")
    gui.page.wait_for_selector("#unc-samples-err", state="hidden")
    gui.page.wait_for_function(
        "/succeeded|failed|cancelled/.test(document.querySelector('#unc-status').textContent)",
        timeout=STUDY_TIMEOUT_MS,
    )
    status = gui.page.inner_text("#unc-status")
    assert f"succeeded: {SAMPLES} samples" in status, status
    gui.page.wait_for_selector("#uncertainty:not([hidden]) #unc-fan .uplot")
    ident = gui.page.evaluate("window.auvsim.uncertainty.id")
    with server.client() as client:
        result = client.get(f"/uncertainties/{ident}").json()["result"]
    assert result["samples"] == SAMPLES

    # the metrics table: each metric's interval under the job's value, the API's numbers
    cells = gui.page.eval_on_selector_all(
        "#metrics-table tr[data-metric]",
        """(rows) => Object.fromEntries(rows.map((tr) => [tr.dataset.metric,
            [...tr.querySelectorAll('.interval')].map((n) => ({ text: n.textContent, title: n.title,
              median: n.dataset.median, p05: n.dataset.p05, p95: n.dataset.p95 }))]))""",
    )
    shown = 0
    for name, m in result["metrics"].items():
        assert len(cells[name]) == 1, name
        node = cells[name][0]
        if m["median"] is None:
            assert node["text"] == f"undefined on every sample ({SAMPLES} of {SAMPLES})", name
            continue
        for key in ("median", "p05", "p95"):
            assert float(node[key]) == m[key], (name, key)
        expected = f"median {js_number(m['median'])} (5–95 %: {js_number(m['p05'])} … {js_number(m['p95'])})"
        assert node["text"].startswith(expected), (node, expected)
        assert (f"undefined {m['undefined']} of {SAMPLES}" in node["text"]) == (m["undefined"] > 0), node
        if m["mc_error"] is not None:
            assert node["title"].startswith(f"Monte-Carlo error {js_number(m['mc_error'], 2)};"), node
        shown += 1
    assert shown >= 3, result["metrics"]  # the turn's metrics and the two slowest roots

    # the fan: per panel p95, median, p05 against the time, the result's values
    fan = result["fan"]
    data = gui.page.evaluate("window.auvsim.uncCharts.map((c) => c.data.map((s) => Array.from(s)))")
    assert len(data) == 4
    for series, key in zip(data, ("x_m", "y_m", "z_m", "r_deg_s"), strict=True):
        assert series[0] == fan["t_s"]
        assert series[1:] == [fan[key]["p95"], fan[key]["p50"], fan[key]["p05"]], key
    bands = gui.page.evaluate("window.auvsim.uncCharts.map((c) => c.bands.map((b) => b.series))")
    assert bands == [[[1, 3]]] * 4
    # each axis in its series' unit, as the core declares the trajectory's columns (not a JS copy)
    unit = {c["name"]: c["unit"] for c in api.trajectory_columns()}
    axes = [gui.page.get_attribute(f'#unc-fan [data-fan="{key}"]', "data-axes") for key in ("y_m", "r_deg_s")]
    assert axes == [
        f"time [{unit['t_s']}] | east y [{unit['y_m']}]",
        f"time [{unit['t_s']}] | [{unit['r_deg_s']}]",
    ]
    assert fan["y_m"]["p95"][-1] > fan["y_m"]["p05"][-1]  # a band, not a line: the turn's spread

    # the share stable per plane, in the section and beside the verdicts of "Design & run"
    for plane in ("horizontal", "vertical"):
        share = (
            f"stable in {js_number(100 * result['stable_share'][plane], 3)} % of {SAMPLES} samples "
            f"({result['stable_count'][plane]})"
        )
        assert gui.page.inner_text(f'#unc-stable td[data-plane="{plane}"]') == share
        assert gui.page.locator(f'#stability-table .stable-share[data-plane="{plane}"]').text_content() == (
            f" (uncertainty: {share})"
        )

    # the ranking: per metric with indices, the families ordered by their first-order index
    assert result["indices_method"] == "rbd_fast" and result["indices"], result.get("indices_skipped")
    ranked = gui.page.eval_on_selector_all(
        "#unc-ranking .ranking",
        "(boxes) => Object.fromEntries(boxes.map((b) => [b.dataset.metric, "
        "[...b.querySelectorAll('li')].map((li) => li.dataset.family)]))",
    )
    assert sorted(ranked) == sorted(result["indices"])
    for name, rows in result["indices"].items():
        assert ranked[name] == [r["name"] for r in sorted(rows, key=lambda r: -r["first_order"])], name


def compare_with_uncertainty(gui: Page, server: Server, design_id: str, name: str) -> None:
    """A comparison "with uncertainty" of the form's design and a saved one: its runs' metrics
    table with each design's interval, the designs ranked with their difference's interval and
    verdict as the API gives them; the study opened again from the list, alone."""
    gui.page.click('.tab[data-tab="studies"]')
    gui.page.check("#kind-comparison")
    gui.page.check('#cmp-designs input[value=""]')  # the design as typed
    gui.page.check(f'#cmp-designs input[value="{design_id}"]')
    gui.page.check("#cmp-uncertainty")
    gui.page.fill("#cmp-unc-samples", "8")
    gui.page.click("#comparison-run")
    gui.page.wait_for_function(
        "/succeeded|failed|cancelled/.test(document.querySelector('#cmp-unc-status').textContent)",
        timeout=STUDY_TIMEOUT_MS,
    )
    assert "succeeded: 8 samples" in gui.page.inner_text("#cmp-unc-status")
    gui.page.wait_for_selector(
        "#tab-results:not([hidden]) #unc-comparison:not([hidden]) #unc-cmp-table tbody tr"
    )
    ident = gui.page.evaluate("window.auvsim.uncertainty.id")
    with server.client() as client:
        result = client.get(f"/uncertainties/{ident}").json()["result"]
    labels = [d["label"] for d in result["designs"]]
    assert labels == ["fig5-myring", name]
    metric = "advance_m"
    medians = {d["label"]: d["metrics"][metric]["median"] for d in result["designs"]}
    difference = result["differences"][0]["metrics"][metric]

    def check_ranking() -> None:
        gui.page.select_option("#unc-cmp-metric", metric)
        rows = gui.page.locator("#unc-cmp-table tbody tr")
        assert [rows.nth(k).get_attribute("data-design") for k in range(2)] == sorted(
            medians, key=medians.get
        )
        other = gui.page.locator(f'#unc-cmp-table tr[data-design="{name}"]')
        shown = other.locator("td .interval").nth(1)
        assert float(shown.get_attribute("data-p05")) == difference["p05"]
        assert float(shown.get_attribute("data-p95")) == difference["p95"]
        verdict = "resolved" if difference["resolved"] else "not resolved"
        assert other.locator("td.verdict").inner_text() == verdict
        # the metrics table: a column per design, each its interval under the run's value if any
        assert gui.page.locator("#metrics-table thead th").all_inner_texts() == ["Metric", "Unit", *labels]
        cell = gui.page.locator(f'#metrics-table tr[data-metric="{metric}"] td .interval').nth(1)
        assert float(cell.get_attribute("data-median")) == medians[name]

    check_ranking()  # beside the comparison's runs
    assert gui.page.locator("#run-charts").is_visible()
    rows = len(result["fan"]["t_s"])
    every = -(-rows // 12)  # a cross every few rows, about 12 a path
    gui.page.wait_for_selector(f'#plan[data-crosses="{2 * len(range(every, rows, every))}"]')  # each design's
    gui.page.click('.tab[data-tab="studies"]')
    gui.page.click(f'#study-list tr[data-study="{ident}"] button')
    gui.page.wait_for_selector("#tab-results:not([hidden]) #unc-cmp-table tbody tr")
    check_ranking()  # alone
    assert gui.page.locator("#run-charts").is_hidden()  # no run of its own
