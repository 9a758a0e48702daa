// A sensitivity's view: the tornado of a chosen metric and its table (low, high, Δ, S).

import { api } from "../api.js";
import { $, el, fillSelect, fmt, headRow } from "../dom.js";
import { shownUnit } from "../form/catalog.js";
import { drawTornado } from "../studyplots.js";
import { learnMetrics, nameOf, state } from "./state.js";
import { title } from "./status.js";

// A sensitivity: its tornado table (ranked bars per metric) from the summary.
export async function showTornado(s) {
  const out = await api.get(`/sensitivities/${s.id}/summary`);
  const table = out.tornado;
  const previous = state.tornado?.id === s.id;
  state.tornado = { id: s.id, summary: s, table };
  learnMetrics(table.metrics.map((m) => m.metric));
  $("#tornado-title").textContent = title(s);
  const names = table.metrics.map((m) => m.metric);
  fillSelect($("#tornado-metric"), names, previous ? $("#tornado-metric").value : names[0], (m) => m.replaceAll("_", " "));
  const skipped = Object.entries(table.skipped || {}).map(([p, why]) => `${nameOf(p)} skipped: ${why}`);
  $("#tornado-note").textContent = [out.partial ? "Partial: from the points stored so far." : "", `Step p = ${table.step_percent} %; S = ${table.sensitivity_definition}.`, ...skipped].filter(Boolean).join(" ");
  requestAnimationFrame(drawTornadoNow);
}

export function drawTornadoNow() {
  const t = state.tornado;
  const entry = t.table.metrics.find((m) => m.metric === $("#tornado-metric").value);
  if (!entry) return;
  drawTornado($("#tornado"), entry, t.table.step_percent, state.names);
  const head = ["rank", "parameter", `low [${entry.unit}]`, `high [${entry.unit}]`, `Δ [${entry.unit}]`, `S [${shownUnit(t.table.sensitivity_unit)}]`];
  const body = el("tbody");
  entry.bars.forEach((b, k) => {
    body.append(
      el("tr", { "data-parameter": b.parameter },
        el("td", { text: String(k + 1) }), el("th", { scope: "row", text: nameOf(b.parameter) }),
        ...[b.low, b.high, b.delta, b.sensitivity].map((v) => el("td", { text: fmt(v, 5) }))),
    );
  });
  body.append(el("tr", {}, el("td", {}), el("th", { scope: "row", text: "base" }), el("td", { colspan: 4, text: `${fmt(entry.base, 5)} ${entry.unit}` })));
  $("#tornado-table").replaceChildren(headRow(head), body);
}
