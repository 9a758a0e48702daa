// The Studies tab: sweeps, sensitivities, comparisons and optimisations of the design and scenario
// of the form as typed (POST /sweeps, /sensitivities, /comparisons, /optimizations), each followed
// by its events with a progress bar and a Cancel button, then shown: a sweep's metric against an
// axis and its map over a two-axis grid, a sensitivity's tornado, a comparison overlaid in the
// result view, an optimisation's history and best design; the results table to download.

import { ApiError, ConnectionLost, api, download, explain, followEvents } from "./api.js";
import { banner, el, fmt } from "./form.js";
import { drawHeatMap, drawHistory, drawSweepLines, drawTornado } from "./studyplots.js";

const $ = (sel) => document.querySelector(sel);
const FAMILIES = {
  sweep: { path: "/sweeps", noun: "sweep", submit: "Run the sweep" },
  sensitivity: { path: "/sensitivities", noun: "sensitivity", submit: "Run the sensitivity" },
  comparison: { path: "/comparisons", noun: "comparison", submit: "Run the comparison" },
  optimization: { path: "/optimizations", noun: "optimisation", submit: "Run the optimisation" },
};
const REFRESH_MS = 1500; // partial views of a running study, at most this often
const state = { fields: [], names: {}, sweep: null, tornado: null, comparison: null, optimization: null, charts: {} };
let ctx = null; // what the page gives: { form, readBase, showRuns, openDesign, markDesignField }

// ---- the fields a study can vary: the numeric inputs of the form that are in use ---------------------

// The study path of a form input: design:X → design.X, scenario:maneuver.KIND.key → maneuver.key.
function studyPath(formPath) {
  const [doc, rest] = formPath.split(":");
  if (doc === "design") return `design.${rest}`;
  const m = rest.match(/^maneuver\.[a-z_]+\.(.+)$/);
  return m ? `maneuver.${m[1]}` : rest;
}

function inUse(node, form) {
  if (node.disabled || node.value.trim() === "" || !Number.isFinite(Number(node.value))) return false;
  for (let n = node; n && n !== form; n = n.parentElement) if (n.hidden) return false;
  return true;
}

function readFields(form) {
  const fields = [];
  for (const node of form.querySelectorAll('input[type="number"][data-path]')) {
    if (!inUse(node, form)) continue;
    const group = node.closest("fieldset")?.querySelector(":scope > legend")?.textContent || "";
    const label = form.querySelector(`label[for="${CSS.escape(node.id)}"]`)?.textContent || node.dataset.path;
    fields.push({ path: studyPath(node.dataset.path), group, label, value: Number(node.value) });
  }
  const count = {};
  for (const f of fields) count[f.label] = (count[f.label] || 0) + 1;
  for (const f of fields) f.name = count[f.label] > 1 ? `${f.group}: ${f.label}` : f.label;
  return fields;
}

function refreshFields() {
  state.fields = readFields(ctx.form);
  for (const f of state.fields) state.names[f.path] = f.name;
  for (const select of document.querySelectorAll("select.row-path")) fillPathSelect(select, select.value);
  const box = $("#sens-params");
  const checked = new Set([...box.querySelectorAll("input:checked")].map((b) => b.value));
  if (!box.children.length) checked.add("design.fins.rudder.area_m2");
  box.replaceChildren();
  let group = null;
  for (const f of state.fields) {
    if (f.group !== group) {
      group = f.group;
      box.append(el("p", { class: "checklist-group", text: group }));
    }
    box.append(checkbox(f.path, f.label, checked.has(f.path)));
  }
  box.append(el("p", { class: "checklist-group", text: "Derivatives" }), checkbox("derivatives", "every non-zero derivative of the design (through derivatives_override)", checked.has("derivatives")));
}

let uid = 0;
function checkbox(value, label, checked) {
  const id = `study-check-${++uid}`;
  return el("span", { class: "radio" }, el("input", { type: "checkbox", id, value, checked }), el("label", { for: id, text: label }));
}

function fillPathSelect(select, chosen) {
  select.replaceChildren();
  const groups = new Map();
  for (const f of state.fields) {
    if (!groups.has(f.group)) groups.set(f.group, el("optgroup", { label: f.group }));
    groups.get(f.group).append(el("option", { value: f.path, text: f.label }));
  }
  select.append(...groups.values());
  if (chosen && !state.fields.some((f) => f.path === chosen)) select.append(el("option", { value: chosen, text: `${chosen} (not in the form now)` }));
  if (chosen) select.value = chosen;
}

const nameOf = (path) => state.names[path] || path;
const round = (v) => +v.toPrecision(4);

// ---- rows of paths: a sweep's axes, an optimisation's variables ------------------------------------

function field(label, input, cls = "field") {
  input.id ||= `study-input-${++uid}`;
  input.setAttribute("aria-describedby", `${input.id}-err`);
  return el("div", { class: cls }, el("label", { for: input.id, text: label }), input, el("p", { class: "field-error", id: `${input.id}-err`, role: "alert", hidden: true }));
}

function pathRow(container, kind, onChange, path) {
  const n = container.children.length + 1;
  const noun = kind === "axis" ? "Axis" : "Variable";
  const select = el("select", { class: "row-path" });
  const row = el("div", { class: "path-row", "data-row": kind });
  row.append(field(`${noun} ${n}: field`, select, "field path"));
  const input = (cls, type = "number") => el("input", { class: cls, type, step: "any", inputmode: type === "number" ? "decimal" : undefined });
  if (kind === "axis") {
    const how = el("select", { class: "axis-kind" }, el("option", { value: "values", text: "a list of values" }), el("option", { value: "range", text: "start, stop, number" }));
    row.append(
      field("Given as", how),
      field("Values (comma-separated)", input("axis-values", "text"), "field values"),
      field("Start", input("axis-start"), "field range"),
      field("Stop", input("axis-stop"), "field range"),
      field("Number", el("input", { class: "axis-num", type: "number", min: 2, step: 1, value: 3 }), "field range num"),
    );
    how.value = "range";
    how.addEventListener("change", () => showAxisKind(row));
  } else {
    row.append(field("Lower", input("var-lower")), field("Upper", input("var-upper")));
  }
  const remove = el("button", { type: "button", class: "row-remove", text: "Remove", "aria-label": `remove ${noun.toLowerCase()} ${n}` });
  remove.addEventListener("click", () => {
    row.remove();
    onChange();
  });
  row.append(remove);
  fillPathSelect(select, path || state.fields[0]?.path);
  select.addEventListener("change", () => {
    prefill(row);
    onChange();
  });
  row.addEventListener("input", onChange);
  container.append(row);
  prefill(row);
  if (kind === "axis") showAxisKind(row);
  onChange();
  return row;
}

// A new field's values about its value in the form: ±10 % as a list, ±20 % as a range or bounds.
function prefill(row) {
  const f = state.fields.find((x) => x.path === row.querySelector(".row-path").value);
  const v = f ? f.value : 1;
  const [lo, hi] = v === 0 ? [-1, 1] : [round(0.8 * v), round(1.2 * v)].sort((a, b) => a - b);
  const set = (cls, value) => {
    const node = row.querySelector(cls);
    if (node) node.value = String(value);
  };
  set(".axis-values", v === 0 ? "-1, 0, 1" : [0.9 * v, v, 1.1 * v].map(round).join(", "));
  set(".axis-start", lo);
  set(".axis-stop", hi);
  set(".var-lower", lo);
  set(".var-upper", hi);
}

function showAxisKind(row) {
  const lhs = $("#sweep-mode").value === "lhs";
  const how = row.querySelector(".axis-kind");
  if (lhs) how.value = "range";
  how.disabled = lhs;
  const range = how.value === "range";
  row.querySelector(".field.values").hidden = range;
  for (const f of row.querySelectorAll(".field.range")) f.hidden = !range || (lhs && f.classList.contains("num"));
}

const number = (node) => (node.value.trim() === "" ? null : Number.isFinite(Number(node.value)) ? Number(node.value) : node.value);
const list = (text) => text.split(/[\s,;]+/).filter(Boolean).map((t) => (Number.isFinite(Number(t)) ? Number(t) : t));

function readAxis(row, mode) {
  const q = (cls) => row.querySelector(cls);
  const path = q(".row-path").value;
  if (mode !== "lhs" && q(".axis-kind").value === "values") return { path, values: list(q(".axis-values").value) };
  const axis = { path, start: number(q(".axis-start")), stop: number(q(".axis-stop")) };
  if (mode !== "lhs") axis.num = number(q(".axis-num"));
  return axis;
}

function sweepCount() {
  const mode = $("#sweep-mode").value;
  for (const row of document.querySelectorAll("#sweep-axes .path-row")) showAxisKind(row);
  for (const f of document.querySelectorAll("#sweep-form [data-lhs]")) f.hidden = mode !== "lhs";
  const axes = [...document.querySelectorAll("#sweep-axes .path-row")].map((r) => readAxis(r, mode));
  const sizes = axes.map((a) => (a.values ? a.values.length : a.num || 0));
  let text;
  if (!axes.length) text = "Add an axis to sweep.";
  else if (mode === "lhs") text = `${number($("#sweep-samples")) || 0} points sampled over ${axes.length} axis ranges`;
  else if (mode === "list") text = new Set(sizes).size === 1 ? `${sizes[0]} points (the axes zipped)` : `the axes of a list need as many values each (${sizes.join(", ")})`;
  else text = `${sizes.reduce((a, b) => a * b, 1)} points (${sizes.join(" × ")})`;
  $("#sweep-count").textContent = text;
}

// ---- errors: beside the field the problem names, and in the banner ---------------------------------

function clearStudyErrors(formNode) {
  for (const n of formNode.querySelectorAll("[aria-invalid]")) n.removeAttribute("aria-invalid");
  for (const p of formNode.querySelectorAll(".field-error")) {
    p.hidden = true;
    p.textContent = "";
  }
  banner($("#study-error"), "");
}

// The input of ``formNode`` that a problem's field names (axes[1].values[2] → row 2's values).
function inputOf(formNode, name) {
  const rows = (m) => formNode.querySelectorAll(".path-row")[Number(m)];
  const row = name.match(/^(axes|variables)\[(\d+)\](?:\.(\w+))?/);
  if (row) {
    const r = rows(row[2]);
    const cls = { path: ".row-path", values: ".axis-values", start: ".axis-start", stop: ".axis-stop", num: ".axis-num", lower: ".var-lower", upper: ".var-upper" }[row[3]] || ".row-path";
    return r?.querySelector(cls) || null;
  }
  const ids = { samples: "#sweep-samples", seed: `#${formNode.dataset.kind === "optimization" ? "opt" : "sweep"}-seed`, step_percent: "#sens-step", metrics: "#sens-metrics", "objective.metric": "#opt-metric", objective: "#opt-metric", max_evaluations: "#opt-max", popsize: "#opt-pop", name: `#${formNode.querySelector("[id$=-name]")?.id}` };
  const key = Object.keys(ids).find((k) => name === k || name.startsWith(`${k}[`) || name.startsWith(`${k}.`));
  return key ? formNode.querySelector(ids[key]) : null;
}

function reportStudy(err, formNode) {
  if (err instanceof ConnectionLost) return; // the connection banner says it
  const name = err instanceof ApiError ? err.field : err.field;
  let where = "";
  if (name?.startsWith("scenario")) {
    ctx.markDesignField(name, err.message);
    where = " (in “Design & run”: the field is marked there)";
  } else if (name) {
    const node = inputOf(formNode, name);
    if (node) {
      node.setAttribute("aria-invalid", "true");
      const p = node.closest(".field")?.querySelector(".field-error");
      if (p) {
        p.textContent = err.message;
        p.hidden = false;
      }
      where = " (see the field marked in red)";
    }
  }
  banner($("#study-error"), `${explain(err)}${where}`);
}

// ---- submitting and following -------------------------------------------------------------------------

const bars = {};
function runBar(kind) {
  const root = document.querySelector(`#${kind}-form .study-run`);
  const bar = {
    submit: el("button", { type: "submit", class: "primary", id: `${kind}-run`, text: FAMILIES[kind].submit }),
    cancel: el("button", { type: "button", id: `${kind}-cancel`, text: "Cancel", hidden: true }),
    progress: el("progress", { id: `${kind}-progress`, max: 1, value: 0, hidden: true, "aria-label": `progress of the ${FAMILIES[kind].noun}` }),
    status: el("span", { id: `${kind}-status`, role: "status", "aria-live": "polite" }),
    follow: null,
    id: null,
  };
  root.append(bar.submit, bar.cancel, bar.progress, bar.status);
  bar.cancel.addEventListener("click", async () => {
    try {
      await api.post(`${FAMILIES[kind].path}/${bar.id}/cancel`);
      bar.status.textContent = "cancelling…";
    } catch (err) {
      banner($("#study-error"), explain(err));
    }
  });
  bars[kind] = bar;
}

function describeStatus(kind, s) {
  const what = `${FAMILIES[kind].noun} ${s.id.slice(0, 8)}`;
  const failed = s.n_failed ? `, ${s.n_failed} failed` : "";
  if (s.status === "queued") return `${what}: queued`;
  if (s.status === "running") return `${what}: running, ${s.n_done} of ${s.n_points} points${failed} (${Math.round(100 * s.progress)} %)`;
  if (s.status === "succeeded") return `${what} succeeded: ${s.n_done} points${failed}, in ${fmt(s.run_s, 3)} s`;
  if (s.status === "cancelled") return `${what} cancelled: ${s.n_done} of ${s.n_points} points done`;
  return `${what} failed: ${s.error?.detail || "no reason given"}`;
}

async function submit(kind, formNode, body) {
  const bar = bars[kind];
  bar.submit.disabled = true;
  bar.status.textContent = "submitting…";
  try {
    const study = await api.post(FAMILIES[kind].path, body, { headers: { "Idempotency-Key": crypto.randomUUID() } });
    follow(kind, study);
  } catch (err) {
    bar.submit.disabled = false;
    bar.status.textContent = "";
    reportStudy(err, formNode);
  }
}

async function follow(kind, study) {
  const bar = bars[kind];
  bar.follow?.abort();
  const controller = new AbortController();
  bar.follow = controller;
  bar.id = study.id;
  bar.submit.disabled = true;
  bar.cancel.hidden = false;
  bar.progress.hidden = false;
  let last = 0;
  let seen = -1;
  const onEvent = (event, s) => {
    bar.progress.value = s.progress;
    bar.status.textContent = describeStatus(kind, s);
    if (s.n_done > 0 && s.n_done !== seen && Date.now() - last > REFRESH_MS && kind !== "comparison" && kind !== "optimization") {
      seen = s.n_done;
      last = Date.now();
      show(kind, s, { partial: true });
    }
  };
  let end = null;
  try {
    end = await followEvents(`${FAMILIES[kind].path}/${study.id}/events`, onEvent, controller.signal);
  } catch (err) {
    if (!controller.signal.aborted) banner($("#study-error"), explain(err));
  }
  if (bar.follow !== controller) return; // another study of the kind is followed now
  bar.follow = null;
  bar.submit.disabled = false;
  bar.cancel.hidden = true;
  bar.progress.hidden = true;
  refreshList();
  if (!end) return;
  bar.status.textContent = describeStatus(kind, end);
  await show(kind, end, { open: true });
}

function base(formNode) {
  try {
    const { design, scenario } = ctx.readBase();
    return { ...scenario, design };
  } catch (err) {
    reportStudy(err, formNode);
    return null;
  }
}

function named(body, input) {
  const name = input.value.trim();
  return name ? { name, ...body } : body;
}

function onSubmit(kind, build) {
  const formNode = $(`#${kind}-form`);
  formNode.addEventListener("submit", (e) => {
    e.preventDefault();
    clearStudyErrors(formNode);
    const scenario = base(formNode);
    if (!scenario) return;
    const body = build(scenario);
    if (body) submit(kind, formNode, body);
  });
}

// ---- the views ----------------------------------------------------------------------------------------------

const known = new Set(["advance_m", "transfer_m", "tactical_diameter_m"]);
function learnMetrics(names) {
  for (const n of names) known.add(n);
  $("#known-metrics").replaceChildren(...[...known].sort().map((n) => el("option", { value: n })));
}

function downloads(kind, s) {
  const box = document.querySelector(`#${kind}-view .downloads`);
  box.replaceChildren(
    ...["csv", "json"].map((format) => {
      const href = `${FAMILIES[kind].path}/${s.id}/results?format=${format}`;
      const a = el("a", { href, class: "button-link", id: `${kind}-results-${format}`, download: `${kind}-${s.id}.${format}`, text: `Results .${format}` });
      a.addEventListener("click", async (e) => {
        e.preventDefault(); // fetched with the tab's key, which a plain link cannot send
        try {
          await download("GET", href, undefined, `${kind}-${s.id}.${format}`);
        } catch (err) {
          banner($("#study-error"), explain(err));
        }
      });
      return a;
    }),
  );
}

function showView(kind) {
  for (const v of document.querySelectorAll(".study-view")) v.hidden = v.dataset.kind !== kind || !state[viewKey(kind)];
}
const viewKey = (kind) => ({ sensitivity: "tornado" })[kind] || kind;

async function show(kind, s, { open = false, partial = false } = {}) {
  try {
    if (kind === "sweep") await showSweep(s);
    else if (kind === "sensitivity") await showTornado(s);
    else if (kind === "comparison") await showComparison(s, open);
    else await showOptimization(s);
    downloads(kind, s);
    showView(selectedKind());
  } catch (err) {
    if (!partial) banner($("#study-error"), explain(err));
  }
}

function title(s) {
  const failed = s.n_failed ? `, ${s.n_failed} failed` : "";
  return `${s.name} ${s.id.slice(0, 8)}: ${s.status}, ${s.n_done} of ${s.n_points} points${failed}`;
}

function options(select, values, chosen, label = (v) => v) {
  select.replaceChildren(...values.map((v) => el("option", { value: v, text: label(v) })));
  if (values.includes(chosen)) select.value = chosen;
}

// A sweep: its document (the axes), its rows (the metrics), then the plot data of the chosen pair.
async function showSweep(s) {
  const path = `/sweeps/${s.id}`;
  const [doc, results] = await Promise.all([api.get(`${path}/document`), api.get(`${path}/results`, { query: { format: "json" } })]);
  const axes = doc.axes.map((a) => a.path);
  const valued = (c) => results.rows.filter((r) => typeof r[c] === "number").length;
  const metrics = results.columns.filter((c) => c in results.units && valued(c) > 0);
  learnMetrics(metrics);
  const previous = state.sweep?.id === s.id ? state.sweep : null;
  state.sweep = { id: s.id, summary: s, axes, metrics, results };
  $("#sweep-title").textContent = title(s);
  const most = Math.max(0, ...metrics.map(valued));
  const full = metrics.filter((m) => valued(m) === most);
  const preferred = ["tactical_diameter_m", "advance_m", "steady_turning_diameter_m", "overshoot_angle_deg"].find((m) => full.includes(m)) || full[0];
  options($("#sweep-metric"), metrics, previous ? $("#sweep-metric").value : preferred, (m) => `${m.replaceAll("_", " ")} [${results.units[m]}]`);
  options($("#sweep-x"), axes, previous ? $("#sweep-x").value : axes[axes.length - 1], nameOf);
  $("#sweep-x").closest(".field").hidden = axes.length < 2;
  await drawSweep();
}

let drawing = 0; // the latest drawSweep: an older one's answer arriving late is dropped
async function drawSweep() {
  const mine = ++drawing;
  const sw = state.sweep;
  const metric = $("#sweep-metric").value;
  const x = $("#sweep-x").value;
  const unit = sw.results.units[metric];
  const yLabel = `${metric} [${unit}]`;
  sweepTable(sw, metric);
  const lines = $("#sweep-lines");
  const mapBox = $("#sweep-map-box");
  if (!metric) {
    state.charts.sweep?.destroy();
    state.charts.sweep = null;
    lines.replaceChildren(el("figcaption", { text: "No point has a value yet." }));
    mapBox.hidden = true;
    return;
  }
  const plot = await api.get(`/sweeps/${sw.id}/plot-data`, { query: { x, y: metric } });
  if (mine !== drawing) return;
  lines.replaceChildren(el("figcaption", { text: `${metric.replaceAll("_", " ")} against ${nameOf(x)}` }));
  requestAnimationFrame(() => {
    state.charts.sweep = drawSweepLines(lines, plot, state.names, yLabel, state.charts.sweep);
    mapBox.hidden = !plot.grid;
    if (plot.grid) {
      drawHeatMap($("#sweep-map"), plot.grid, {
        xLabel: nameOf(plot.x),
        yLabel: nameOf(plot.grid.axis),
        zLabel: yLabel,
        missing: (a, b) => {
          const row = sw.results.rows.find((r) => r[plot.x] === a && r[plot.grid.axis] === b);
          return row && row.status !== "ok" ? "failed" : "undefined";
        },
        onHover: (text) => {
          $("#sweep-map-readout").textContent = text || "Point at a cell for its value.";
        },
      });
    }
    $("#sweep-view").dataset.drawn = `${x} ${metric}`; // what the views show now (for the tests)
  });
}

function sweepTable(sw, metric) {
  const { axes, results } = sw;
  const head = ["#", ...axes.map(nameOf), metric ? `${metric} [${results.units[metric]}]` : "metric", "status", "error"];
  const body = el("tbody");
  for (const r of results.rows) {
    body.append(
      el("tr", { "data-index": r.index, class: r.status === "ok" ? "" : "bad" },
        el("td", { text: String(r.index) }), ...axes.map((a) => el("td", { text: fmt(r[a], 5) })),
        el("td", { text: metric ? fmt(r[metric], 5) : "–" }), el("td", { class: "note", text: r.status }), el("td", { class: "note", text: r.error || "" })),
    );
  }
  $("#sweep-table").replaceChildren(el("thead", {}, el("tr", {}, ...head.map((h) => el("th", { scope: "col", text: h })))), body);
}

// A sensitivity: its tornado table (ranked bars per metric) from the summary.
async function showTornado(s) {
  const out = await api.get(`/sensitivities/${s.id}/summary`);
  const table = out.tornado;
  const previous = state.tornado?.id === s.id;
  state.tornado = { id: s.id, summary: s, table };
  learnMetrics(table.metrics.map((m) => m.metric));
  $("#tornado-title").textContent = title(s);
  const names = table.metrics.map((m) => m.metric);
  options($("#tornado-metric"), names, previous ? $("#tornado-metric").value : names[0], (m) => m.replaceAll("_", " "));
  const skipped = Object.entries(table.skipped || {}).map(([p, why]) => `${nameOf(p)} skipped: ${why}`);
  $("#tornado-note").textContent = [out.partial ? "Partial: from the points stored so far." : "", `Step p = ${table.step_percent} %; S = (Δ / base) / (2 p).`, ...skipped].filter(Boolean).join(" ");
  requestAnimationFrame(drawTornadoNow);
}

function drawTornadoNow() {
  const t = state.tornado;
  const entry = t.table.metrics.find((m) => m.metric === $("#tornado-metric").value);
  if (!entry) return;
  drawTornado($("#tornado"), entry, t.table.step_percent, state.names);
  const head = ["rank", "parameter", `low [${entry.unit}]`, `high [${entry.unit}]`, `Δ [${entry.unit}]`, "S [–]"];
  const body = el("tbody");
  entry.bars.forEach((b, k) => {
    body.append(
      el("tr", { "data-parameter": b.parameter },
        el("td", { text: String(k + 1) }), el("th", { scope: "row", text: nameOf(b.parameter) }),
        ...[b.low, b.high, b.delta, b.sensitivity].map((v) => el("td", { text: fmt(v, 5) }))),
    );
  });
  body.append(el("tr", {}, el("td", {}), el("th", { scope: "row", text: "base" }), el("td", { colspan: 4, text: `${fmt(entry.base, 5)} ${entry.unit}` })));
  $("#tornado-table").replaceChildren(el("thead", {}, el("tr", {}, ...head.map((h) => el("th", { scope: "col", text: h })))), body);
}

// A comparison: the designs' runs overlaid in the result view, with the metrics side by side.
async function showComparison(s, open) {
  const path = `/comparisons/${s.id}`;
  const [doc, out, plot] = await Promise.all([api.get(`${path}/document`), api.get(`${path}/summary`), api.get(`${path}/plot-data`)]);
  const table = out.comparison;
  learnMetrics(table.rows.map((r) => r.metric));
  const runs = [];
  table.designs.forEach((label, i) => {
    const data = plot.plot_data[label];
    if (!data) return;
    const metrics = Object.fromEntries(table.rows.map((r) => [r.metric, r.values[i]]));
    runs.push({ id: `${s.id}-${i}`, label, data, metrics, scenario: { ...doc.scenario, design: doc.designs[i] } });
  });
  const heading = `Comparison of ${runs.length} designs (${FAMILIES.comparison.noun} ${s.id.slice(0, 8)})`;
  state.comparison = { id: s.id, summary: s, runs, heading };
  $("#comparison-title").textContent = title(s);
  const failed = Object.entries(table.errors || {}).map(([label, why]) => `${label}: ${why}`);
  $("#comparison-note").textContent = `${table.designs.join(", ")} through ${doc.scenario.maneuver?.type || "the"} maneuver, ${doc.scenario.duration_s} s.${failed.length ? ` Failed — ${failed.join("; ")}` : ""}`;
  $("#cmp-show").disabled = !runs.length;
  if (open && runs.length) ctx.showRuns(runs, heading);
}

// An optimisation: its history and best design once it has ended.
async function showOptimization(s) {
  state.optimization = { id: s.id, summary: s, out: null };
  $("#optimization-title").textContent = title(s);
  $("#opt-open").disabled = true;
  $("#opt-save").disabled = true;
  let out;
  try {
    out = await api.get(`/optimizations/${s.id}/summary`);
  } catch (err) {
    if (!(err instanceof ApiError && err.status === 409)) throw err;
    $("#optimization-note").textContent = err.message;
    $("#opt-best").replaceChildren();
    return;
  }
  state.optimization.out = out;
  const best = out.best;
  const generations = `${out.generations} generation${out.generations === 1 ? "" : "s"} after the first`;
  const message = out.message.replace(/\.+$/, "");
  $("#optimization-note").textContent = `${out.n_evaluations} evaluations, ${generations}: ${message}.${best ? "" : " No feasible design was found."}`;
  const rows = best
    ? [
        ...Object.entries(best.values).map(([p, v]) => [nameOf(p), v]),
        [`${out.objective.metric} (${out.objective.sense === "min" ? "minimised" : "maximised"})`, best.objective],
        ...(out.start ? [["objective at the start", out.start.objective]] : []),
      ]
    : [];
  $("#opt-best").replaceChildren(...rows.map(([k, v]) => el("tr", {}, el("th", { scope: "row", text: k }), el("td", { text: fmt(v, 5) }))));
  $("#opt-open").disabled = !best;
  $("#opt-save").disabled = !best || s.status !== "succeeded";
  const box = $("#opt-history");
  box.replaceChildren(el("figcaption", { text: `${out.objective.metric.replaceAll("_", " ")} against the evaluation` }));
  requestAnimationFrame(() => {
    state.charts.optimization = drawHistory(box, out.plot_data, out.objective.metric, state.charts.optimization);
  });
}

// ---- the list of recent studies ---------------------------------------------------------------------

async function refreshList() {
  try {
    const pages = await Promise.all(Object.entries(FAMILIES).map(([, f]) => api.get(f.path, { query: { limit: 10 } })));
    const items = pages.flatMap((p) => p.items).sort((a, b) => (a.created_at < b.created_at ? 1 : -1)).slice(0, 20);
    const head = el("tr", {}, ...["Kind", "Name", "Id", "Status", "Points", "Created", ""].map((h) => el("th", { scope: "col", text: h })));
    const body = el("tbody");
    for (const s of items) {
      const open = el("button", { type: "button", text: "Open", "aria-label": `open ${s.kind} ${s.id.slice(0, 8)}` });
      open.addEventListener("click", () => {
        selectKind(s.kind);
        if (["queued", "running"].includes(s.status)) follow(s.kind, s);
        else show(s.kind, s, { open: true });
      });
      body.append(
        el("tr", { "data-study": s.id },
          el("td", { text: FAMILIES[s.kind].noun }), el("td", { text: s.name }), el("td", { text: s.id.slice(0, 8) }),
          el("td", { class: `status ${s.status}`, text: s.status === "running" ? `running ${Math.round(100 * s.progress)} %` : s.status, title: s.error?.detail || "" }),
          el("td", { text: `${s.n_done} / ${s.n_points}${s.n_failed ? ` (${s.n_failed} failed)` : ""}` }),
          el("td", { text: new Date(s.created_at).toLocaleString() }), el("td", { class: "actions" }, open)),
      );
    }
    if (!items.length) body.append(el("tr", {}, el("td", { colspan: 7, class: "note", text: "No studies yet." })));
    $("#study-list").replaceChildren(el("thead", {}, head), body);
  } catch (err) {
    if (!(err instanceof ConnectionLost)) banner($("#study-error"), explain(err));
  }
}

async function refreshDesigns() {
  try {
    const designs = await api.get("/designs", { query: { limit: 200 } });
    const box = $("#cmp-designs");
    const checked = new Set([...box.querySelectorAll("input:checked")].map((b) => b.value));
    box.replaceChildren(checkbox("", "the design in “Design & run”, as typed", checked.has("")));
    for (const d of designs.items) box.append(checkbox(d.id, `${d.name} (version ${d.version}, ${d.hull_family})`, checked.has(d.id)));
    if (!designs.items.length) box.append(el("p", { class: "note", text: "No saved designs: save some under “Design & run”." }));
  } catch (err) {
    if (!(err instanceof ConnectionLost)) banner($("#study-error"), explain(err));
  }
}

// ---- the tab ------------------------------------------------------------------------------------------------

function selectedKind() {
  return document.querySelector('input[name="study-kind"]:checked').value;
}

function selectKind(kind) {
  document.querySelector(`input[name="study-kind"][value="${kind}"]`).checked = true;
  for (const f of document.querySelectorAll(".study-form")) f.hidden = f.dataset.kind !== kind;
  showView(kind);
}

// Called when the tab is shown: the fields of the form as they are now, the saved designs, the list.
export function studiesShown() {
  refreshFields();
  sweepCount();
  refreshDesigns();
  refreshList();
}

export function initStudies(page) {
  ctx = page;
  for (const kind of Object.keys(FAMILIES)) runBar(kind);
  for (const r of document.querySelectorAll('input[name="study-kind"]')) r.addEventListener("change", () => selectKind(selectedKind()));
  refreshFields();
  const axes = $("#sweep-axes");
  $("#add-axis").addEventListener("click", () => pathRow(axes, "axis", sweepCount));
  pathRow(axes, "axis", sweepCount, state.fields.some((f) => f.path === "maneuver.rudder_deg") ? "maneuver.rudder_deg" : undefined);
  for (const id of ["#sweep-mode", "#sweep-samples"]) $(id).addEventListener("input", sweepCount);
  const variables = $("#opt-variables");
  $("#add-variable").addEventListener("click", () => pathRow(variables, "variable", () => {}));
  pathRow(variables, "variable", () => {}, state.fields.some((f) => f.path === "design.fins.rudder.area_m2") ? "design.fins.rudder.area_m2" : undefined);
  $("#sweep-metric").addEventListener("change", drawSweep);
  $("#sweep-x").addEventListener("change", drawSweep);
  $("#tornado-metric").addEventListener("change", drawTornadoNow);
  $("#cmp-refresh").addEventListener("click", refreshDesigns);
  $("#cmp-show").addEventListener("click", () => state.comparison && ctx.showRuns(state.comparison.runs, state.comparison.heading));
  $("#refresh-studies").addEventListener("click", refreshList);
  $("#opt-open").addEventListener("click", () => state.optimization?.out?.best && ctx.openDesign(state.optimization.out.best.design));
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
  onSubmit("comparison", (scenario) => {
    const { design, ...rest } = scenario;
    const designs = [...document.querySelectorAll("#cmp-designs input:checked")].map((b) => (b.value ? { design_id: b.value } : design));
    return named({ scenario: rest, designs }, $("#cmp-name"));
  });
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
