// The core's catalogs, read once at start: the hull families, the fin sections, the hydro switches,
// the design's declared fields (their defaults), the scenario's and the current's settings, the
// maneuvers (their settings, defaults and durations), a run's trajectory columns (their units, for
// the plots' axes), and the shipped design and scenario the form starts from (GET /catalog/…). The
// GUI keeps no copy of them.

export const DEMO_DESIGN = "fig5-myring"; // the paper's Fig. 5 inputs
export const DEMO_SCENARIO = "turning"; // and its turning maneuver (section 6.1)

export const catalog = { families: [], sections: [], switches: [], designFields: [], scenarioSettings: null, maneuvers: [], columns: [], sweepModes: [], design: null, scenario: null };

export async function loadCatalog(api) {
  const [families, sections, switches, designFields, scenarioSettings, maneuvers, columns, sweepModes, designs, scenarios] = await Promise.all(
    ["hull-families", "fin-sections", "hydro-switches", "design-fields", "scenario-settings", "maneuvers", "trajectory-columns", "sweep-modes", "designs", "scenarios"].map((what) =>
      api.get(`/catalog/${what}`),
    ),
  );
  const named = (list, name) => list.find((d) => d.name === name)?.document ?? null;
  Object.assign(catalog, { families, sections, switches, designFields, scenarioSettings, maneuvers, columns, sweepModes, design: named(designs, DEMO_DESIGN), scenario: named(scenarios, DEMO_SCENARIO) });
  return catalog;
}

// The unit of a trajectory column ("r_deg_s": deg/s, as written for a label), GET /catalog/trajectory-columns.
export function columnUnit(name) {
  return shownUnit(catalog.columns.find((c) => c.name === name).unit);
}

// An axis title: ``text`` and the unit of the trajectory columns ``names`` that it shows ("depth [m]").
export function axisLabel(text, ...names) {
  const units = [...new Set(names.map(columnUnit))].join(", ");
  return text ? `${text} [${units}]` : `[${units}]`;
}

// The declared field of the design at a dotted path ("fins.max_rate_deg_s"), or undefined.
export function designField(path) {
  return catalog.designFields.find((f) => f.path === path);
}

// The scenario's own setting ``name`` ("integrator"), or a constant current's ("current.speed_m_s").
export function scenarioSetting(name) {
  const [group, key] = name.startsWith("current.") ? ["current", name.slice(8)] : ["settings", name];
  return catalog.scenarioSettings[group].find((s) => s.name === key);
}

// The unit of a design input ("design:propeller.kt[1]") as its declared field gives it, for a label.
export function designUnit(path) {
  return shownUnit(designField(path.replace(/^design:/, "").replace(/\[\d+\]$/, "")).unit);
}

// A core unit written for a label: "kg/m^3" as kg/m³, "kg*m^2" as kg m², "-" as –.
export function shownUnit(unit) {
  return unit === "-" ? "–" : unit.replace(/\^2/g, "²").replace(/\^3/g, "³").replace(/\*/g, " ");
}

// The catalog's entry of a maneuver type (its settings, duration_s, metrics), or undefined.
export function maneuverEntry(type) {
  return catalog.maneuvers.find((m) => m.type === type);
}

// The input path of a maneuver's setting: each maneuver type has its own box of inputs.
export function settingPath(type, setting) {
  return `scenario:maneuver.${type}.${setting.name}`;
}
