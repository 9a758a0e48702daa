// The input sector (the paper's Fig. 5): the fields, read into a design and a scenario document,
// filled from them, and the errors of the API shown next to the field that they name.

// The paper's Fig. 5 inputs (auvsim_core/data/designs/fig5-myring.json) and its turning maneuver.
export const FIG5_DESIGN = {
  name: "fig5-myring",
  hull: {
    family: "myring",
    length_m: 1.6,
    diameter_m: 0.188,
    myring: { nose_length_m: 0.2, tail_length_m: 0.5, n: 2.0, tail_half_angle_deg: 20.0, nose_offset_m: 0.0, tail_offset_m: 0.0 },
  },
  mass: { mass_kg: 37.0, xg_m: 0.0, zg_m: 0.01, inertia_kg_m2: null },
  fins: {
    section: "NACA0012",
    rudder: { area_m2: 0.0084, span_m: 0.09, taper_ratio: 0.5, sweep_deg: 0.0, position_from_nose_m: 1.45 },
    stern_plane: { area_m2: 0.007, span_m: 0.08, taper_ratio: 0.5, sweep_deg: 0.0, position_from_nose_m: 1.45 },
    max_deflection_deg: 15.0,
    max_rate_deg_s: 30.0,
  },
  propeller: { diameter_m: 0.1, kt: [0.28, -0.22, -0.015], wake_fraction: 0.0, thrust_deduction: 0.0 },
  fluid: { density_kg_m3: 1026.0, gravity_m_s2: 9.81, kinematic_viscosity_m2_s: 1.19e-6 },
  method: "seed",
  speed_m_s: 1.0,
  derivatives_override: {},
};

export const TURNING_SCENARIO = {
  initial_depth_m: 1.0,
  initial_heading_deg: 0.0,
  current: { speed_m_s: 0.0, direction_deg: 0.0 },
  dt_s: 0.01,
  output_every: 1,
  duration_s: 250.0,
  maneuver: { type: "turning", rudder_deg: 15.0, start_s: 5.0, stern_plane_deg: 0.0, hold_depth: true },
};

const DEFAULT_OPTION = { value: "", label: "default" };
const HYDRO = [
  ["preset", "Preset", [DEFAULT_OPTION, { value: "paper", label: "paper (literal reading)" }]],
  ["added_mass", "Added-mass model", [DEFAULT_OPTION, "spheroid", "strip", "bem"]],
  ["body_lift", "Body lift", [DEFAULT_OPTION, "slender", "hoerner"]],
  ["fin_lift_point", "Fin lift point", [DEFAULT_OPTION, "quarter_chord", "fin_position"]],
  ["cross_flow", "Cross-flow drag", [DEFAULT_OPTION, "integrated", "split"]],
  ["linear_damping", "Linear damping", [DEFAULT_OPTION, "none", "eq25"]],
];

const FIN = [
  ["area_m2", "Area", "m²", 0.0001],
  ["span_m", "Span", "m", 0.001],
  ["taper_ratio", "Taper ratio", "–", 0.05],
  ["sweep_deg", "Sweep", "deg", 1],
  ["position_from_nose_m", "Position from nose", "m", 0.01],
];

export const MANEUVERS = {
  turning: [
    ["rudder_deg", "Rudder", "deg", 15],
    ["start_s", "Start", "s", 5],
    ["stern_plane_deg", "Stern planes", "deg", 0],
    ["hold_depth", "Hold depth (stern-plane autopilot)", "check", true],
  ],
  depth_change: [
    ["schedule", "Depth schedule: t [s]  depth [m], one point a line", "table", "0 1\n5 3\n80 1", ["t_s", "depth_m"]],
    ["hold_heading", "Hold heading", "check", true],
  ],
  helical: [
    ["rudder_deg", "Rudder", "deg", 15],
    ["stern_plane_deg", "Stern planes", "deg", 10],
    ["start_s", "Start", "s", 5],
  ],
  zigzag: [
    ["plane", "Plane", ["horizontal", "vertical"], "horizontal"],
    ["deflection_deg", "Deflection", "deg", 15],
    ["switch_deg", "Switch at", "deg", 15],
    ["start_s", "Start", "s", 5],
  ],
  schedule: [
    ["points", "Deflections: t [s]  rudder [deg]  stern planes [deg]", "table", "0 0 0\n5 0 0\n8 10 0\n30 10 0", ["t_s", "rudder_deg", "stern_plane_deg"]],
    ["interpolation", "Interpolation", ["linear", "step"], "linear"],
  ],
  straight: [
    ["hold_depth", "Hold depth", "check", true],
    ["hold_heading", "Hold heading", "check", true],
  ],
};
export const MANEUVER_DURATION = { turning: 250, depth_change: 150, helical: 75, zigzag: 120, schedule: 90, straight: 60 };

const el = (tag, attrs = {}, ...children) => {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === "text") node.textContent = v;
    else node.setAttribute(k, v === true ? "" : v);
  }
  node.append(...children.filter((c) => c !== null && c !== undefined));
  return node;
};
export { el };

// A message paragraph: shown with ``text``, hidden without.
export function banner(node, text) {
  node.textContent = text || "";
  node.hidden = !text;
}

// A number for a table: ``digits`` significant digits, "–" for none.
export const fmt = (v, digits = 4) => (v === null || v === undefined ? "–" : typeof v === "number" ? (+v.toPrecision(digits)).toString() : String(v));

let uid = 0;
function inputId(path) {
  return `f-${path.replace(/[^a-zA-Z0-9]+/g, "-")}-${++uid}`;
}

// One labelled field: the label carries the unit; an error paragraph follows the input.
export function numberField(path, label, unit, { step = "any", placeholder, min } = {}) {
  const id = inputId(path);
  const input = el("input", { id, type: "number", step, inputmode: "decimal", "data-path": path, placeholder, min });
  return field(id, input, label, unit);
}

export function selectField(path, label, options, unit) {
  const id = inputId(path);
  const select = el("select", { id, "data-path": path });
  for (const o of options) {
    const opt = typeof o === "string" ? { value: o, label: o } : o;
    select.append(el("option", { value: opt.value, text: opt.label }));
  }
  return field(id, select, label, unit);
}

export function checkField(path, label) {
  const id = inputId(path);
  const input = el("input", { id, type: "checkbox", "data-path": path });
  const wrap = el("div", { class: "field check" }, input, el("label", { for: id, text: label }));
  wrap.append(el("p", { class: "field-error", id: `${id}-err`, role: "alert", hidden: true }));
  return wrap;
}

export function textField(path, label, { rows, placeholder } = {}) {
  const id = inputId(path);
  const input = rows
    ? el("textarea", { id, rows, "data-path": path, placeholder, spellcheck: "false" })
    : el("input", { id, type: "text", "data-path": path, placeholder });
  return field(id, input, label, null, rows ? "field wide" : "field");
}

function field(id, input, label, unit, cls = "field") {
  const text = unit && unit !== "check" ? `${label} [${unit}]` : label;
  input.setAttribute("aria-describedby", `${id}-err`);
  return el(
    "div",
    { class: cls },
    el("label", { for: id, text }),
    input,
    el("p", { class: "field-error", id: `${id}-err`, role: "alert", hidden: true }),
  );
}

// ---- building the form -------------------------------------------------------------------

export function buildForm(root, families) {
  const q = (sel) => root.querySelector(sel);
  q("#hydro-fields").append(
    selectField("design:method", "Method", [
      { value: "seed", label: "seed (the paper)" },
      { value: "prestero", label: "prestero (Prestero 2001)" },
    ]),
    ...HYDRO.map(([key, label, options]) => selectField(`design:hydro.${key}`, label, options)),
    numberField("design:hydro.fin_aspect_ratio_factor", "Fin AR factor (blank: default)", "–", { step: 0.1 }),
  );
  q("#override-fields").append(
    textField("design:derivatives_override", "Imported derivatives: JSON {\"Yvv\": -1310} or one “Name value” a line", {
      rows: 5,
      placeholder: '{"Yvv": -113.4, "Nrr": -9.2}',
    }),
  );
  const family = selectField(
    "design:hull.family",
    "Hull form class",
    families.map((f) => ({ value: f.name, label: f.title })),
  );
  q("#family-select").append(family);
  const params = q("#family-params");
  for (const f of families) {
    const box = el("div", { class: "family-params grid", "data-family": f.name, hidden: true });
    for (const p of f.parameters) {
      const node = numberField(`design:hull.${f.name}.${p.name}`, p.description, p.unit, { step: "any" });
      node.querySelector("input").dataset.default = p.default;
      box.append(node);
    }
    if (f.name === "offsets") {
      box.append(
        textField("design:hull.offsets", "Offsets: x [m]  r [m], one station a line (paste from a spreadsheet)", {
          rows: 6,
          placeholder: "0 0\n0.1 0.06\n0.3 0.094\n1.3 0.094\n1.6 0",
        }),
      );
    }
    if (!f.parameters.length && f.name !== "offsets") {
      box.append(el("p", { class: "note", text: "No shape parameters: the standard body scaled to L and D." }));
    }
    box.append(el("p", { class: "note", text: f.constraints.join("; ") }));
    params.append(box);
  }
  q("#hull-fields").append(
    numberField("design:hull.length_m", "Length L", "m"),
    numberField("design:hull.diameter_m", "Diameter D", "m"),
    numberField("design:mass.mass_kg", "Mass (blank: neutrally buoyant)", "kg"),
    numberField("design:mass.xg_m", "CG ahead of CB, x_G", "m"),
    numberField("design:mass.zg_m", "CG below CB, z_G", "m"),
    numberField("design:speed_m_s", "Speed", "m/s"),
    numberField("design:mass.inertia_kg_m2.ixx", "Ixx (blank: ITTC estimate)", "kg m²"),
    numberField("design:mass.inertia_kg_m2.iyy", "Iyy", "kg m²"),
    numberField("design:mass.inertia_kg_m2.izz", "Izz", "kg m²"),
  );
  for (const [key, title] of [
    ["rudder", "Rudders (upper and lower)"],
    ["stern_plane", "Stern planes (port and starboard)"],
  ]) {
    const box = el("fieldset", { class: "sub grid" }, el("legend", { text: title }));
    box.append(checkField(`design:fins.${key}.present`, "fitted"));
    for (const [name, label, unit, step] of FIN) box.append(numberField(`design:fins.${key}.${name}`, label, unit, { step }));
    q("#fin-fields").append(box);
  }
  q("#fin-fields").append(
    el(
      "div",
      { class: "grid" },
      numberField("design:fins.max_deflection_deg", "Max deflection", "deg"),
      numberField("design:fins.max_rate_deg_s", "Max rate", "deg/s"),
    ),
  );
  const sections = el("div", { class: "radios", role: "radiogroup", "aria-label": "Wing section profile" });
  for (const [value, label] of [["ELLIPSE", "Ellipse"], ["NACA0009", "NACA 0009"], ["NACA0012", "NACA 0012"], ["NACA0015", "NACA 0015"]]) {
    const id = inputId(value);
    sections.append(
      el("span", { class: "radio" },
        el("input", { type: "radio", name: "fin-section", id, value, "data-path": "design:fins.section" }),
        el("label", { for: id, text: label })),
    );
  }
  sections.append(el("p", { class: "field-error", role: "alert", hidden: true }));
  q("#section-fields").append(sections);
  q("#propeller-fields").append(
    numberField("design:propeller.diameter_m", "Diameter D_p", "m"),
    numberField("design:propeller.kt[0]", "k0", "–"),
    numberField("design:propeller.kt[1]", "k1", "–"),
    numberField("design:propeller.kt[2]", "k2", "–"),
    numberField("design:propeller.wake_fraction", "Wake fraction w", "–"),
    numberField("design:propeller.thrust_deduction", "Thrust deduction t", "–"),
  );
  q("#fluid-fields").append(
    numberField("design:fluid.density_kg_m3", "Density ρ", "kg/m³"),
    numberField("design:fluid.gravity_m_s2", "Gravity g", "m/s²"),
    numberField("design:fluid.kinematic_viscosity_m2_s", "Kinematic viscosity ν", "m²/s"),
    numberField("scenario:duration_s", "Time", "s"),
    numberField("scenario:dt_s", "Time step", "s"),
    numberField("scenario:output_every", "Output every", "steps", { step: 1 }),
    selectField("scenario:integrator", "Integrator", ["rk4", "dopri5"]),
    numberField("scenario:initial_depth_m", "Initial depth", "m"),
    numberField("scenario:initial_heading_deg", "Initial heading", "deg"),
  );
  q("#current-fields").append(
    selectField("scenario:current.mode", "Current", [
      { value: "constant", label: "constant" },
      { value: "profile", label: "depth profile" },
    ]),
    numberField("scenario:current.speed_m_s", "Speed", "m/s"),
    numberField("scenario:current.direction_deg", "Towards (from north)", "deg"),
    textField("scenario:current.profile", "Profile: depth [m]  speed [m/s]  towards [deg], one a line", {
      rows: 3,
      placeholder: "0 0.2 90\n10 0.1 45",
    }),
  );
  q("#maneuver-type").append(
    selectField("scenario:maneuver.type", "Maneuver type", [
      { value: "turning", label: "turning circle" },
      { value: "depth_change", label: "depth change" },
      { value: "helical", label: "helical descent" },
      { value: "zigzag", label: "zigzag" },
      { value: "schedule", label: "deflection schedule" },
      { value: "straight", label: "straight run" },
    ]),
  );
  const mroot = q("#maneuver-fields");
  for (const [kind, fields] of Object.entries(MANEUVERS)) {
    const box = el("div", { class: "grid maneuver", "data-maneuver": kind, hidden: true });
    for (const [key, label, unit, , cols] of fields) {
      const path = `scenario:maneuver.${kind}.${key}`;
      if (unit === "check") box.append(checkField(path, label));
      else if (unit === "table") {
        const node = textField(path, label, { rows: 4 });
        node.querySelector("textarea").dataset.columns = cols.join(",");
        box.append(node);
      } else if (Array.isArray(unit)) box.append(selectField(path, label, unit));
      else box.append(numberField(path, label, unit));
    }
    mroot.append(box);
  }
}

// ---- reading and filling -----------------------------------------------------------------

function input(root, path) {
  return root.querySelector(`[data-path="${CSS.escape(path)}"]`);
}

function num(root, path) {
  const node = input(root, path);
  if (!node || node.value.trim() === "") return null;
  const value = Number(node.value);
  return Number.isFinite(value) ? value : node.value; // the API names a non-number
}

function val(root, path) {
  return input(root, path)?.value ?? "";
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

function formatTable(rows, columns) {
  return (rows || []).map((r) => columns.map((c) => r[c] ?? "").join(" ")).join("\n");
}

export function parseOverride(text) {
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
  const hull = { family, length_m: num(root, "design:hull.length_m"), diameter_m: num(root, "design:hull.diameter_m") };
  const fam = families.find((f) => f.name === family);
  if (fam?.parameters.length) {
    hull[family] = {};
    for (const p of fam.parameters) {
      const v = num(root, `design:hull.${family}.${p.name}`);
      if (v !== null) hull[family][p.name] = v;
    }
  }
  if (family === "offsets") {
    const rows = parseTable(val(root, "design:hull.offsets"), ["x_m", "r_m"]);
    hull.offsets = { x_m: rows.map((r) => r.x_m), r_m: rows.map((r) => r.r_m) };
  }
  const inertia = ["ixx", "iyy", "izz"].map((k) => num(root, `design:mass.inertia_kg_m2.${k}`));
  const fins = {
    section: root.querySelector('[data-path="design:fins.section"]:checked')?.value || "NACA0012",
    max_deflection_deg: num(root, "design:fins.max_deflection_deg"),
    max_rate_deg_s: num(root, "design:fins.max_rate_deg_s"),
  };
  for (const key of ["rudder", "stern_plane"]) {
    if (!input(root, `design:fins.${key}.present`).checked) {
      fins[key] = null;
      continue;
    }
    fins[key] = {};
    for (const [name] of FIN) fins[key][name] = num(root, `design:fins.${key}.${name}`);
  }
  const hydro = {};
  for (const [key] of HYDRO) {
    const v = val(root, `design:hydro.${key}`);
    if (v) hydro[key] = v;
  }
  const far = num(root, "design:hydro.fin_aspect_ratio_factor");
  if (far !== null) hydro.fin_aspect_ratio_factor = far;
  const imported = root.querySelector("#hydro-imported").checked;
  const doc = {
    name: val(root, "design:name") || "unnamed",
    hull,
    mass: {
      mass_kg: num(root, "design:mass.mass_kg"),
      xg_m: num(root, "design:mass.xg_m") ?? 0,
      zg_m: num(root, "design:mass.zg_m") ?? 0,
      inertia_kg_m2: inertia.every((v) => v === null) ? null : { ixx: inertia[0], iyy: inertia[1], izz: inertia[2] },
    },
    fins,
    propeller: {
      diameter_m: num(root, "design:propeller.diameter_m"),
      kt: [0, 1, 2].map((i) => num(root, `design:propeller.kt[${i}]`)),
      wake_fraction: num(root, "design:propeller.wake_fraction") ?? 0,
      thrust_deduction: num(root, "design:propeller.thrust_deduction") ?? 0,
    },
    fluid: {
      density_kg_m3: num(root, "design:fluid.density_kg_m3"),
      gravity_m_s2: num(root, "design:fluid.gravity_m_s2"),
      kinematic_viscosity_m2_s: num(root, "design:fluid.kinematic_viscosity_m2_s"),
    },
    method: val(root, "design:method"),
    speed_m_s: num(root, "design:speed_m_s"),
    derivatives_override: imported ? parseOverride(val(root, "design:derivatives_override")) : {},
  };
  if (Object.keys(hydro).length) doc.hydro = hydro;
  if (root.dataset.description) doc.description = root.dataset.description;
  return doc;
}

export function readScenario(root) {
  const kind = val(root, "scenario:maneuver.type");
  const maneuver = { type: kind };
  for (const [key, , unit, , cols] of MANEUVERS[kind]) {
    const path = `scenario:maneuver.${kind}.${key}`;
    if (unit === "check") maneuver[key] = input(root, path).checked;
    else if (unit === "table") maneuver[key] = parseTable(val(root, path), cols);
    else if (Array.isArray(unit)) maneuver[key] = val(root, path);
    else {
      const v = num(root, path);
      if (v !== null) maneuver[key] = v;
    }
  }
  const current =
    val(root, "scenario:current.mode") === "profile"
      ? { profile: parseTable(val(root, "scenario:current.profile"), ["depth_m", "speed_m_s", "direction_deg"]) }
      : { speed_m_s: num(root, "scenario:current.speed_m_s") ?? 0, direction_deg: num(root, "scenario:current.direction_deg") ?? 0 };
  const doc = { maneuver, current };
  for (const key of ["duration_s", "dt_s", "output_every", "initial_depth_m", "initial_heading_deg"]) {
    const v = num(root, `scenario:${key}`);
    if (v !== null) doc[key] = v;
  }
  doc.integrator = val(root, "scenario:integrator") || "rk4";
  return doc;
}

function set(root, path, value) {
  const node = input(root, path);
  if (!node) return;
  if (node.type === "checkbox") node.checked = Boolean(value);
  else node.value = value === null || value === undefined ? "" : String(value);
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
  if (h.offsets) set(root, "design:hull.offsets", h.offsets.x_m.map((x, i) => `${x} ${h.offsets.r_m[i]}`).join("\n"));
  const m = doc.mass || {};
  set(root, "design:mass.mass_kg", m.mass_kg);
  set(root, "design:mass.xg_m", m.xg_m ?? 0);
  set(root, "design:mass.zg_m", m.zg_m ?? 0);
  for (const k of ["ixx", "iyy", "izz"]) set(root, `design:mass.inertia_kg_m2.${k}`, m.inertia_kg_m2?.[k]);
  set(root, "design:speed_m_s", doc.speed_m_s ?? 1.0);
  const fins = doc.fins || {};
  for (const key of ["rudder", "stern_plane"]) {
    const fin = fins[key];
    set(root, `design:fins.${key}.present`, Boolean(fin));
    const fallback = FIG5_DESIGN.fins[key];
    for (const [name] of FIN) set(root, `design:fins.${key}.${name}`, (fin || fallback)[name] ?? fallback[name]);
  }
  set(root, "design:fins.max_deflection_deg", fins.max_deflection_deg ?? 15);
  set(root, "design:fins.max_rate_deg_s", fins.max_rate_deg_s ?? 30);
  for (const r of root.querySelectorAll('[data-path="design:fins.section"]')) r.checked = r.value === (fins.section || "NACA0012");
  const p = doc.propeller || {};
  set(root, "design:propeller.diameter_m", p.diameter_m);
  (p.kt || [0.28, -0.22, -0.015]).forEach((k, i) => set(root, `design:propeller.kt[${i}]`, k));
  set(root, "design:propeller.wake_fraction", p.wake_fraction ?? 0);
  set(root, "design:propeller.thrust_deduction", p.thrust_deduction ?? 0);
  const fl = doc.fluid || {};
  set(root, "design:fluid.density_kg_m3", fl.density_kg_m3 ?? 1026);
  set(root, "design:fluid.gravity_m_s2", fl.gravity_m_s2 ?? 9.81);
  set(root, "design:fluid.kinematic_viscosity_m2_s", fl.kinematic_viscosity_m2_s ?? 1.19e-6);
  set(root, "design:method", doc.method || "seed");
  const hydro = doc.hydro || {};
  for (const [key] of HYDRO) set(root, `design:hydro.${key}`, hydro[key] ?? "");
  set(root, "design:hydro.fin_aspect_ratio_factor", hydro.fin_aspect_ratio_factor);
  const override = doc.derivatives_override || {};
  const imported = Object.keys(override).length > 0;
  root.querySelector("#hydro-imported").checked = imported;
  root.querySelector("#hydro-computed").checked = !imported;
  set(root, "design:derivatives_override", imported ? JSON.stringify(override, null, 1) : "");
}

export function fillScenario(root, doc) {
  const m = doc.maneuver || { type: "turning" };
  set(root, "scenario:maneuver.type", m.type);
  for (const [kind, fields] of Object.entries(MANEUVERS)) {
    for (const [key, , unit, dflt, cols] of fields) {
      const path = `scenario:maneuver.${kind}.${key}`;
      const given = kind === m.type && key in m ? m[key] : undefined;
      if (unit === "table") set(root, path, given ? formatTable(given, cols) : dflt);
      else set(root, path, given ?? dflt);
    }
  }
  const c = doc.current || {};
  set(root, "scenario:current.mode", c.profile ? "profile" : "constant");
  set(root, "scenario:current.speed_m_s", c.speed_m_s ?? 0);
  set(root, "scenario:current.direction_deg", c.direction_deg ?? 0);
  set(root, "scenario:current.profile", c.profile ? formatTable(c.profile, ["depth_m", "speed_m_s", "direction_deg"]) : "");
  for (const key of ["duration_s", "dt_s", "output_every", "initial_depth_m", "initial_heading_deg"]) {
    set(root, `scenario:${key}`, doc[key] ?? TURNING_SCENARIO[key] ?? "");
  }
  set(root, "scenario:integrator", doc.integrator || "rk4");
}

// ---- errors next to their field ------------------------------------------------------------

export function clearErrors(root, doc) {
  for (const node of root.querySelectorAll(doc ? `[data-path^="${doc}:"]` : "[data-path]")) {
    node.removeAttribute("aria-invalid");
    const err = errorNode(node);
    if (err) {
      err.hidden = true;
      err.textContent = "";
    }
  }
}

function errorNode(node) {
  return node.closest(".field, .radios")?.querySelector(".field-error");
}

// The input a problem's field names: the exact path, else its nearest named parent
// ("design:hull.offsets.x_m[2]" → "design:hull.offsets"); a maneuver key lives under its type.
export function inputFor(root, path) {
  const [doc, rest] = path.split(":");
  let p = rest;
  const kind = val(root, "scenario:maneuver.type");
  while (p) {
    const candidates = [`${doc}:${p}`];
    if (doc === "scenario" && p.startsWith("maneuver.") && p !== "maneuver.type") {
      candidates.unshift(`scenario:maneuver.${kind}.${p.slice(9)}`);
    }
    if (doc === "design" && /^fins\.(rudder|stern_plane)$/.test(p)) candidates.push(`${doc}:${p}.present`);
    if (doc === "scenario" && p === "current") candidates.push("scenario:current.mode");
    for (const c of candidates) {
      const node = input(root, c);
      if (node) return node;
    }
    const cut = Math.max(p.lastIndexOf("."), p.lastIndexOf("["));
    if (cut < 0) break;
    p = p.slice(0, cut);
  }
  return null;
}

// Show ``message`` next to the field that ``path`` names; false when no input shows it.
export function showError(root, path, message) {
  const node = inputFor(root, path);
  if (!node) return false;
  node.setAttribute("aria-invalid", "true");
  const err = errorNode(node);
  if (err) {
    err.textContent = message;
    err.hidden = false;
  }
  const box = node.closest("details");
  if (box) box.open = true;
  return true;
}

// The form path of a problem's field, by the route that answered it.
export function problemPath(field, context) {
  if (!field) return null;
  if (context === "job") {
    if (field.startsWith("scenario.design.")) return `design:${field.slice(16)}`;
    if (field.startsWith("scenario.")) return `scenario:${field.slice(9)}`;
    return null;
  }
  return `design:${field.replace(/^body\./, "")}`;
}
