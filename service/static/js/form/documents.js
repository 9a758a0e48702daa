// The form read into a design and a scenario document, and filled from them.

import { catalog, maneuverEntry, scenarioSetting, settingPath } from "./catalog.js";

// The input that holds ``path`` ("design:hull.length_m").
export function input(root, path) {
  return root.querySelector(`[data-path="${CSS.escape(path)}"]`);
}

function num(root, path) {
  const node = input(root, path);
  if (!node || node.value.trim() === "") return null;
  const value = Number(node.value);
  return Number.isFinite(value) ? value : node.value; // the API names a non-number
}

export function val(root, path) {
  return input(root, path)?.value ?? "";
}

function set(root, path, value) {
  const node = input(root, path);
  if (!node) return;
  if (node.type === "radio") for (const r of root.querySelectorAll(`[data-path="${CSS.escape(path)}"]`)) r.checked = r.value === value;
  else if (node.type === "checkbox") node.checked = Boolean(value);
  else node.value = value === null || value === undefined ? "" : String(value);
}

// The value at a dotted path of a document ("fins.rudder.area_m2"), or undefined.
function at(doc, path) {
  return path.split(".").reduce((node, key) => (node === null || node === undefined ? undefined : node[key]), doc);
}

// ``obj`` without its blank members: the core fills them with its defaults.
function given(obj) {
  return Object.fromEntries(Object.entries(obj).filter(([, v]) => v !== null && v !== undefined && v !== ""));
}

function parseTable(text, columns) {
  const rows = [];
  for (const line of text.split(/\n/)) {
    const cells = line.trim().split(/[\s,;]+/).filter(Boolean);
    if (!cells.length || !/^[-+.\d]/.test(cells[0])) continue; // blank lines and header rows
    const row = {};
    columns.forEach((c, i) => {
      if (i < cells.length) row[c] = Number(cells[i]);
    });
    rows.push(row);
  }
  return rows;
}

// The keys of a point of a current's depth profile, in order (GET /catalog/scenario-settings).
function profileColumns() {
  return catalog.scenarioSettings.profile.map((c) => c.name);
}

function formatTable(rows, columns) {
  return (rows || []).map((r) => columns.map((c) => r[c] ?? "").join(" ")).join("\n");
}

// A table's text (one row a line) as the document writes the table (a declared field of kind
// "table", GET /catalog/…): a list of row objects, or one list per column when its ``layout`` is
// "columns" (a hull family's own table).
function tableValue(text, table) {
  const names = table.columns.map((c) => c.name);
  const rows = parseTable(text, names);
  return table.layout === "columns" ? Object.fromEntries(names.map((n) => [n, rows.map((r) => r[n])])) : rows;
}

// A table's value, as the document writes it, as its text (one row a line).
export function tableText(value, table) {
  const names = table.columns.map((c) => c.name);
  const rows = table.layout === "columns" ? (value[names[0]] || []).map((_, i) => Object.fromEntries(names.map((n) => [n, value[n][i]]))) : value;
  return formatTable(rows, names);
}

function parseOverride(text) {
  const t = text.trim();
  if (!t) return {};
  if (t.startsWith("{")) {
    try {
      return JSON.parse(t);
    } catch (err) {
      throw Object.assign(new Error(`not JSON: ${err.message}`), { field: "design:derivatives_override" });
    }
  }
  const out = {};
  for (const line of t.split(/\n/)) {
    const cells = line.trim().split(/[\s,;:=]+/).filter(Boolean);
    if (cells.length >= 2 && Number.isFinite(Number(cells[1]))) out[cells[0]] = Number(cells[1]);
  }
  return out;
}

// The value of a declared design field's input (its inputs, for a list of numbers; the checked one,
// for radios), or null when blank or when the form has no input for it.
function declaredValue(root, f) {
  const path = `design:${f.path}`;
  if (f.kind === "numbers") {
    const values = Array.from({ length: f.length }, (_, i) => num(root, `${path}[${i}]`));
    return values.every((v) => v === null) ? null : values;
  }
  if (f.kind !== "choice") return num(root, path);
  const node = input(root, path);
  if (node?.type === "radio") return root.querySelector(`[data-path="${CSS.escape(path)}"]:checked`)?.value ?? null;
  return node?.value || null;
}

// Every declared field of the design (GET /catalog/design-fields) that the form has an input for,
// at its dotted path in the document; a blank one left out, for the core to fill.
function readDeclared(root) {
  const doc = {};
  for (const f of catalog.designFields) {
    const value = declaredValue(root, f);
    if (value === null) continue;
    const keys = f.path.split(".");
    const holder = keys.slice(0, -1).reduce((node, key) => (node[key] ||= {}), doc);
    holder[keys.at(-1)] = value;
  }
  return doc;
}

export function readDesign(root, families) {
  const doc = readDeclared(root);
  const name = val(root, "design:name");
  if (name) doc.name = name;
  // the family and its own parameters and table (GET /catalog/hull-families); a blank length or
  // diameter is left out: a family whose table gives them takes the table's
  const family = val(root, "design:hull.family");
  const hull = { family, ...doc.hull };
  const fam = families.find((f) => f.name === family);
  if (fam?.parameters.length) {
    hull[family] = {};
    for (const p of fam.parameters) {
      const v = num(root, `design:hull.${family}.${p.name}`);
      if (v !== null) hull[family][p.name] = v;
    }
  }
  if (fam?.table) hull[fam.table.name] = tableValue(val(root, `design:hull.${fam.table.name}`), fam.table);
  doc.hull = hull;
  // a pair of fins not fitted is null (its inputs show the shipped pair, for when it is ticked)
  doc.fins ||= {};
  for (const key of ["rudder", "stern_plane"]) doc.fins[key] = input(root, `design:fins.${key}.present`).checked ? doc.fins[key] || {} : null;
  const hydro = { ...doc.hydro };
  for (const { key } of catalog.switches) {
    const v = val(root, `design:hydro.${key}`);
    if (v) hydro[key] = v;
  }
  if (Object.keys(hydro).length) doc.hydro = hydro;
  const imported = root.querySelector("#hydro-imported").checked;
  doc.derivatives_override = imported ? parseOverride(val(root, "design:derivatives_override")) : {};
  if (root.dataset.description) doc.description = root.dataset.description;
  return doc;
}

export function readScenario(root) {
  const kind = val(root, "scenario:maneuver.type");
  const maneuver = { type: kind };
  for (const s of maneuverEntry(kind)?.settings ?? []) {
    const path = settingPath(kind, s);
    if (s.kind === "flag") maneuver[s.name] = input(root, path).checked;
    else if (s.kind === "table") maneuver[s.name] = tableValue(val(root, path), s);
    else if (s.kind === "choice") maneuver[s.name] = val(root, path);
    else {
      const v = num(root, path);
      if (v !== null) maneuver[s.name] = v;
    }
  }
  const current =
    val(root, "scenario:current.mode") === "profile"
      ? { profile: parseTable(val(root, "scenario:current.profile"), profileColumns()) }
      : given({ speed_m_s: num(root, "scenario:current.speed_m_s"), direction_deg: num(root, "scenario:current.direction_deg") });
  const doc = { maneuver, current };
  // each of the scenario's own settings (GET /catalog/scenario-settings) that the form has an input for
  for (const s of catalog.scenarioSettings.settings) {
    const path = `scenario:${s.name}`;
    const v = s.kind === "choice" ? val(root, path) || null : num(root, path);
    if (v !== null) doc[s.name] = v;
  }
  return doc;
}

export function fillDesign(root, doc, families) {
  const h = doc.hull || {};
  set(root, "design:name", doc.name);
  root.dataset.description = doc.description || "";
  set(root, "design:hull.family", h.family);
  set(root, "design:hull.length_m", h.length_m);
  set(root, "design:hull.diameter_m", h.diameter_m);
  for (const f of families) {
    for (const p of f.parameters) set(root, `design:hull.${f.name}.${p.name}`, (h[f.name] || {})[p.name] ?? p.default);
  }
  for (const { table } of families) if (table) set(root, `design:hull.${table.name}`, h[table.name] ? tableText(h[table.name], table) : "");
  // every declared field (GET /catalog/design-fields) from the document, else the core's default; a
  // pair of fins the design has not got shows the shipped design's, for when it is ticked
  const fins = doc.fins || {};
  set(root, "design:fins.rudder.present", Boolean(fins.rudder));
  set(root, "design:fins.stern_plane.present", Boolean(fins.stern_plane));
  const shown = { ...doc, fins: { ...fins, rudder: fins.rudder || catalog.design.fins.rudder, stern_plane: fins.stern_plane || catalog.design.fins.stern_plane } };
  for (const f of catalog.designFields) {
    const value = at(shown, f.path) ?? f.default;
    if (f.kind === "numbers") (value || []).forEach((v, i) => set(root, `design:${f.path}[${i}]`, v));
    else set(root, `design:${f.path}`, value);
  }
  const hydro = doc.hydro || {};
  for (const { key } of catalog.switches) set(root, `design:hydro.${key}`, hydro[key] ?? "");
  const override = doc.derivatives_override || {};
  const imported = Object.keys(override).length > 0;
  root.querySelector("#hydro-imported").checked = imported;
  root.querySelector("#hydro-computed").checked = !imported;
  set(root, "design:derivatives_override", imported ? JSON.stringify(override, null, 1) : "");
}

export function fillScenario(root, doc) {
  const m = doc.maneuver || catalog.scenario.maneuver;
  set(root, "scenario:maneuver.type", m.type);
  for (const entry of catalog.maneuvers) {
    for (const s of entry.settings) {
      // the document's value, else the catalog's default (a required table: its example; a default
      // that depends on the design: blank)
      const value = (entry.type === m.type ? m[s.name] : undefined) ?? s.default ?? s.example;
      if (s.kind === "table") set(root, settingPath(entry.type, s), value ? tableText(value, s) : "");
      else set(root, settingPath(entry.type, s), value);
    }
  }
  const c = doc.current || {};
  set(root, "scenario:current.mode", c.profile ? "profile" : "constant");
  set(root, "scenario:current.speed_m_s", c.speed_m_s ?? scenarioSetting("current.speed_m_s").default);
  set(root, "scenario:current.direction_deg", c.direction_deg ?? scenarioSetting("current.direction_deg").default);
  set(root, "scenario:current.profile", c.profile ? formatTable(c.profile, profileColumns()) : "");
  // the scenario's own settings: the document's, else the shipped scenario's, else the core's default
  for (const s of catalog.scenarioSettings.settings) set(root, `scenario:${s.name}`, doc[s.name] ?? catalog.scenario[s.name] ?? s.default);
}
