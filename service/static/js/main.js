// The page: its parts (page/), the Studies tab (studies/), the connection banner, the dialog that
// asks for an API key, and the start (the hull families, then the form built and filled with the
// paper's Fig. 5 inputs).

import { ApiError, api, explain, on, setApiKey } from "./api.js";
import { $, banner } from "./dom.js";
import { buildForm } from "./form/build.js";
import { catalog, loadCatalog, maneuverEntry } from "./form/catalog.js";
import { fillDesign, fillScenario, readDesign, readScenario } from "./form/documents.js";
import { problemPath, showError } from "./form/errors.js";
import { showDesign } from "./page/designs.js";
import "./page/library.js";
import { refreshPreview, schedulePreview, syncVisibility } from "./page/preview.js";
import { showRuns } from "./page/results.js";
import { follow } from "./page/run.js";
import { form, state } from "./page/state.js";
import { followUncertainty, loadLimits, openUncertainty, submitUncertainty, uncertaintyBar } from "./page/uncertaintyrun.js";
import { onShown } from "./page/tabs.js";
import { initStudies, studiesShown } from "./studies/tab.js";

onShown("studies", studiesShown);

on("connection", (up) => {
  banner($("#connection"), up ? "" : "Connection to the service lost — retrying…");
  if (up) {
    refreshPreview();
    if (state.job && !state.follow) follow(state.job);
  }
});

on("key", (problem) => {
  const dialog = $("#key-dialog");
  if (!dialog.open) {
    banner($("#key-error"), problem?.detail && sessionStorage.getItem("auvsim.apiKey") ? problem.detail : "");
    dialog.showModal();
    $("#key-input").focus();
  }
});
$("#key-form").addEventListener("submit", () => {
  setApiKey($("#key-input").value.trim());
  start();
});

// ---- start ------------------------------------------------------------------------------------

let built = false;
async function start() {
  try {
    state.families = (await loadCatalog(api)).families;
  } catch (err) {
    if (!(err instanceof ApiError && err.status === 401)) banner($("#global-error"), `${explain(err)} — reload the page when the service is back.`);
    return;
  }
  banner($("#global-error"), "");
  if (!built) {
    built = true;
    buildForm(form, state.families, catalog.switches);
    fillDesign(form, catalog.design, state.families);
    fillScenario(form, catalog.scenario);
    syncVisibility();
    initStudies({
      form,
      readBase: () => ({ design: readDesign(form, state.families), scenario: readScenario(form) }),
      showRuns,
      openDesign: (doc) => showDesign(doc, null),
      markDesignField: (field, message) => {
        const path = problemPath(field, "job");
        if (path) showError(form, path, message);
      },
      uncertainty: { bar: uncertaintyBar, submit: submitUncertainty, follow: followUncertainty, open: openUncertainty },
    });
    loadLimits();
    form.addEventListener("input", (e) => {
      if (e.target.dataset.path?.startsWith("design:") || e.target.name === "hydro-source") schedulePreview();
      syncVisibility();
    });
    form.addEventListener("change", (e) => {
      if (e.target.dataset.path === "scenario:maneuver.type") {
        const d = form.querySelector('[data-path="scenario:duration_s"]');
        d.value = maneuverEntry(e.target.value)?.duration_s ?? d.value;
      }
      if (e.target.dataset.path === "design:hull.family") {
        // a family's own defaults for the hull parameters it has
        const fam = state.families.find((f) => f.name === e.target.value);
        for (const p of fam?.parameters || []) {
          const node = form.querySelector(`[data-path="design:hull.${fam.name}.${p.name}"]`);
          if (node && node.value === "") node.value = p.default;
        }
      }
      syncVisibility();
      schedulePreview();
    });
  }
  syncVisibility();
  refreshPreview();
}
start();
