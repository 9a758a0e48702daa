// An optimisation's view: the objective of each evaluation and the best so far, the best variables
// and objective once it has ended.

import { ApiError, api } from "../api.js";
import { $, el, fmt } from "../dom.js";
import { drawHistory } from "../studyplots.js";
import { nameOf, state } from "./state.js";
import { title } from "./status.js";

// An optimisation: its history and best design once it has ended.
export async function showOptimization(s) {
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
