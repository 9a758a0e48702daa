// The form read into a design and a scenario document, and filled from them.

import { catalog, maneuverEntry, scenarioSetting, settingPath } from "./catalog.js";
import { FIN } from "./spec.js";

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

export function readDesign(root, families) {
  const family = val(root, "design:hull.family");
  // a blank length or diameter left out: a family whose table gives them takes the table's
  const hull = given({ family, length_m: num(root, "design:hull.length_m"), diameter_m: num(root, "design:hull.diameter_m") });
  const fam = families.find((f) => f.name === family);
  if (fam?.parameters.length) {
    hull[family] = {};
    for (const p of fam.parameters) {
      const v = num(root, `design:hull.${family}.${p.name}`);
      if (v !== null) hull[family][p.name] = v;
    }
  }
  if (fam?.table) hull[fam.table.name] = tableValue(val(root, `design:hull.${fam.table.name}`), fam.table);
  const inertia = ["ixx", "iyy", "izz"].map((k) => num(root, `design:mass.inertia_kg_m2.${k}`));
  const fins = given({
    section: root.querySelector('[data-path="design:fins.section"]:checked')?.value,
    max_deflection_deg: num(root, "design:fins.max_deflection_deg"),
    max_rate_deg_s: num(root, "design:fins.max_rate_deg_s"),
  });
  for (const key of ["rudder", "stern_plane"]) {
    fins[key] = input(root, `design:fins.${key}.present`).checked
      ? given(Object.fromEntries(FIN.map(([name]) => [name, num(root, `design:fins.${key}.${name}`)])))
      : null;
  }
  const hydro = {};
  for (const { key } of catalog.switches) {
    const v = val(root, `design:hydro.${key}`);
    if (v) hydro[key] = v;
  }
  const far = num(root, "design:hydro.fin_aspect_ratio_factor");
  if (far !== null) hydro.fin_aspect_ratio_factor = far;
  const imported = root.querySelector("#hydro-imported").checked;
  const doc = given({
    name: val(root, "design:name"),
    hull,
    mass: given({
      mass_kg: num(root, "design:mass.mass_kg"),
      xg_m: num(root, "design:mass.xg_m"),
      zg_m: num(root, "design:mass.zg_m"),
      inertia_kg_m2: inertia.every((v) => v === null) ? null : { ixx: inertia[0], iyy: inertia[1], izz: inertia[2] },
    }),
    fins,
    propeller: given({
      diameter_m: num(root, "design:propeller.diameter_m"),
      kt: [0, 1, 2].map((i) => num(root, `design:propeller.kt[${i}]`)),
      wake_fraction: num(root, "design:propeller.wake_fraction"),
      thrust_deduction: num(root, "design:propeller.thrust_deduction"),
    }),
    fluid: given({
      density_kg_m3: num(root, "design:fluid.density_kg_m3"),
      gravity_m_s2: num(root, "design:fluid.gravity_m_s2"),
      kinematic_viscosity_m2_s: num(root, "design:fluid.kinematic_viscosity_m2_s"),
    }),
    method: val(root, "design:method"),
    speed_m_s: num(root, "design:speed_m_s"),
    derivatives_override: imported ? parseOverride(val(root, "design:derivatives_override")) : {},
  });
  if (Object.keys(hydro).length) doc.hydro = hydro;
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
  for (const key of ["duration_s", "dt_s", "output_every", "initial_depth_m", "initial_heading_deg"]) {
    const v = num(root, `scenario:${key}`);
    if (v !== null) doc[key] = v;
  }
  const integrator = val(root, "scenario:integrator");
  if (integrator) doc.integrator = integrator;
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
  for (const key of ["duration_s", "dt_s", "output_every", "initial_depth_m", "initial_heading_deg"]) {
    set(root, `scenario:${key}`, doc[key] ?? catalog.scenario[key] ?? "");
  }
  set(root, "scenario:integrator", doc.integrator ?? scenarioSetting("integrator").default);
}
