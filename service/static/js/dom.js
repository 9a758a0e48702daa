// The page's small DOM helpers: a query, an element, a message paragraph, a number for a table,
// a button, a select's options, a table's head row, its row when
// empty, and a run's status cell.

export const $ = (sel) => document.querySelector(sel);

export const el = (tag, attrs = {}, ...children) => {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === "text") node.textContent = v;
    else node.setAttribute(k, v === true ? "" : v);
  }
  node.append(...children.filter((c) => c !== null && c !== undefined));
  return node;
};

// A message paragraph: shown with ``text``, hidden without.
export function banner(node, text) {
  node.textContent = text || "";
  node.hidden = !text;
}

// A number for a table: ``digits`` significant digits, "–" for none.
export const fmt = (v, digits = 4) => (v === null || v === undefined ? "–" : typeof v === "number" ? (+v.toPrecision(digits)).toString() : String(v));

export function button(text, handler, label) {
  const b = el("button", { type: "button", text, "aria-label": label });
  b.addEventListener("click", handler);
  return b;
}

// ``select``'s options, one a value (``label``: its text), ``chosen`` selected if among them.
export function fillSelect(select, values, chosen, label = (v) => v) {
  select.replaceChildren(...values.map((v) => el("option", { value: v, text: label(v) })));
  if (values.includes(chosen)) select.value = chosen;
}

// A table's head: one column header a name.
export function headRow(names) {
  return el("thead", {}, el("tr", {}, ...names.map((h) => el("th", { scope: "col", text: h }))));
}

// A table's only row when it has nothing to list.
export function emptyRow(colspan, text) {
  return el("tr", {}, el("td", { colspan, class: "note", text }));
}

// The status of a job or a study in a list (its progress while it runs, its error as the title).
export function statusCell(s) {
  return el("td", { class: `status ${s.status}`, text: s.status === "running" ? `running ${Math.round(100 * s.progress)} %` : s.status, title: s.error?.detail || "" });
}
