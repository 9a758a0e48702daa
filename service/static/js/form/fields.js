// Labelled inputs: the label carries the unit, an error paragraph (hidden until a problem names the
// input) follows it; each input carries the path of the document value it holds (``data-path``).

import { el } from "../dom.js";

let uid = 0;
export function inputId(path) {
  return `f-${path.replace(/[^a-zA-Z0-9]+/g, "-")}-${++uid}`;
}

// The hidden paragraph of an input's error (``id``: the input's id, or none).
export function errorParagraph(id) {
  return el("p", { class: "field-error", id: id && `${id}-err`, role: "alert", hidden: true });
}

// ``input`` under its label, its error paragraph below (``input.id`` given).
export function labelled(input, label, unit, cls = "field") {
  const text = unit && unit !== "check" ? `${label} [${unit}]` : label;
  input.setAttribute("aria-describedby", `${input.id}-err`);
  return el("div", { class: cls }, el("label", { for: input.id, text }), input, errorParagraph(input.id));
}

export function numberField(path, label, unit, { step = "any", placeholder, min } = {}) {
  const input = el("input", { id: inputId(path), type: "number", step, inputmode: "decimal", "data-path": path, placeholder, min });
  return labelled(input, label, unit);
}

export function selectField(path, label, options, unit) {
  const select = el("select", { id: inputId(path), "data-path": path });
  for (const o of options) {
    const opt = typeof o === "string" ? { value: o, label: o } : o;
    select.append(el("option", { value: opt.value, text: opt.label }));
  }
  return labelled(select, label, unit);
}

export function checkField(path, label) {
  const id = inputId(path);
  const input = el("input", { id, type: "checkbox", "data-path": path });
  return el("div", { class: "field check" }, input, el("label", { for: id, text: label }), errorParagraph(id));
}

export function textField(path, label, { rows, placeholder } = {}) {
  const id = inputId(path);
  const input = rows
    ? el("textarea", { id, rows, "data-path": path, placeholder, spellcheck: "false" })
    : el("input", { id, type: "text", "data-path": path, placeholder });
  return labelled(input, label, null, rows ? "field wide" : "field");
}

// The input of a row of the form's spec (form/spec.js) by its unit: a checkbox, a textarea of rows
// (``columns``, their keys), a select, or a number.
export function specField(path, label, unit, { step, columns } = {}) {
  if (unit === "check") return checkField(path, label);
  if (unit === "table") {
    const node = textField(path, label, { rows: 4 });
    node.querySelector("textarea").dataset.columns = columns.join(",");
    return node;
  }
  if (Array.isArray(unit)) return selectField(path, label, unit);
  return numberField(path, label, unit, { step });
}
