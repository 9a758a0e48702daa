// The Design & run tab as it is typed: which inputs show (the hull family's, the maneuver's, the
// current's, a fitted fin's), and the live preview of the hull, its geometry and its stability
// (POST /geometry, /stability), redrawn 300 ms after the last keystroke.

import { ApiError, api, explain } from "../api.js";
import { $, banner, el, fmt } from "../dom.js";
import { designField, designUnit, shownUnit } from "../form/catalog.js";
import { clearErrors } from "../form/errors.js";
import { drawHull } from "../hull.js";
import { refreshDerivatives } from "./derivatives.js";
import { designOrError, form, report, state } from "./state.js";
import { stableShareFor } from "./uncertainty.js";

export function syncVisibility() {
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
export function schedulePreview() {
  clearTimeout(timer);
  timer = setTimeout(refreshPreview, 300);
}

export async function refreshPreview() {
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
    const stability = await api.post("/stability", design, { query: { speed_m_s: design.speed_m_s ?? designField("speed_m_s").default } });
    if (mine === generation) {
      state.stability = { answer: stability, designJSON: JSON.stringify(design) };
      refreshStability();
    }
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

// Each row [title, key of the geometry]; its unit is the one the answer gives (``units``). The
// neutral-buoyancy mass ρ∇ is the mass of a design that leaves it out: in mass.mass_kg's unit.
function geometryTable(g, design) {
  const rho = design.fluid?.density_kg_m3 ?? designField("fluid.density_kg_m3").default; // the core's, when left out
  const row = (title, key) => [title, g[key], shownUnit(g.units[key])];
  rows($("#geometry-table"), [
    row("Volume ∇", "volume_m3"),
    row("Wetted area", "wetted_area_m2"),
    row("CB from nose", "cb_from_nose_m"),
    row("L/D", "length_to_diameter"),
    ["Neutral-buoyancy mass ρ∇", rho * g.volume_m3, designUnit("design:mass.mass_kg")],
    row("Prismatic coefficient", "prismatic_coefficient"),
    row("Block coefficient", "block_coefficient"),
    row("Frontal area", "frontal_area_m2"),
  ]);
}

// The stability table of the last answer; beside each plane's verdict, the share of an uncertainty
// study's samples stable in it when the study's design is the one typed.
export function refreshStability() {
  if (!state.stability) return;
  const { answer: s, designJSON } = state.stability;
  const t = $("#stability-table");
  t.replaceChildren();
  for (const [plane, title] of [["horizontal", "Sway–yaw"], ["vertical", "Heave–pitch"]]) {
    const p = s[plane];
    const roots = p.eigenvalues.map((e) => (Math.abs(e.im) > 1e-9 ? `${fmt(e.re, 3)} ± ${fmt(Math.abs(e.im), 3)}i` : fmt(e.re, 3)));
    const uniq = [...new Set(roots)];
    const share = stableShareFor(designJSON, plane);
    t.append(
      el("tr", { class: p.stable ? "ok" : "bad" }, el("th", { scope: "row", text: title }), el("td", { colspan: 2, text: p.verdict }, share ? el("span", { class: "stable-share", "data-plane": plane, text: ` (uncertainty: ${share})` }) : null)),
      el("tr", {}, el("th", { scope: "row", text: "eigenvalues" }), el("td", { text: uniq.join(", ") }), el("td", { class: "unit", text: p.eigenvalue_unit })),
    );
  }
  t.append(el("tr", {}, el("td", { colspan: 3, class: "note", text: `at ${fmt(s.speed_m_s)} ${designUnit("design:speed_m_s")}; ${s.vertical.reason}` })));
}
