// Rows of paths: a sweep's axes (a list of values, or start, stop and number) and an optimisation's
// variables (lower and upper bounds), each a field of the form, pre-filled about its value; read
// back into the study document; and the count of a sweep's points as it is typed.

import { $, el } from "../dom.js";
import { labelled } from "../form/fields.js";
import { fillPathSelect } from "./fields.js";
import { nextId, state } from "./state.js";

const round = (v) => +v.toPrecision(4);

function field(label, input, cls = "field") {
  input.id ||= nextId("study-input");
  return labelled(input, label, null, cls);
}

export function pathRow(container, kind, onChange, path) {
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

export const number = (node) => (node.value.trim() === "" ? null : Number.isFinite(Number(node.value)) ? Number(node.value) : node.value);
export const list = (text) => text.split(/[\s,;]+/).filter(Boolean).map((t) => (Number.isFinite(Number(t)) ? Number(t) : t));

export function readAxis(row, mode) {
  const q = (cls) => row.querySelector(cls);
  const path = q(".row-path").value;
  if (mode !== "lhs" && q(".axis-kind").value === "values") return { path, values: list(q(".axis-values").value) };
  const axis = { path, start: number(q(".axis-start")), stop: number(q(".axis-stop")) };
  if (mode !== "lhs") axis.num = number(q(".axis-num"));
  return axis;
}

export function sweepCount() {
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
