// What the parts of the Studies tab share: the kinds of study, the tab's state, what the page
// gives (``page``), a readable name for a study path, a checkbox of a list, and the metric names
// the tab knows (the list offered by the metric inputs).

import { $, el } from "../dom.js";
import { catalog } from "../form/catalog.js";

export const FAMILIES = {
  sweep: { path: "/sweeps", noun: "sweep", submit: "Run the sweep" },
  sensitivity: { path: "/sensitivities", noun: "sensitivity", submit: "Run the sensitivity" },
  comparison: { path: "/comparisons", noun: "comparison", submit: "Run the comparison" },
  optimization: { path: "/optimizations", noun: "optimisation", submit: "Run the optimisation" },
};
export const state = { fields: [], names: {}, sweep: null, tornado: null, comparison: null, optimization: null, charts: {} };
export const page = {}; // what the page gives: { form, readBase, showRuns, openDesign, markDesignField, uncertainty }

export const nameOf = (path) => state.names[path] || path;

let uid = 0;
export const nextId = (prefix) => `${prefix}-${++uid}`;

export function checkbox(value, label, checked) {
  const id = nextId("study-check");
  return el("span", { class: "radio" }, el("input", { type: "checkbox", id, value, checked }), el("label", { for: id, text: label }));
}

// The metric names a study's inputs suggest: every maneuver's (GET /catalog/maneuvers), and those
// the studies shown have.
const known = new Set();
export function learnMetrics(names) {
  for (const n of [...catalog.maneuvers.flatMap((m) => m.metrics), ...names]) known.add(n);
  $("#known-metrics").replaceChildren(...[...known].sort().map((n) => el("option", { value: n })));
}
