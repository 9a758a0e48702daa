// The page: tabs, the live preview (POST /geometry, /stability, /derivatives), RUN (POST /jobs and
// its events), the result view (/jobs/{id}/plot-data, /metrics), the team's designs and jobs; the
// Studies tab is studies.js.

import { ApiError, ConnectionLost, api, download, explain, followEvents, on, setApiKey } from "./api.js";
import {
  FIG5_DESIGN,
  MANEUVER_DURATION,
  TURNING_SCENARIO,
  banner,
  buildForm,
  clearErrors,
  el,
  fillDesign,
  fillScenario,
  fmt,
  problemPath,
  readDesign,
  readScenario,
  showError,
} from "./form.js";
import { drawHull } from "./hull.js";
import { PathView3D, drawPlan, drawTimeSeries } from "./plots.js";
import { initStudies, studiesShown } from "./studies.js";

const $ = (sel) => document.querySelector(sel);
const form = $("#design-form");
const state = { families: [], design: null, job: null, follow: null, charts: [], runs: [], runsTitle: null, view3d: null, derivatives: null };
window.auvsim = state; // for the browser tests and the curious

// ---- messages ---------------------------------------------------------------------------


// An error from the API beside the field it names; otherwise in ``fallback``.
function report(err, context, fallback) {
  if (err instanceof ConnectionLost) return; // the connection banner says it
  const path = err instanceof ApiError ? problemPath(err.field, context) : err.field;
  if (path && showError(form, path, err.message)) {
    banner(fallback, `${explain(err)} (see the field marked in red)`);
    return;
  }
  banner(fallback, explain(err));
}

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

// ---- tabs ---------------------------------------------------------------------------------

function showTab(name) {
  for (const b of document.querySelectorAll(".tab")) {
    if (b.dataset.tab === name) b.setAttribute("aria-current", "page");
    else b.removeAttribute("aria-current");
  }
  for (const p of document.querySelectorAll(".tab-panel")) p.hidden = p.id !== `tab-${name}`;
  window.scrollTo(0, 0); // a new view starts at its top (RUN is at the bottom of the form)
  if (name === "library") refreshLibrary();
  if (name === "derivatives") refreshDerivatives();
  if (name === "results" && state.runs.length) drawRuns();
  if (name === "studies") studiesShown();
}
for (const b of document.querySelectorAll(".tab")) b.addEventListener("click", () => showTab(b.dataset.tab));

// ---- the form and its live preview ------------------------------------------------------------

function syncVisibility() {
  const family = form.querySelector('[data-path="design:hull.family"]').value;
  for (const box of form.querySelectorAll("[data-family]")) box.hidden = box.dataset.family !== family;
  const kind = form.querySelector('[data-path="scenario:maneuver.type"]').value;
  for (const box of form.querySelectorAll("[data-maneuver]")) box.hidden = box.dataset.maneuver !== kind;
  const imported = $("#hydro-imported").checked;
  $("#override-fields").hidden = !imported;
  const profile = form.querySelector('[data-path="scenario:current.mode"]').value === "profile";
  for (const p of ["speed_m_s", "direction_deg"]) form.querySelector(`[data-path="scenario:current.${p}"]`).closest(".field").hidden = profile;
  form.querySelector('[data-path="scenario:current.profile"]').closest(".field").hidden = !profile;
  for (const key of ["rudder", "stern_plane"]) {
    const on = form.querySelector(`[data-path="design:fins.${key}.present"]`).checked;
    for (const n of form.querySelectorAll(`[data-path^="design:fins.${key}."]:not([type=checkbox])`)) n.disabled = !on;
  }
}

let timer = null;
let generation = 0;
function schedulePreview() {
  clearTimeout(timer);
  timer = setTimeout(refreshPreview, 300);
}

function designOrError() {
  try {
    return readDesign(form, state.families);
  } catch (err) {
    showError(form, err.field || "design:name", err.message);
    return null;
  }
}

async function refreshPreview() {
  const mine = ++generation;
  clearErrors(form, "design");
  banner($("#form-error"), "");
  banner($("#geometry-error"), "");
  const design = designOrError();
  if (!design) return;
  try {
    const geometry = await api.post("/geometry", design, { query: { points: 241 } });
    if (mine !== generation) return;
    drawHull($("#hull-side"), $("#hull-section"), geometry, design);
    geometryTable(geometry, design);
  } catch (err) {
    if (mine !== generation) return;
    report(err, "design", $("#geometry-error"));
    return;
  }
  try {
    const stability = await api.post("/stability", design, { query: { speed_m_s: design.speed_m_s || 1 } });
    if (mine === generation) stabilityTable(stability);
  } catch (err) {
    if (mine !== generation) return;
    $("#stability-table").replaceChildren(el("tr", {}, el("td", { text: explain(err) })));
    if (err instanceof ApiError && err.status === 422) report(err, "design", $("#form-error"));
  }
  state.derivatives = null;
  if (!$("#tab-derivatives").hidden) refreshDerivatives();
}


function rows(table, entries) {
  table.replaceChildren(
    ...entries.map(([k, v, unit]) => el("tr", {}, el("th", { scope: "row", text: k }), el("td", { text: fmt(v) }), el("td", { class: "unit", text: unit || "" }))),
  );
}

function geometryTable(g, design) {
  const rho = design.fluid?.density_kg_m3 || 1026;
  rows($("#geometry-table"), [
    ["Volume ∇", g.volume_m3, "m³"],
    ["Wetted area", g.wetted_area_m2, "m²"],
    ["CB from nose", g.cb_from_nose_m, "m"],
    ["L/D", g.length_to_diameter, "–"],
    ["Neutral-buoyancy mass ρ∇", rho * g.volume_m3, "kg"],
    ["Prismatic coefficient", g.prismatic_coefficient, "–"],
    ["Block coefficient", g.block_coefficient, "–"],
    ["Frontal area", g.frontal_area_m2, "m²"],
  ]);
}

function stabilityTable(s) {
  const t = $("#stability-table");
  t.replaceChildren();
  for (const [plane, title] of [["horizontal", "Sway–yaw"], ["vertical", "Heave–pitch"]]) {
    const p = s[plane];
    const roots = p.eigenvalues.map((e) => (Math.abs(e.im) > 1e-9 ? `${fmt(e.re, 3)} ± ${fmt(Math.abs(e.im), 3)}i` : fmt(e.re, 3)));
    const uniq = [...new Set(roots)];
    t.append(
      el("tr", { class: p.stable ? "ok" : "bad" }, el("th", { scope: "row", text: title }), el("td", { colspan: 2, text: p.verdict })),
      el("tr", {}, el("th", { scope: "row", text: "eigenvalues" }), el("td", { text: uniq.join(", ") }), el("td", { class: "unit", text: "1/s" })),
    );
  }
  t.append(el("tr", {}, el("td", { colspan: 3, class: "note", text: `at ${fmt(s.speed_m_s)} m/s; ${s.vertical.reason}` })));
}

// ---- derivatives ----------------------------------------------------------------------------

async function refreshDerivatives() {
  banner($("#deriv-error"), "");
  const design = designOrError();
  if (!design) return;
  try {
    const d = state.derivatives || (await api.post("/derivatives", design));
    state.derivatives = d;
    derivativeTable(d);
  } catch (err) {
    report(err, "design", $("#deriv-error"));
  }
}

function derivativeTable(d) {
  const withParts = $("#show-components").checked;
  const withPrime = $("#show-prime").checked;
  const parts = Object.keys(d.components || {});
  const head = ["Derivative", "Value", "Unit"];
  if (withPrime) head.push("Prime", "Scaling");
  if (withParts) head.push(...parts);
  const table = $("#deriv-table");
  table.replaceChildren(el("thead", {}, el("tr", {}, ...head.map((h) => el("th", { scope: "col", text: h })))));
  const body = el("tbody");
  for (const [name, value] of Object.entries(d.derivatives)) {
    const given = d.user_given.includes(name);
    const cells = [el("th", { scope: "row", text: given ? `${name} (user)` : name }), el("td", { text: fmt(value, 5) }), el("td", { class: "unit", text: d.units[name] || "" })];
    if (withPrime) cells.push(el("td", { text: fmt(d.nondimensional?.[name], 4) }), el("td", { class: "unit", text: d.nondimensional_scaling?.[name] || "" }));
    if (withParts) for (const p of parts) cells.push(el("td", { text: fmt(d.components[p]?.[name], 4) }));
    body.append(el("tr", { class: given ? "given" : "" }, ...cells));
  }
  table.append(body);
  $("#deriv-note").textContent = `${d.design}: method ${d.method}, at ${fmt(d.speed_m_s)} m/s. ${d.sign_convention}`;
}
$("#show-components").addEventListener("change", () => state.derivatives && derivativeTable(state.derivatives));
$("#show-prime").addEventListener("change", () => state.derivatives && derivativeTable(state.derivatives));
for (const format of ["txt", "csv"]) {
  $(`#deriv-${format}`).addEventListener("click", async () => {
    const design = designOrError();
    if (!design) return;
    try {
      await download("POST", "/derivatives", design, `${design.name}-derivatives.${format}`, { format });
    } catch (err) {
      report(err, "design", $("#deriv-error"));
    }
  });
}

// ---- RUN ------------------------------------------------------------------------------------

form.addEventListener("submit", async (e) => {
  e.preventDefault();
  clearErrors(form);
  banner($("#form-error"), "");
  const design = designOrError();
  if (!design) return;
  const scenario = { ...readScenario(form), design };
  $("#run").disabled = true;
  $("#run-status").textContent = "submitting…";
  try {
    const job = await api.post("/jobs", { scenario }, { headers: { "Idempotency-Key": crypto.randomUUID() } });
    state.job = job.id;
    follow(job.id);
  } catch (err) {
    $("#run").disabled = false;
    $("#run-status").textContent = "";
    report(err, "job", $("#form-error"));
  }
});

async function follow(jobId) {
  const controller = new AbortController();
  state.follow = controller;
  $("#cancel").hidden = false;
  $("#progress").hidden = false;
  try {
    const end = await followEvents(
      `/jobs/${jobId}/events`,
      (kind, s) => {
        $("#progress").value = s.progress;
        $("#run-status").textContent = `job ${jobId.slice(0, 8)}: ${s.status} ${Math.round(100 * s.progress)} %`;
      },
      controller.signal,
    );
    if (end.status === "succeeded") {
      $("#run-status").textContent = `job ${jobId.slice(0, 8)} succeeded in ${fmt(end.run_s, 3)} s`;
      await openJob(jobId);
    } else if (end.status === "failed") {
      const err = new ApiError(end.error || { detail: "failed" }, 422);
      $("#run-status").textContent = "the run failed";
      report(err, "job", $("#form-error"));
    } else {
      $("#run-status").textContent = `job ${jobId.slice(0, 8)} ${end.status}`;
    }
  } catch (err) {
    if (!controller.signal.aborted) report(err, "job", $("#form-error"));
  } finally {
    state.follow = null;
    $("#run").disabled = false;
    $("#cancel").hidden = true;
    $("#progress").hidden = true;
  }
}

$("#cancel").addEventListener("click", async () => {
  if (!state.job) return;
  try {
    await api.post(`/jobs/${state.job}/cancel`);
    $("#run-status").textContent = "cancelling…";
  } catch (err) {
    banner($("#form-error"), explain(err));
  }
});

// ---- results --------------------------------------------------------------------------------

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

// Runs of another origin (a comparison study's designs) in the result view: {id, label, data,
// metrics, scenario} each.
function showRuns(runs, title) {
  state.runs = runs;
  state.runsTitle = title;
  showTab("results");
}

async function openJob(jobId) {
  try {
    state.runs = [await loadRun(jobId)];
    state.runsTitle = null;
    showTab("results");
  } catch (err) {
    banner($("#global-error"), explain(err));
  }
}

async function compareJobs(ids) {
  try {
    state.runs = await Promise.all(ids.map(loadRun));
    state.runsTitle = null;
    showTab("results");
  } catch (err) {
    banner($("#global-error"), explain(err));
  }
}

function drawRuns() {
  const runs = state.runs;
  $("#result-empty").hidden = runs.length > 0;
  $("#result-body").hidden = runs.length === 0;
  $("#result-title").textContent = state.runsTitle || (runs.length > 1 ? `Comparison of ${runs.length} runs` : `Results: ${runs[0].label}`);
  for (const f of ["txt", "csv", "json"]) $(`#dl-${f}`).disabled = runs.length !== 1 || !runs[0].job;
  $("#result-summary").replaceChildren(...runs.map((r) => el("li", { text: `${r.label}: ${describe(r.scenario)}` })));
  requestAnimationFrame(() => {
    drawPlan($("#plan"), runs);
    state.view3d ||= new PathView3D($("#view3d"));
    state.view3d.show(runs);
    state.charts = drawTimeSeries($("#charts"), runs, state.charts);
  });
  metricsTable(runs);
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
  const current = c.profile ? `current profile of ${c.profile.length} points` : `current ${c.speed_m_s ?? 0} m/s towards ${c.direction_deg ?? 0}°`;
  return `${type} (${settings}); ${d.hull?.family} hull ${d.hull?.length_m} m × ${d.hull?.diameter_m} m, ${d.mass?.mass_kg ?? "neutral"} kg, method ${d.method || "seed"}; ${sc.speed_m_s ?? d.speed_m_s ?? 1} m/s, ${sc.duration_s} s at dt ${sc.dt_s} s; ${current}`;
}

const UNITS = [
  ["_deg_s", "deg/s"], ["_m_s", "m/s"], ["_m_per_10s", "m per 10 s"], ["_L_per_10s", "L per 10 s"], ["_deg", "deg"], ["_rpm", "rpm"],
  ["_m2", "m²"], ["_kg", "kg"], ["_m", "m"], ["_s", "s"], ["_L", "hull lengths"], ["_n", "N"], ["_fraction", "–"], ["_percent", "%"],
];
function metricUnit(name) {
  for (const [suffix, unit] of UNITS) if (name.endsWith(suffix)) return [name.slice(0, -suffix.length), unit];
  return [name, "–"];
}

function metricsTable(runs) {
  const names = [];
  for (const r of runs) for (const k of Object.keys(r.metrics)) if (!["maneuver", "undefined"].includes(k) && !names.includes(k)) names.push(k);
  const head = el("tr", {}, el("th", { scope: "col", text: "Metric" }), el("th", { scope: "col", text: "Unit" }), ...runs.map((r) => el("th", { scope: "col", text: r.label })));
  const body = el("tbody");
  for (const name of names) {
    const [label, unit] = metricUnit(name);
    const cells = runs.map((r) => {
      const v = r.metrics[name];
      if (v === null || v === undefined) {
        const why = r.metrics.undefined?.[name];
        return el("td", { class: "undefined", text: why ? `undefined: ${why}` : "–" });
      }
      return el("td", { text: Array.isArray(v) ? v.map((x) => fmt(x)).join(", ") : fmt(v, 5) });
    });
    body.append(el("tr", { "data-metric": name }, el("th", { scope: "row", text: label.replaceAll("_", " ") }), el("td", { class: "unit", text: unit }), ...cells));
  }
  $("#metrics-table").replaceChildren(el("thead", {}, head), body);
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
  state.resize = setTimeout(() => !$("#tab-results").hidden && state.runs.length && drawRuns(), 250);
});

// ---- the team's designs and jobs -----------------------------------------------------------------

function setDesignState() {
  $("#design-state").textContent = state.design ? `saved as ${state.design.id.slice(0, 8)}, version ${state.design.version}` : "new design, not saved";
}

async function save(asNew) {
  clearErrors(form, "design");
  banner($("#form-error"), "");
  const design = designOrError();
  if (!design) return;
  try {
    let saved;
    if (state.design && !asNew) {
      saved = await api.put(`/designs/${state.design.id}`, design, { headers: { "If-Match": state.design.etag } });
    } else {
      saved = await api.post("/designs", design);
    }
    state.design = { id: saved.id, etag: saved.etag, version: saved.version };
    setDesignState();
    $("#run-status").textContent = `saved “${saved.name}” (version ${saved.version})`;
  } catch (err) {
    if (err instanceof ApiError && err.status === 412) {
      banner($("#form-error"), "Someone saved this design since you opened it: open it again from the list, or Save as new.");
      return;
    }
    report(err, "design", $("#form-error"));
  }
}
$("#save").addEventListener("click", () => save(false));
$("#save-as").addEventListener("click", () => save(true));
$("#reset-fig5").addEventListener("click", () => {
  fillDesign(form, FIG5_DESIGN, state.families);
  fillScenario(form, TURNING_SCENARIO);
  state.design = null;
  setDesignState();
  syncVisibility();
  schedulePreview();
});

async function openDesign(id) {
  try {
    const d = await api.get(`/designs/${id}`);
    showDesign(d.document, { id: d.id, etag: d.etag, version: d.version });
  } catch (err) {
    banner($("#global-error"), explain(err));
  }
}

// A design document in the form (``saved``: its stored id, etag and version; null: a new design).
function showDesign(doc, saved) {
  fillDesign(form, doc, state.families);
  state.design = saved;
  setDesignState();
  syncVisibility();
  showTab("design");
  refreshPreview();
}

async function deleteDesign(summary) {
  if (!window.confirm(`Delete the design “${summary.name}”?`)) return;
  try {
    await api.del(`/designs/${summary.id}`, { headers: { "If-Match": summary.etag } });
    if (state.design?.id === summary.id) {
      state.design = null;
      setDesignState();
    }
    refreshLibrary();
  } catch (err) {
    banner($("#global-error"), explain(err));
  }
}

const when = (iso) => (iso ? new Date(iso).toLocaleString() : "–");
function button(text, handler, label) {
  const b = el("button", { type: "button", text, "aria-label": label });
  b.addEventListener("click", handler);
  return b;
}

async function refreshLibrary() {
  banner($("#global-error"), "");
  try {
    const [designs, jobs] = await Promise.all([api.get("/designs", { query: { limit: 200 } }), api.get("/jobs", { query: { limit: 30 } })]);
    const dl = $("#design-list");
    dl.replaceChildren(el("thead", {}, el("tr", {}, ...["Name", "Hull", "Version", "Updated", ""].map((h) => el("th", { scope: "col", text: h })))));
    const db = el("tbody");
    for (const d of designs.items) {
      db.append(
        el("tr", { "data-design": d.id },
          el("td", { text: d.name }), el("td", { text: d.hull_family }), el("td", { text: String(d.version) }), el("td", { text: when(d.updated_at) }),
          el("td", { class: "actions" }, button("Open", () => openDesign(d.id), `open ${d.name}`), button("Delete", () => deleteDesign(d), `delete ${d.name}`))),
      );
    }
    if (!designs.items.length) db.append(el("tr", {}, el("td", { colspan: 5, class: "note", text: "No designs saved yet." })));
    dl.append(db);
    const jl = $("#job-list");
    jl.replaceChildren(el("thead", {}, el("tr", {}, ...["Compare", "Job", "Maneuver", "Status", "Created", "Run [s]", ""].map((h) => el("th", { scope: "col", text: h })))));
    const jb = el("tbody");
    for (const j of jobs.items) {
      const done = j.status === "succeeded";
      const box = el("input", { type: "checkbox", class: "pick", value: j.id, disabled: !done, "aria-label": `compare job ${j.id.slice(0, 8)}` });
      box.addEventListener("change", updateCompare);
      jb.append(
        el("tr", { "data-job": j.id },
          el("td", {}, box), el("td", { text: j.id.slice(0, 8) }), el("td", { text: j.maneuver }),
          el("td", { class: `status ${j.status}`, text: j.status === "running" ? `running ${Math.round(100 * j.progress)} %` : j.status, title: j.error?.detail || "" }),
          el("td", { text: when(j.created_at) }), el("td", { text: fmt(j.run_s, 3) }),
          el("td", { class: "actions" }, done ? button("Open results", () => openJob(j.id), `open results of job ${j.id.slice(0, 8)}`) : null)),
      );
    }
    if (!jobs.items.length) jb.append(el("tr", {}, el("td", { colspan: 7, class: "note", text: "No jobs yet." })));
    jl.append(jb);
    updateCompare();
  } catch (err) {
    banner($("#global-error"), explain(err));
  }
}
function updateCompare() {
  $("#compare").disabled = document.querySelectorAll(".pick:checked").length < 2;
}
$("#compare").addEventListener("click", () => compareJobs([...document.querySelectorAll(".pick:checked")].map((b) => b.value)));
$("#refresh-library").addEventListener("click", refreshLibrary);

// ---- start ------------------------------------------------------------------------------------

let built = false;
async function start() {
  try {
    state.families = await api.get("/catalog/hull-families");
  } catch (err) {
    if (!(err instanceof ApiError && err.status === 401)) banner($("#global-error"), `${explain(err)} — reload the page when the service is back.`);
    return;
  }
  banner($("#global-error"), "");
  if (!built) {
    built = true;
    buildForm(form, state.families);
    fillDesign(form, FIG5_DESIGN, state.families);
    fillScenario(form, TURNING_SCENARIO);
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
    });
    form.addEventListener("input", (e) => {
      if (e.target.dataset.path?.startsWith("design:") || e.target.name === "hydro-source") schedulePreview();
      syncVisibility();
    });
    form.addEventListener("change", (e) => {
      if (e.target.dataset.path === "scenario:maneuver.type") {
        const d = form.querySelector('[data-path="scenario:duration_s"]');
        d.value = MANEUVER_DURATION[e.target.value] ?? d.value;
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
