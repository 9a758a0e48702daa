"""The GUI's uncertainty in headless Chromium against a real ``auvsim serve``: RUN "with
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
import uuid
from collections.abc import Iterator
from typing import Any

import pytest
from api_support import Server
from browser_support import Page, gui_server, launched_browser  # noqa: F401 (fixtures)

from auvsim_core import library

pytestmark = pytest.mark.server  # starts a real `auvsim serve` process and a browser

STUDY_TIMEOUT_MS = 120_000  # the first study of a fresh server waits for its worker's warm-up
SAMPLES = 24


@pytest.fixture
def gui(browser: Any, server: Server) -> Iterator[Page]:
    page = Page(browser, server.url)
    yield page
    assert not page.page_errors and not page.console_errors, (page.page_errors, page.console_errors)
    page.close()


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
