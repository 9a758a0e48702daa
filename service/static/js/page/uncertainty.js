// An uncertainty study's result where the page shows its numbers: the intervals in the Results
// tab's metrics table (median and 5–95 %, the undefined count, the Monte-Carlo error as the title),
// its section there (the share stable per plane, the trajectory's fan, what drives each metric's
// spread, a comparison's designs ranked on a metric with their differences' intervals), and the
// share stable beside each verdict of the straight run's stability in "Design & run". Names,
// units and families are the result's own.

import { $, el, fillSelect, fmt, headRow } from "../dom.js";
import { drawFan, indexBars } from "../uncertaintyplots.js";
import { state } from "./state.js";

const PLANES = ["horizontal", "vertical"];

// The uncertainty result that belongs to the runs shown (their owner: a job, a comparison), or one
// opened alone (owner null, no runs); otherwise null.
export function shownUncertainty() {
  const u = state.uncertainty;
  if (!u?.result) return null;
  return u.owner === state.runsOwner || (u.owner === null && !state.runs.length) ? u : null;
}

// The labels of a result's designs, and design i's part of it (metrics, fan, stable_share, …).
export const designLabels = (result) => (result.designs ? result.designs.map((d) => d.label) : [result.name]);
export const designPart = (result, i) => (result.designs ? result.designs[i] : i === 0 ? result : null);

// A metric's interval as the table shows it: median (5–95 %: p05 … p95), the undefined count when
// there is one; its Monte-Carlo error in the title; the numbers as given in data-* (for the tests).
export function intervalNode(m, samples) {
  if (!m) return null;
  const node = el("span", {
    class: "interval",
    "data-median": m.median,
    "data-p05": m.p05,
    "data-p95": m.p95,
    "data-undefined": m.undefined,
    title: `Monte-Carlo error ${m.mc_error === null ? "not estimated (too few defined samples per block)" : fmt(m.mc_error, 2)}; ${samples - m.undefined} of ${samples} samples defined`,
  });
  if (m.median === null) {
    node.textContent = `undefined on every sample (${m.undefined} of ${samples})`;
    return node;
  }
  node.textContent = `median ${fmt(m.median)} (5–95 %: ${fmt(m.p05)} … ${fmt(m.p95)})`;
  if (m.undefined) node.append(el("span", { class: "undefined-count", text: ` undefined ${m.undefined} of ${samples}` }));
  return node;
}

// "stable in 97 % of 32 samples" for design i's plane.
function shareText(result, i, plane) {
  const part = designPart(result, i);
  if (!part) return "";
  return `stable in ${fmt(100 * part.stable_share[plane], 3)} % of ${result.samples} samples (${part.stable_count[plane]})`;
}

// The share stable beside a verdict of "Design & run", when the study's design is the form's as
// typed (``designJSON``); "" otherwise.
export function stableShareFor(designJSON, plane) {
  const u = state.uncertainty;
  const i = u?.result ? u.keys.indexOf(designJSON) : -1;
  return i < 0 ? "" : shareText(u.result, i, plane);
}

// The Results tab's uncertainty section for ``u`` (null: hidden).
export function drawUncertainty(u) {
  const section = $("#uncertainty");
  section.hidden = !u;
  if (!u) {
    for (const c of state.uncCharts) c.destroy();
    state.uncCharts = [];
    return;
  }
  const r = u.result;
  const labels = designLabels(r);
  const failed = r.failed?.length ? ` First failures: ${r.failed.map((f) => `#${f.index} ${f.design}: ${f.error}`).join("; ")}.` : "";
  $("#unc-summary").textContent =
    `${u.summary.status === "cancelled" ? "Cancelled, from the samples done: " : ""}${r.samples} samples (seed ${r.seed}) of the model's inputs, each a full run` +
    `${labels.length > 1 ? ` of each of ${labels.length} designs on the same samples` : ""}; study ${u.id.slice(0, 8)}.${failed}`;
  $("#unc-stable").replaceChildren(
    headRow(["Design", ...PLANES.map((p) => `${p} plane`)]),
    el("tbody", {}, ...labels.map((label, i) => el("tr", {}, el("th", { scope: "row", text: label }), ...PLANES.map((p) => el("td", { "data-plane": p, text: shareText(r, i, p) }))))),
  );
  requestAnimationFrame(() => {
    state.uncCharts = drawFan($("#unc-fan"), labels.map((label, i) => ({ label, fan: designPart(r, i).fan })), state.uncCharts);
  });
  ranking(r, labels);
  comparison(r, labels);
}

// What drives each metric's spread: the first design's indices by family, a bar list per metric.
function ranking(r, labels) {
  const method = { rbd_fast: "RBD-FAST first-order indices on the samples", sobol: "Sobol′ first-order and total indices on SALib's design" }[r.indices_method] || r.indices_method;
  const items = Object.entries(r.indices || {}).map(([metric, rows]) =>
    el("div", { class: "ranking", "data-metric": metric }, el("h4", { text: `${metric.replaceAll("_", " ")} [${r.units[metric]}]` }), indexBars(rows), noisy(rows, r.samples)),
  );
  const skipped = Object.entries(r.indices_skipped || {}).map(([m, why]) => el("li", { text: `${m.replaceAll("_", " ")}: ${why}` }));
  $("#unc-ranking").replaceChildren(
    el("p", { class: "note wide", text: r.indices_method === "none" ? "No indices were asked for." : `${method}, by family${labels.length > 1 ? ` (of ${labels[0]})` : ""}.` }),
    ...items,
    skipped.length ? el("details", { class: "note wide" }, el("summary", { text: `${skipped.length} metrics without indices` }), el("ul", {}, ...skipped)) : null,
  );
}

// A warning under indices that cannot be read as shares of the variance: first-order indices
// are at least 0 and add up to at most 1; beyond that, the estimator's noise at this sample count.
function noisy(rows, samples) {
  const sum = rows.reduce((a, row) => a + row.first_order, 0);
  const negative = rows.some((row) => row.first_order < 0);
  if (sum <= 1 && !negative) return null;
  return el("p", { class: "note warn", text: `These add up to ${fmt(sum, 3)}${negative ? ", some below 0" : ""}: not shares of the variance, the estimator's noise at ${samples} samples; ask for more samples.` });
}

// A comparison: the designs ranked on the chosen metric (by median, lowest first), each with its
// interval and its difference to the first design on the same samples, resolved or not.
function comparison(r, labels) {
  const box = $("#unc-comparison");
  box.hidden = !r.differences;
  if (!r.differences) return;
  const select = $("#unc-cmp-metric");
  const metrics = Object.keys(r.metrics);
  fillSelect(select, metrics, select.value || metrics[0], (m) => `${m.replaceAll("_", " ")} [${r.units[m]}]`);
  const metric = select.value;
  const rows = labels.map((label, i) => ({ label, i, m: designPart(r, i).metrics[metric], d: i ? r.differences[i - 1].metrics[metric] : null }));
  rows.sort((a, b) => (a.m?.median ?? Infinity) - (b.m?.median ?? Infinity));
  const verdict = (d) => (d.p05 === null ? "undefined" : d.resolved ? "resolved" : "not resolved");
  $("#unc-cmp-table").replaceChildren(
    headRow(["rank", "design", `${metric.replaceAll("_", " ")} [${r.units[metric]}]`, `difference to ${labels[0]}`, "5–95 % of the difference excludes 0?"]),
    el(
      "tbody",
      {},
      ...rows.map((row, k) =>
        el(
          "tr",
          { "data-design": row.label, class: row.d ? (row.d.resolved ? "ok" : "") : "" },
          el("td", { text: String(k + 1) }),
          el("th", { scope: "row", text: row.label }),
          el("td", {}, intervalNode(row.m, r.samples)),
          el("td", {}, row.d ? intervalNode(row.d, r.samples) : el("span", { class: "note", text: "the reference" })),
          el("td", { class: "verdict", text: row.d ? verdict(row.d) : "–" }),
        ),
      ),
    ),
  );
}

// Redrawn when another metric is chosen.
$("#unc-cmp-metric").addEventListener("change", () => {
  const u = shownUncertainty();
  if (u) comparison(u.result, designLabels(u.result));
});
