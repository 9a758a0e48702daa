// The core's catalogs, read once at start: the hull families, the hydro switches, the maneuvers
// (their settings, defaults and durations), and the shipped design and scenario the form starts
// from (GET /catalog/…). The GUI keeps no copy of them.

export const DEMO_DESIGN = "fig5-myring"; // the paper's Fig. 5 inputs
export const DEMO_SCENARIO = "turning"; // and its turning maneuver (section 6.1)

export const catalog = { families: [], switches: [], maneuvers: [], design: null, scenario: null };

export async function loadCatalog(api) {
  const [families, switches, maneuvers, designs, scenarios] = await Promise.all(
    ["hull-families", "hydro-switches", "maneuvers", "designs", "scenarios"].map((what) => api.get(`/catalog/${what}`)),
  );
  const named = (list, name) => list.find((d) => d.name === name)?.document ?? null;
  Object.assign(catalog, { families, switches, maneuvers, design: named(designs, DEMO_DESIGN), scenario: named(scenarios, DEMO_SCENARIO) });
  return catalog;
}

// The catalog's entry of a maneuver type (its settings, duration_s, metrics), or undefined.
export function maneuverEntry(type) {
  return catalog.maneuvers.find((m) => m.type === type);
}

// The input path of a maneuver's setting: each maneuver type has its own box of inputs.
export function settingPath(type, setting) {
  return `scenario:maneuver.${type}.${setting.name}`;
}
