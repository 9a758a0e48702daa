"""The browser GUI in headless Chromium against a real ``auvsim serve``: the paper's turning
maneuver from the form to the result panels, a family's own parameters, an error beside its field,
saving a design, the key prompt, and a page without console errors (every tab, the Studies tab's
four builders). The Studies tab's own tests are in ``test_gui_studies.py``. Screenshots go to
``test-artifacts/`` (look at them)."""

from __future__ import annotations

import re
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from api_support import Server, make_key, running, start_server, wait_final
from browser_support import TIMEOUT_MS, Page, gui_server, launched_browser, screenshot  # noqa: F401 (fixtures)

from auvsim_core import api, library
from auvsim_core.export.simulators.mss import function_name

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes and a browser

RUN_TIMEOUT_MS = 120_000
RESULT_SHOWN = "#tab-results:not([hidden]) #result-body:not([hidden])"


@pytest.fixture
def gui(browser: Any, server: Server) -> Iterator[Page]:
    page = Page(browser, server.url)
    yield page
    page.close()


def fill_paper_turning(gui: Page) -> None:
    """The paper's Fig. 5 inputs and its 6.1 turning maneuver (15° rudder, 1 m/s, 250 s)."""
    gui.field("design:hull.family").select_option("myring")
    for path, value in {
        "design:name": "paper turning " + uuid.uuid4().hex[:6],
        "design:hull.length_m": 1.6,
        "design:hull.diameter_m": 0.188,
        "design:hull.myring.tail_half_angle_deg": 20,
        "design:mass.mass_kg": 37,
        "design:speed_m_s": 1.0,
        "design:fins.rudder.area_m2": 0.0084,
        "design:fins.stern_plane.area_m2": 0.0070,
        "design:fins.rudder.taper_ratio": 0.5,
        "design:fins.stern_plane.taper_ratio": 0.5,
        "design:fins.max_deflection_deg": 15,
        "design:propeller.diameter_m": 0.1,
        "design:propeller.kt[0]": 0.28,
        "design:propeller.kt[1]": -0.22,
        "design:propeller.kt[2]": -0.015,
        "design:fluid.density_kg_m3": 1026,
        "design:fluid.gravity_m_s2": 9.81,
        "scenario:duration_s": 250,
        "scenario:dt_s": 0.01,
    }.items():
        gui.fill(path, value)
    gui.page.check("#hydro-computed")
    gui.page.check('[data-path="design:fins.section"][value="NACA0012"]')
    gui.field("scenario:maneuver.type").select_option("turning")
    gui.fill("scenario:maneuver.turning.rudder_deg", 15)
    gui.wait_geometry()


def test_the_paper_turning_maneuver_runs_and_its_panels_draw(gui: Page) -> None:
    fill_paper_turning(gui)
    gui.page.wait_for_selector("#stability-table tr")
    gui.page.wait_for_timeout(600)  # the debounced preview of the last keystroke
    screenshot(gui.page, "input-page")
    gui.page.click("#run")
    try:
        gui.page.wait_for_selector(RESULT_SHOWN, timeout=RUN_TIMEOUT_MS)
    except Exception as exc:
        status = gui.page.inner_text("#run-status"), gui.page.inner_text("#form-error")
        raise AssertionError(f"no result view: {status}; {gui.console_errors}") from exc
    row = gui.page.locator('#metrics-table tr[data-metric="tactical_diameter_m"]')
    row.wait_for()
    value = row.locator("td").nth(1).inner_text()
    assert re.fullmatch(r"\d+(\.\d+)?", value), value
    assert 3.0 < float(value) < 30.0  # a few hull lengths (paper Table 7: 4.91 L = 7.9 m)
    per_length = gui.page.locator('#metrics-table tr[data-metric="tactical_diameter_L"]')
    turning = next(m for m in api.maneuvers() if m["type"] == "turning")  # the core's label and unit
    assert per_length.locator("th").inner_text() == turning["metric_labels"]["tactical_diameter_L"]
    assert per_length.locator("td.unit").inner_text() == turning["metric_units"]["tactical_diameter_L"]
    assert "hull lengths" in per_length.inner_text()
    gui.page.wait_for_function("document.querySelectorAll('#charts .chart[data-points]').length === 4")
    # the line of the run's inputs writes each value in its declared unit
    unit = {f["path"]: f["unit"] for f in api.design_fields()}
    step = {s["name"]: s["unit"] for s in api.scenario_settings()["settings"]}
    summary = gui.page.inner_text("#result-summary li")
    hull = f"myring hull 1.6 {unit['hull.length_m']} × 0.188 {unit['hull.diameter_m']}"
    assert f"{hull}, 37 {unit['mass.mass_kg']}" in summary, summary
    assert f"; 1 {unit['speed_m_s']}, 250 {step['duration_s']} at dt 0.01 {step['dt_s']};" in summary, summary
    # each axis in its series' unit, as the core declares the trajectory's columns (not a JS copy)
    unit = {c["name"]: c["unit"] for c in api.trajectory_columns()}
    t = f"time [{unit['t_s']}]"
    assert gui.page.get_attribute('#charts [data-panel="depth"]', "data-axes") == (
        f"{t} | depth [{unit['z_m']}] | pitch θ [{unit['theta_deg']}]"
    )
    assert gui.page.get_attribute('#charts [data-panel="rates"]', "data-axes") == f"{t} | [{unit['r_deg_s']}]"
    assert gui.page.get_attribute("#plan", "data-axes") == f"east y [{unit['y_m']}] | north x [{unit['x_m']}]"
    for panel in gui.page.locator("#charts .chart").all():
        assert int(panel.get_attribute("data-points")) > 100
        assert panel.locator("canvas").count() >= 1
    for canvas in ("#plan", "#view3d"):
        gui.page.wait_for_selector(f"{canvas}[data-points]")
        assert int(gui.page.get_attribute(canvas, "data-points")) > 100
    # uPlot drew a path in the panel's canvas: some pixels are not white
    inked = gui.page.evaluate(
        """() => {
        const c = document.querySelector('#charts .chart canvas');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let n = 0; for (let i = 0; i < d.length; i += 4) if (d[i + 3] && (d[i] < 200 || d[i + 2] < 200)) n++;
        return n; }"""
    )
    assert inked > 500
    # the 3-D view rotates when dragged
    before = gui.page.locator("#view3d").screenshot()
    box = gui.page.locator("#view3d").bounding_box()
    gui.page.mouse.move(box["x"] + 100, box["y"] + 100)
    gui.page.mouse.down()
    gui.page.mouse.move(box["x"] + 220, box["y"] + 160, steps=5)
    gui.page.mouse.up()
    assert gui.page.locator("#view3d").screenshot() != before
    screenshot(gui.page, "result-page")
    assert not gui.page_errors and not gui.console_errors, (gui.page_errors, gui.console_errors)


def test_series58_shows_its_own_parameters_with_their_defaults(gui: Page) -> None:
    gui.field("design:hull.family").select_option("series58")
    for name, default in {"m": 0.4, "r0": 0.5, "r1": 0.1, "cp": 0.65}.items():
        field = gui.field(f"design:hull.series58.{name}")
        assert field.is_visible(), name
        assert float(field.input_value()) == default
    assert not gui.field("design:hull.myring.nose_length_m").is_visible()
    label = gui.page.locator("label", has_text="prismatic coefficient")
    assert label.first.is_visible()
    gui.page.wait_for_function(
        "[...document.querySelectorAll('#geometry-table tr')].some(r => r.textContent.includes('Prismatic'))"
    )
    # the units are the geometry answer's (hull/geometry.py's m^3, m^2, -) and mass.mass_kg's (kg)
    units = gui.page.eval_on_selector_all(
        "#geometry-table tr",
        "(rows) => Object.fromEntries(rows.map((r) => [r.cells[0].textContent, r.cells[2].textContent]))",
    )
    assert units["Volume ∇"] == "m³" and units["Frontal area"] == "m²" and units["CB from nose"] == "m"
    assert units["L/D"] == "–" and units["Neutral-buoyancy mass ρ∇"] == "kg"
    assert not gui.page_errors, gui.page_errors


def test_a_familys_own_table_is_built_from_its_declared_field(gui: Page) -> None:
    """The offsets table is the family's declared field (GET /catalog/hull-families' ``table``): its
    input's label, placeholder and columns are the catalog's, and it reads and fills the document's
    one list per column; typed, the preview's geometry is the table's."""
    table = next(f for f in api.hull_families() if f["name"] == "offsets")["table"]
    assert (table["kind"], table["layout"], [c["name"] for c in table["columns"]]) == (
        "table",
        "columns",
        ["x_m", "r_m"],
    )
    gui.field("design:hull.family").select_option("offsets")
    node = gui.field(f"design:hull.{table['name']}")
    assert node.is_visible()
    columns = "  ".join(f"{c['label'].lower()} [{c['unit']}]" for c in table["columns"])
    label = gui.page.locator(f'label[for="{node.get_attribute("id")}"]').text_content()
    assert label == f"{table['label']}: {columns}, one row a line (paste from a spreadsheet)", label
    example = table["example"]
    rows = "\n".join(f"{x:g} {r:g}" for x, r in zip(example["x_m"], example["r_m"], strict=True))
    assert node.get_attribute("placeholder") == rows
    # a design with such a table fills the input, and the input reads back to the same table
    fig5 = library.load("designs", "fig5-myring")
    shown = gui.page.evaluate(FILLED, fig5 | {"hull": {"family": "offsets", "offsets": example}})
    assert shown["fields"]["design:hull.offsets"] == rows
    assert shown["read"]["hull"] == {"family": "offsets", "offsets": example}  # L and D: the table's
    # typed (a header row skipped), the preview is the table's hull: L/D = 1.6 / (2 * 0.08)
    gui.fill("design:hull.length_m", "")
    gui.fill("design:hull.diameter_m", "")
    gui.fill("design:hull.offsets", "x r\n0 0\n0.2 0.08\n1.4 0.08\n1.6 0")
    try:
        gui.page.wait_for_function(
            "[...document.querySelectorAll('#geometry-table tr')].some(r => r.cells[0].textContent === 'L/D'"
            " && Math.abs(Number(r.cells[1].textContent) - 10) < 1e-9)"
        )
    except Exception as exc:
        shown = gui.page.inner_text("#geometry-table"), gui.page.inner_text("#geometry-error")
        raise AssertionError(
            f"no geometry of the table: {shown}; {gui.page.inner_text('#form-error')}"
        ) from exc
    assert not gui.page_errors, gui.page_errors


def test_the_form_starts_from_the_cores_shipped_design_and_its_switches(gui: Page) -> None:
    """The GUI holds no copy of a core fact: the form starts from the shipped fig5-myring design
    and turning scenario, and its hydro selects are the core's switches (GET /catalog/…)."""
    design, scenario = library.load("designs", "fig5-myring"), library.load("scenarios", "turning")
    expected = {
        "design:hull.length_m": design["hull"]["length_m"],
        "design:hull.diameter_m": design["hull"]["diameter_m"],
        "design:mass.mass_kg": design["mass"]["mass_kg"],
        "design:fins.rudder.area_m2": design["fins"]["rudder"]["area_m2"],
        "design:fins.stern_plane.span_m": design["fins"]["stern_plane"]["span_m"],
        "design:propeller.diameter_m": design["propeller"]["diameter_m"],
        "scenario:duration_s": scenario["duration_s"],
        "scenario:dt_s": scenario["dt_s"],
        "scenario:maneuver.turning.rudder_deg": scenario["maneuver"]["rudder_deg"],
    }
    for path, value in expected.items():
        assert float(gui.field(path).input_value()) == value, path
    for switch in api.hydro_switches():
        options = gui.field(f"design:hydro.{switch['key']}").locator("option")
        values = [options.nth(i).get_attribute("value") for i in range(options.count())]
        assert values == ["", *switch["choices"]], switch["key"]
        assert str(switch["default"] or "none") in options.first.inner_text()
    assert not gui.page_errors, gui.page_errors


FORM_JS = Path(__file__).resolve().parents[1] / "service" / "static" / "js" / "form"
FILLED = """async (doc) => {
  const { fillDesign, readDesign } = await import("/static/js/form/documents.js");
  const { catalog } = await import("/static/js/form/catalog.js");
  const form = document.querySelector("#design-form");
  fillDesign(form, doc, catalog.families);
  const fields = {};
  for (const n of form.querySelectorAll('[data-path^="design:"]')) {
    if (n.type !== "radio") fields[n.dataset.path] = n.type === "checkbox" ? n.checked : n.value;
  }
  fields["design:fins.section"] = form.querySelector('[data-path="design:fins.section"]:checked')?.value;
  return { fields, read: readDesign(form, catalog.families) };
}"""


def test_a_design_that_leaves_sections_out_shows_the_cores_defaults(gui: Page) -> None:
    """fillDesign and readDesign hold no default of their own: a design that gives only its hull,
    a rudder and a propeller's diameter shows every declared default of GET /catalog/design-fields,
    and the form reads back to the same design."""
    fig5 = library.load("designs", "fig5-myring")
    fins = {"rudder": fig5["fins"]["rudder"], "stern_plane": None}
    bare = {"name": "bare", "hull": fig5["hull"], "fins": fins, "propeller": {"diameter_m": 0.1}}
    shown = gui.page.evaluate(FILLED, bare)
    fields = shown["fields"]
    for f in api.design_fields():
        if (
            f["path"].startswith(("hull.", "fins.rudder.", "fins.stern_plane."))
            or f["path"] == "propeller.diameter_m"
        ):
            continue  # given, or the shipped design's pair
        if f["kind"] == "numbers":
            got = [fields.get(f"design:{f['path']}[{i}]") for i in range(f["length"])]
            if got[0] is not None:  # kt has inputs, kq none
                assert [float(v) for v in got] == f["default"], f["path"]
        elif f"design:{f['path']}" in fields:
            value = fields[f"design:{f['path']}"]
            want = f["default"]
            assert (float(value) if isinstance(want, float) else value or None) == want, f["path"]
    assert (fields["design:fins.section"], fields["design:method"]) == ("NACA0012", "seed")  # the core's
    assert fields["design:fins.stern_plane.present"] is False  # not fitted; the shipped pair shown for a tick
    assert float(fields["design:fins.stern_plane.area_m2"]) == fig5["fins"]["stern_plane"]["area_m2"]
    read, given = api.load_design(shown["read"]), api.load_design(bare)
    assert (read.mass, read.fins, read.propeller, read.fluid, read.speed_m_s) == (
        given.mass, given.fins, given.propeller, given.fluid, given.speed_m_s,
    )  # fmt: skip
    # a whole design reads back as the same design: every declared field by the catalog, none by name
    fig5_doc = fig5 | {"hydro": {"preset": "paper", "fin_aspect_ratio_factor": 1.5}}
    whole = gui.page.evaluate(FILLED, fig5_doc)["read"]
    assert api.load_design(whole) == api.load_design(fig5_doc)
    assert whole["hydro"] == fig5_doc["hydro"] and whole["propeller"]["kt"] == fig5["propeller"]["kt"]
    # and the two functions' source holds no literal fallback (`?? 15`, `|| "NACA0012"`)
    source = (FORM_JS / "documents.js").read_text()
    for name in ("fillDesign", "readDesign"):
        body = source[source.index(f"export function {name}(") :].split("\n}\n", 1)[0]
        assert not re.findall(r"(?:\?\?|\|\|)\s*(?:-?\d|\[-?\d|\"\w)", body), name
    # a scenario that leaves its current and integrator out: the core's settings' defaults
    filled = gui.page.evaluate("""async () => {
      const { fillScenario } = await import("/static/js/form/documents.js");
      const form = document.querySelector("#design-form");
      fillScenario(form, { maneuver: { type: "straight" } });
      const at = (p) => form.querySelector(`[data-path="${p}"]`).value;
      return ["current.speed_m_s", "current.direction_deg", "integrator"].map((k) => at(`scenario:${k}`));
    }""")
    settings = api.scenario_settings()
    current = [str(float(c["default"])).removesuffix(".0") for c in settings["current"]]
    integrator = next(s for s in settings["settings"] if s["name"] == "integrator")
    assert filled == [*current, integrator["default"]]
    # a current's depth profile: its columns, their order and units, are the core's declared ones
    profile = [
        {"depth_m": 0.0, "speed_m_s": 0.2, "direction_deg": 90.0},
        {"depth_m": 10.0, "speed_m_s": 0.1, "direction_deg": 45.0},
    ]
    read_back = gui.page.evaluate(
        """async (profile) => {
      const { fillScenario, readScenario } = await import("/static/js/form/documents.js");
      const form = document.querySelector("#design-form");
      fillScenario(form, { maneuver: { type: "straight" }, current: { profile } });
      const text = form.querySelector('[data-path="scenario:current.profile"]').value;
      return { text, current: readScenario(form).current };
    }""",
        profile,
    )
    assert read_back == {"text": "0 0.2 90\n10 0.1 45", "current": {"profile": profile}}
    columns = settings["profile"]
    assert [c["name"] for c in columns] == list(profile[0])
    shown = gui.page.locator("label", has_text="Profile:").first.inner_text()
    assert (
        shown
        == "Profile: " + "  ".join(f"{c['label'].lower()} [{c['unit']}]" for c in columns) + ", one a line"
    )
    # the units of the labels are the core's too ("kg/m^3" written kg/m³)
    density = gui.page.locator("label", has_text="Density ρ").first.inner_text()
    assert density == "Density ρ [kg/m³]", density
    step = gui.page.locator("label", has_text="Time step").first.inner_text()
    assert step == "Time step [s]", step  # the scenario setting dt_s's unit
    # hydro's one number: its unit ("-", written –) and the rule of its default are its declaration's
    factor = next(f for f in api.design_fields() if f["path"] == "hydro.fin_aspect_ratio_factor")
    node = gui.field("design:hydro.fin_aspect_ratio_factor")
    assert node.get_attribute("placeholder") == f"default: {factor['default_rule']}"
    label = gui.page.locator(f'label[for="{node.get_attribute("id")}"]').inner_text()
    assert (label, factor["unit"]) == ("Fin AR factor (blank: default) [–]", "-")
    # the hull's length and diameter are declared fields too: their units are the declarations'
    declared = {f["path"]: f["unit"] for f in api.design_fields()}
    for label in ("Length L", "Diameter D"):
        shown_label = gui.page.locator("#hull-fields label", has_text=label).first.inner_text()
        path = "hull.length_m" if label == "Length L" else "hull.diameter_m"
        assert shown_label == f"{label} [{declared[path]}]" == f"{label} [m]", shown_label
    assert not gui.page_errors, gui.page_errors


def test_a_negative_length_is_shown_next_to_the_length_field(gui: Page) -> None:
    gui.fill("design:hull.length_m", -1)
    error = gui.field("design:hull.length_m").locator("xpath=..").locator(".field-error")
    error.wait_for(state="visible")
    assert "hull.length_m" in error.inner_text() and "> 0" in error.inner_text()
    assert gui.field("design:hull.length_m").get_attribute("aria-invalid") == "true"
    gui.fill("design:hull.length_m", 1.6)
    error.wait_for(state="hidden")
    assert not gui.page_errors, gui.page_errors


def test_a_saved_design_is_in_the_list_and_opens_again(gui: Page) -> None:
    name = f"saved-{uuid.uuid4().hex[:8]}"
    gui.fill("design:name", name)
    gui.fill("design:hull.diameter_m", 0.2)
    gui.page.click("#save")
    gui.page.wait_for_selector("#design-state:has-text('version 1')")
    gui.fill("design:mass.mass_kg", 38)
    gui.page.click("#save")  # a new version, with If-Match
    gui.page.wait_for_selector("#design-state:has-text('version 2')")
    gui.page.click('.tab[data-tab="library"]')
    row = gui.page.locator("#design-list tr", has_text=name)
    row.wait_for()
    assert row.locator("td").nth(2).inner_text() == "2"
    gui.page.click('.tab[data-tab="design"]')
    gui.page.click("#reset-fig5")
    gui.page.click('.tab[data-tab="library"]')
    row.get_by_role("button", name=f"open {name}").click()
    gui.page.wait_for_selector("#tab-design:not([hidden])")
    assert gui.field("design:name").input_value() == name
    assert float(gui.field("design:hull.diameter_m").input_value()) == 0.2
    assert not gui.page_errors and not gui.console_errors, (gui.page_errors, gui.console_errors)


def test_the_derivatives_tab_downloads_the_design_for_gz_sim(gui: Page) -> None:
    gui.page.click('.tab[data-tab="derivatives"]')
    gui.page.wait_for_selector("#deriv-export-target option", state="attached")
    names = gui.page.locator("#deriv-export-target option").evaluate_all("os => os.map(o => o.value)")
    assert names == [t["name"] for t in api.export_targets()]  # the menu is the core's registry
    gui.page.select_option("#deriv-export-target", "gz-sim")
    with gui.page.expect_download(timeout=TIMEOUT_MS) as done:
        gui.page.click("#deriv-export")
    download = done.value
    assert download.suggested_filename == f"{gui.field('design:name').input_value()}.sdf"
    text = Path(download.path()).read_text()
    assert text.startswith('<?xml version="1.0"?>') and "export for gz-sim" in text
    assert "<fluid_added_mass>" in text
    gui.page.select_option("#deriv-export-target", "mss")  # a target that names its file itself
    with gui.page.expect_download(timeout=TIMEOUT_MS) as done:
        gui.page.click("#deriv-export")
    assert done.value.suggested_filename == f"{function_name(gui.field('design:name').input_value())}.m"
    assert not gui.page_errors and not gui.console_errors, (gui.page_errors, gui.console_errors)


def test_the_page_has_no_console_errors_at_any_width(browser: Any, server: Server) -> None:
    for width, height in ((1280, 800), (390, 844)):
        page = Page(browser, server.url, width, height)
        page.page.wait_for_selector("#stability-table tr")
        page.page.click('.tab[data-tab="derivatives"]')
        page.page.wait_for_selector("#deriv-table tbody tr")
        assert page.page.locator("#deriv-table tbody tr").count() > 30
        page.page.click('.tab[data-tab="library"]')
        page.page.wait_for_selector("#design-list tbody tr")
        page.page.click('.tab[data-tab="studies"]')
        page.page.wait_for_selector("#study-list tbody tr")
        for kind in ("sweep", "sensitivity", "comparison", "optimization"):
            page.page.check(f"#kind-{kind}")
            page.page.wait_for_selector(f"#{kind}-form:not([hidden]) #{kind}-run")
            if width < 500:
                overflow = page.page.evaluate("document.documentElement.scrollWidth - window.innerWidth")
                assert overflow <= 1, f"the {kind} builder is {overflow} px wider than a {width} px screen"
        page.page.click('.tab[data-tab="design"]')
        if width < 500:
            screenshot(page.page, "input-page-narrow")
            overflow = page.page.evaluate("document.documentElement.scrollWidth - window.innerWidth")
            assert overflow <= 1, f"the page is {overflow} px wider than a {width} px screen"
        assert not page.page_errors and not page.console_errors, (page.page_errors, page.console_errors)
        page.close()


def test_with_api_keys_the_page_asks_for_the_key_once(
    browser: Any, tmp_path_factory: pytest.TempPathFactory
) -> None:
    data_dir = tmp_path_factory.mktemp("gui-keys")
    key = make_key(data_dir, "gui")
    with running(data_dir, AUVSIM_WORKERS="0") as srv:
        context = browser.new_context()
        page = context.new_page()
        page.set_default_timeout(TIMEOUT_MS)
        page.goto(srv.url)
        page.wait_for_selector("#key-dialog[open]")
        page.fill("#key-input", key)
        page.click("#key-form button[type=submit]")
        page.wait_for_selector("#geometry-table tr")
        page.reload()  # kept for the tab: no second prompt
        page.wait_for_selector("#geometry-table tr")
        assert page.locator("#key-dialog[open]").count() == 0
        context.close()


def test_two_finished_jobs_compare_on_the_same_axes(gui: Page, server: Server) -> None:
    ids = []
    with server.client() as client:
        for name in ("helical", "turning"):
            scenario = library.load("scenarios", name)
            scenario["design"] = library.load("designs", "fig5-myring")
            scenario["duration_s"] = 75.0
            made = client.post("/jobs", json={"scenario": scenario})
            assert made.status_code == 202, made.text
            ids.append(made.json()["id"])
        for job_id in ids:
            assert wait_final(client, job_id)["status"] == "succeeded"
    gui.page.click('.tab[data-tab="library"]')
    row = gui.page.locator(f'#job-list tr[data-job="{ids[0]}"]')
    row.get_by_role("button", name="open results").click()
    gui.page.wait_for_selector(RESULT_SHOWN)
    gui.page.wait_for_selector("#view3d[data-points]")
    screenshot(gui.page, "result-helix")
    gui.page.click('.tab[data-tab="library"]')
    for job_id in ids:
        gui.page.locator(f'#job-list tr[data-job="{job_id}"] input.pick').check()
    gui.page.click("#compare")
    gui.page.wait_for_selector("#result-title:has-text('Comparison of 2 runs')")
    gui.page.wait_for_function("document.querySelectorAll('#charts .chart[data-points]').length === 4")
    assert gui.page.locator("#metrics-table thead th").count() == 4  # metric, unit, two runs
    legend = gui.page.locator("#charts .chart").first.locator(".u-legend").inner_text()
    assert ids[0][:6] in legend and ids[1][:6] in legend
    screenshot(gui.page, "compare-page")
    assert not gui.page_errors and not gui.console_errors, (gui.page_errors, gui.console_errors)


def test_a_lost_connection_is_announced_and_recovers(
    browser: Any, tmp_path_factory: pytest.TempPathFactory
) -> None:
    data_dir = tmp_path_factory.mktemp("gui-lost")
    first = start_server(data_dir, AUVSIM_WORKERS="0")
    page = Page(browser, first.url)
    try:
        first.stop()
        page.fill("design:hull.length_m", 1.7)
        page.page.wait_for_selector("#connection:not([hidden])")
        assert "lost" in page.page.inner_text("#connection")
        second = start_server(data_dir, port=first.port, AUVSIM_WORKERS="0")
        try:
            page.page.wait_for_selector("#connection[hidden]", state="attached")
            page.page.wait_for_function(
                "document.querySelector('#geometry-table').textContent.includes('Volume')"
            )
            page.fill("design:hull.length_m", 1.6)
            page.page.wait_for_selector("#stability-table tr")
            assert not page.page_errors, page.page_errors
        finally:
            second.stop()
    finally:
        page.close()
        first.stop()


def test_a_running_job_is_cancelled_from_the_page(gui: Page) -> None:
    gui.field("scenario:maneuver.type").select_option("straight")
    gui.fill("scenario:duration_s", 20000)  # 2,000,000 steps: a minute of work, time to cancel
    gui.fill("scenario:output_every", 100)
    gui.page.click("#run")
    gui.page.wait_for_selector("#cancel:not([hidden])")
    gui.page.wait_for_selector("#run-status:has-text('running')")
    gui.page.click("#cancel")
    gui.page.wait_for_function(
        "/cancelled|succeeded|failed/.test(document.querySelector('#run-status').textContent)",
        timeout=RUN_TIMEOUT_MS,
    )
    assert "cancelled" in gui.page.inner_text("#run-status")
    assert gui.page.locator("#cancel").is_hidden()
    assert gui.page.locator("#tab-design").is_visible()
    assert not gui.page_errors and not gui.console_errors, (gui.page_errors, gui.console_errors)
