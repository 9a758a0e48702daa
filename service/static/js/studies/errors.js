// The errors of a study's submission: beside the input of its builder that the problem names
// (axes[1].values[2] → row 2's values), in "Design & run" for the scenario's, and in the banner.

import { ApiError, ConnectionLost, explain } from "../api.js";
import { $, banner } from "../dom.js";
import { markInvalid } from "../form/errors.js";
import { page } from "./state.js";

export function clearStudyErrors(formNode) {
  for (const n of formNode.querySelectorAll("[aria-invalid]")) n.removeAttribute("aria-invalid");
  for (const p of formNode.querySelectorAll(".field-error")) {
    p.hidden = true;
    p.textContent = "";
  }
  banner($("#study-error"), "");
}

// The input of ``formNode`` that a problem's field names.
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

export function reportStudy(err, formNode) {
  if (err instanceof ConnectionLost) return; // the connection banner says it
  const name = err instanceof ApiError ? err.field : err.field;
  let where = "";
  if (name?.startsWith("scenario")) {
    page.markDesignField(name, err.message);
    where = " (in “Design & run”: the field is marked there)";
  } else if (name) {
    const node = inputOf(formNode, name);
    if (node) {
      markInvalid(node, err.message);
      where = " (see the field marked in red)";
    }
  }
  banner($("#study-error"), `${explain(err)}${where}`);
}
