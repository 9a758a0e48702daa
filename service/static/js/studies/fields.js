// The fields a study can vary: the numeric inputs of the form that are in use now, each with its
// study path (design.fins.rudder.area_m2, maneuver.rudder_deg, duration_s), its section and label;
// offered in the selects of the rows and the sensitivity's checklist.

import { $, el } from "../dom.js";
import { checkbox, page, state } from "./state.js";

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

export function refreshFields() {
  state.fields = readFields(page.form);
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

export function fillPathSelect(select, chosen) {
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
