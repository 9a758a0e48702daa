// A sweep's views: its metric against an axis (a line per value of the other axes), its map over a
// two-axis grid, and the table of its points.

import { api } from "../api.js";
import { $, el, fillSelect, fmt, headRow } from "../dom.js";
import { catalog, maneuverEntry } from "../form/catalog.js";
import { drawHeatMap, drawSweepLines } from "../studyplots.js";
import { learnMetrics, nameOf, state } from "./state.js";
import { title } from "./status.js";

// A sweep: its document (the axes), its rows (the metrics), then the plot data of the chosen pair.
export async function showSweep(s) {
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
  // the first metric of the maneuver's sensitivity defaults that every point has (the scenario by
  // its name: the first maneuver whose leading default metric it has)
  const type = typeof doc.scenario === "object" ? doc.scenario?.maneuver?.type : undefined;
  const preferred =
    maneuverEntry(type)?.sensitivity_metrics.find((m) => full.includes(m)) ??
    catalog.maneuvers.map((m) => m.sensitivity_metrics[0]).find((m) => full.includes(m)) ??
    full[0];
  fillSelect($("#sweep-metric"), metrics, previous ? $("#sweep-metric").value : preferred, (m) => `${m.replaceAll("_", " ")} [${results.units[m]}]`);
  fillSelect($("#sweep-x"), axes, previous ? $("#sweep-x").value : axes[axes.length - 1], nameOf);
  $("#sweep-x").closest(".field").hidden = axes.length < 2;
  await drawSweep();
}

let drawing = 0; // the latest drawSweep: an older one's answer arriving late is dropped
export async function drawSweep() {
  const mine = ++drawing;
  delete $("#sweep-view").dataset.drawn; // until this draw is done the views show an older one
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
  $("#sweep-table").replaceChildren(headRow(head), body);
}
