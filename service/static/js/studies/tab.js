// The Studies tab: sweeps, sensitivities, comparisons and optimisations of the design and scenario
// of the form as typed (POST /sweeps, /sensitivities, /comparisons, /optimizations), each followed
// by its events with a progress bar and a Cancel button, then shown: a sweep's metric against an
// axis and its map over a two-axis grid, a sensitivity's tornado, a comparison overlaid in the
// result view, an optimisation's history and best design; the results table to download.

import { api, explain } from "../api.js";
import { $, banner, fillSelect } from "../dom.js";
import { catalog } from "../form/catalog.js";
import { markInvalid } from "../form/errors.js";
import { refreshFields } from "./fields.js";
import { refreshDesigns, refreshList } from "./list.js";
import { showOptimization } from "./optimization.js";
import { list, number, pathRow, readAxis, sweepCount } from "./rows.js";
import { named, onSubmit, runBar } from "./run.js";
import { drawTornadoNow } from "./sensitivity.js";
import { FAMILIES, learnMetrics, page, state } from "./state.js";
import { drawSweep } from "./sweep.js";
import { selectKind, selectedKind } from "./views.js";

// Called when the tab is shown: the fields of the form as they are now, the saved designs, the list.
export function studiesShown() {
  refreshFields();
  sweepCount();
  refreshDesigns();
  refreshList();
}

export function initStudies(given) {
  Object.assign(page, given);
  for (const kind of Object.keys(FAMILIES)) runBar(kind);
  for (const r of document.querySelectorAll('input[name="study-kind"]')) r.addEventListener("change", () => selectKind(selectedKind()));
  refreshFields();
  const axes = $("#sweep-axes");
  $("#add-axis").addEventListener("click", () => pathRow(axes, "axis", sweepCount));
  pathRow(axes, "axis", sweepCount, state.fields.some((f) => f.path === "maneuver.rudder_deg") ? "maneuver.rudder_deg" : undefined);
  const modes = catalog.sweepModes; // the core's, its default first
  fillSelect($("#sweep-mode"), modes.map((m) => m.name), modes[0].name, (name) => `${name}: ${modes.find((m) => m.name === name).description}`);
  for (const id of ["#sweep-mode", "#sweep-samples"]) $(id).addEventListener("input", sweepCount);
  const variables = $("#opt-variables");
  $("#add-variable").addEventListener("click", () => pathRow(variables, "variable", () => {}));
  pathRow(variables, "variable", () => {}, state.fields.some((f) => f.path === "design.fins.rudder.area_m2") ? "design.fins.rudder.area_m2" : undefined);
  $("#sweep-metric").addEventListener("change", drawSweep);
  $("#sweep-x").addEventListener("change", drawSweep);
  $("#tornado-metric").addEventListener("change", drawTornadoNow);
  $("#cmp-refresh").addEventListener("click", refreshDesigns);
  $("#cmp-show").addEventListener("click", () => state.comparison && page.showRuns(state.comparison.runs, state.comparison.heading, state.comparison.id));
  const cmpUncertainty = page.uncertainty.bar($("#cmp-unc-run"), "cmp-unc");
  $("#refresh-studies").addEventListener("click", refreshList);
  $("#opt-open").addEventListener("click", () => state.optimization?.out?.best && page.openDesign(state.optimization.out.best.design));
  $("#opt-save").addEventListener("click", async () => {
    const o = state.optimization;
    try {
      const saved = await api.post(`/optimizations/${o.id}/save-design`, {});
      $("#optimization-note").textContent = `Saved the best design as “${saved.name}” (${saved.id.slice(0, 8)}, version ${saved.version}).`;
    } catch (err) {
      banner($("#study-error"), explain(err));
    }
  });
  window.addEventListener("resize", () => {
    clearTimeout(state.resize);
    state.resize = setTimeout(() => {
      if ($("#tab-studies").hidden) return;
      if (state.sweep && !$("#sweep-view").hidden) drawSweep();
      if (state.tornado && !$("#sensitivity-view").hidden) drawTornadoNow();
      if (state.optimization?.out && !$("#optimization-view").hidden) showOptimization(state.optimization.summary);
    }, 250);
  });

  onSubmit("sweep", (scenario) => {
    const mode = $("#sweep-mode").value;
    const body = { scenario, axes: [...axes.querySelectorAll(".path-row")].map((r) => readAxis(r, mode)), mode };
    if (mode === "lhs") Object.assign(body, { samples: number($("#sweep-samples")), seed: number($("#sweep-seed")) });
    return named(body, $("#sweep-name"));
  });
  onSubmit("sensitivity", (scenario) => {
    const parameters = [...document.querySelectorAll("#sens-params input:checked")].map((b) => b.value);
    const body = { scenario, parameters, step_percent: number($("#sens-step")) };
    const metrics = list($("#sens-metrics").value);
    if (metrics.length) body.metrics = metrics;
    return named(body, $("#sens-name"));
  });
  onSubmit(
    "comparison",
    (scenario) => {
      const { design, ...rest } = scenario;
      const designs = [...document.querySelectorAll("#cmp-designs input:checked")].map((b) => (b.value ? { design_id: b.value } : design));
      return named({ scenario: rest, designs }, $("#cmp-name"));
    },
    // with uncertainty, its study first (one refused runs nothing): the same designs (the saved
    // ones' documents) on the same samples, followed once the comparison is made
    async (body) => {
      if (!$("#cmp-uncertainty").checked) return null;
      const samples = $("#cmp-unc-samples");
      let designs;
      let study;
      try {
        designs = await Promise.all(body.designs.map(async (d) => (d.design_id ? (await api.get(`/designs/${d.design_id}`)).document : d)));
        study = await page.uncertainty.submit(cmpUncertainty, { designs, scenario: body.scenario, samples: Number(samples.value) });
      } catch (err) {
        if (err.field === "samples") markInvalid(samples, err.message);
        banner($("#study-error"), explain(err));
        return false;
      }
      const keys = designs.map((d) => JSON.stringify(d));
      return (comparison) => page.uncertainty.follow(cmpUncertainty, study, comparison.id, keys, (err) => banner($("#study-error"), explain(err)));
    },
  );
  onSubmit("optimization", (scenario) => {
    const chosen = [...variables.querySelectorAll(".path-row")].map((r) => ({
      path: r.querySelector(".row-path").value,
      lower: number(r.querySelector(".var-lower")),
      upper: number(r.querySelector(".var-upper")),
    }));
    return named(
      {
        scenario,
        variables: chosen,
        objective: { metric: $("#opt-metric").value.trim(), sense: $("#opt-sense").value },
        constraints: $("#opt-stable").checked ? [{ kind: "stable" }] : [],
        max_evaluations: number($("#opt-max")),
        popsize: number($("#opt-pop")),
        seed: number($("#opt-seed")),
      },
      $("#opt-name"),
    );
  });
  learnMetrics([]);
}
