// The Derivatives tab: the design's derivatives (POST /derivatives) with their prime form and
// components on request, their download as txt or csv, and the design written for another
// simulator (POST /exports/{target}, the targets from GET /catalog/export-targets).

import { api, download } from "../api.js";
import { $, banner, el, fmt, headRow } from "../dom.js";
import { designUnit } from "../form/catalog.js";
import { onShown } from "./tabs.js";
import { designOrError, report, state } from "./state.js";

export async function refreshDerivatives() {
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
  table.replaceChildren(headRow(head));
  const body = el("tbody");
  for (const [name, value] of Object.entries(d.derivatives)) {
    const given = d.user_given.includes(name);
    const cells = [el("th", { scope: "row", text: given ? `${name} (user)` : name }), el("td", { text: fmt(value, 5) }), el("td", { class: "unit", text: d.units[name] || "" })];
    if (withPrime) cells.push(el("td", { text: fmt(d.nondimensional?.[name], 4) }), el("td", { class: "unit", text: d.nondimensional_scaling?.[name] || "" }));
    if (withParts) for (const p of parts) cells.push(el("td", { text: fmt(d.components[p]?.[name], 4) }));
    body.append(el("tr", { class: given ? "given" : "" }, ...cells));
  }
  table.append(body);
  $("#deriv-note").textContent = `${d.design}: method ${d.method}, at ${fmt(d.speed_m_s)} ${designUnit("design:speed_m_s")}. ${d.sign_convention}`;
}
for (const id of ["#show-components", "#show-prime"]) $(id).addEventListener("change", () => state.derivatives && derivativeTable(state.derivatives));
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
let exportTargets = null;

async function fillExportTargets() {
  if (exportTargets) return;
  exportTargets = await api.get("/catalog/export-targets");
  const select = $("#deriv-export-target");
  select.replaceChildren(...exportTargets.map((t) => el("option", { value: t.name, title: t.title, text: t.name })));
}

$("#deriv-export").addEventListener("click", async () => {
  const design = designOrError();
  const target = exportTargets?.find((t) => t.name === $("#deriv-export-target").value);
  if (!design || !target) return;
  try {
    await download("POST", `/exports/${target.name}`, design, null); // the target names the file
  } catch (err) {
    report(err, "design", $("#deriv-error"));
  }
});
onShown("derivatives", () => {
  fillExportTargets().catch((err) => report(err, "design", $("#deriv-error")));
  return refreshDerivatives();
});
