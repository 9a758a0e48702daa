// The Results tab: one or more runs (a job's, jobs compared, a comparison study's designs) in the
// plan view, the 3-D path and the time series overlaid, a line of each run's inputs, the metrics
// side by side, and a single job's trajectory to download.

import { api, download, explain } from "../api.js";
import { catalog, designField, designUnit, scenarioSetting, shownUnit } from "../form/catalog.js";
import { $, banner, el, fmt, headRow } from "../dom.js";
import { PathView3D, drawPlan, drawTimeSeries } from "../plots.js";
import { state } from "./state.js";
import { designLabels, designPart, drawUncertainty, intervalNode, shownUncertainty } from "./uncertainty.js";
import { onShown, showTab } from "./tabs.js";

async function loadRun(jobId) {
  const [job, data, metrics] = await Promise.all([
    api.get(`/jobs/${jobId}`),
    api.get(`/jobs/${jobId}/plot-data`),
    api.get(`/jobs/${jobId}/metrics`),
  ]);
  const scenario = await api.get(`/jobs/${jobId}/scenario`);
  const label = `${scenario.design?.name || "design"} · ${job.maneuver} · ${jobId.slice(0, 6)}`;
  return { id: jobId, label, job, data, metrics, scenario };
}

// Runs in the result view, {id, label, data, metrics, scenario} each (a job's also its ``job``),
// under ``title`` (null: "Results: …" or "Comparison of n runs"); ``owner`` names them for an
// uncertainty study started beside them (a job's id, a comparison's; by default their ids).
export function showRuns(runs, title, owner = runs.map((r) => r.id).join(" ")) {
  state.runs = runs;
  state.runsTitle = title;
  state.runsOwner = owner;
  showTab("results");
}

// The result view drawn again if it is shown (an uncertainty study's result has come).
export function redrawRuns() {
  if (!$("#tab-results").hidden && (state.runs.length || shownUncertainty())) drawRuns();
}

// Jobs' runs in the result view: one, or several compared.
export async function openJobs(ids) {
  try {
    showRuns(await Promise.all(ids.map(loadRun)), null);
  } catch (err) {
    banner($("#global-error"), explain(err));
  }
}

function drawRuns() {
  const runs = state.runs;
  const unc = shownUncertainty();
  $("#result-empty").hidden = runs.length > 0 || !!unc;
  $("#result-body").hidden = runs.length === 0 && !unc;
  $("#result-title").textContent = state.runsTitle || (runs.length > 1 ? `Comparison of ${runs.length} runs` : `Results: ${runs[0].label}`);
  for (const f of ["txt", "csv", "json"]) $(`#dl-${f}`).disabled = runs.length !== 1 || !runs[0].job;
  $("#result-summary").replaceChildren(...runs.map((r) => el("li", { text: `${r.label}: ${describe(r.scenario)}` })));
  $("#run-charts").hidden = runs.length === 0;
  $("#plan-caption").textContent = `Plan view (north up)${unc ? "; dotted: the median path of the uncertainty study, crosses: its 5–95 % bands of east y and north x" : ""}`;
  if (runs.length) {
    requestAnimationFrame(() => {
      drawPlan($("#plan"), runs, unc ? runs.map((_, i) => designPart(unc.result, i)?.fan ?? null) : []);
      state.view3d ||= new PathView3D($("#view3d"));
      state.view3d.show(runs);
      state.charts = drawTimeSeries($("#charts"), runs, state.charts);
    });
  }
  metricsTable(runs, unc);
  drawUncertainty(unc);
}

// One line for a run's inputs: the maneuver's settings, speed, duration, step, current.
function describe(sc) {
  const m = { ...(sc.maneuver || {}) };
  const type = m.type;
  delete m.type;
  const settings = Object.entries(m)
    .map(([k, v]) => `${k} ${Array.isArray(v) ? `${v.length} points` : typeof v === "object" ? JSON.stringify(v) : v}`)
    .join(", ");
  const d = sc.design || {};
  const c = sc.current || {};
  // what the document leaves out is the core's default, each unit the declared one (GET
  // /catalog/design-fields, /catalog/scenario-settings)
  const de = (path) => designUnit(`design:${path}`);
  const su = (name) => shownUnit(scenarioSetting(name).unit);
  const current = c.profile
    ? `current profile of ${c.profile.length} points`
    : `current ${c.speed_m_s ?? scenarioSetting("current.speed_m_s").default} ${su("current.speed_m_s")} towards ${c.direction_deg ?? scenarioSetting("current.direction_deg").default} ${su("current.direction_deg")}`;
  const hull = `${d.hull?.family} hull ${d.hull?.length_m} ${de("hull.length_m")} × ${d.hull?.diameter_m} ${de("hull.diameter_m")}`;
  const speed = `${sc.speed_m_s ?? d.speed_m_s ?? designField("speed_m_s").default} ${de("speed_m_s")}`;
  return `${type} (${settings}); ${hull}, ${d.mass?.mass_kg ?? "neutral"} ${de("mass.mass_kg")}, method ${d.method || designField("method").default}; ${speed}, ${sc.duration_s} ${su("duration_s")} at dt ${sc.dt_s} ${su("dt_s")}; ${current}`;
}

// A metric's label and unit as the core gives them (GET /catalog/maneuvers: each maneuver's
// metric_labels and metric_units); its name and "–" for a metric no maneuver lists.
function metricUnit(name) {
  const entry = catalog.maneuvers.find((m) => m.metric_units?.[name] !== undefined);
  return entry ? [entry.metric_labels[name], entry.metric_units[name]] : [name, "–"];
}

// The runs' metrics side by side; with an uncertainty study's result (``unc``), each design's
// interval under its run's value (a column per design when no run is shown), and the metrics the
// study alone has (the slowest roots) in rows of their own, with the study's units.
function metricsTable(runs, unc) {
  const r = unc?.result;
  const columns = runs.length ? runs.map((run) => run.label) : designLabels(r);
  const names = [];
  const add = (k) => !["maneuver", "undefined"].includes(k) && !names.includes(k) && names.push(k);
  for (const run of runs) Object.keys(run.metrics).forEach(add);
  if (r) columns.forEach((_, i) => Object.keys(designPart(r, i)?.metrics || {}).forEach(add));
  const body = el("tbody");
  for (const name of names) {
    // a run's metric named as the runs name it; one the study alone has, by its full name
    const [label, guessed] = runs.some((run) => name in run.metrics) ? metricUnit(name) : [name, "–"];
    const unit = r?.units[name] ?? guessed; // the study's unit where it has the metric
    const cells = columns.map((_, i) => {
      const run = runs[i];
      const interval = r ? intervalNode(designPart(r, i)?.metrics[name], r.samples) : null;
      const v = run?.metrics[name];
      if (!run) return el("td", {}, interval);
      if (v === null || v === undefined) {
        const why = run.metrics.undefined?.[name];
        return el("td", { class: "undefined" }, why ? `undefined: ${why}` : "–", interval);
      }
      return el("td", {}, Array.isArray(v) ? v.map((x) => fmt(x)).join(", ") : fmt(v, 5), interval);
    });
    body.append(el("tr", { "data-metric": name }, el("th", { scope: "row", text: label }), el("td", { class: "unit", text: unit }), ...cells));
  }
  $("#metrics-table").replaceChildren(headRow(["Metric", "Unit", ...columns]), body);
}

for (const format of ["txt", "csv", "json"]) {
  $(`#dl-${format}`).addEventListener("click", async () => {
    const run = state.runs[0];
    if (!run) return;
    try {
      await download("GET", `/jobs/${run.id}/trajectory`, undefined, `job-${run.id}.${format}`, { format });
    } catch (err) {
      banner($("#global-error"), explain(err));
    }
  });
}
window.addEventListener("resize", () => {
  clearTimeout(state.resize);
  state.resize = setTimeout(redrawRuns, 250);
});
onShown("results", redrawRuns);
