// The inputs of the form as data (the hydro switches come from GET /catalog/hydro-switches, the
// maneuvers and their settings from GET /catalog/maneuvers): a fin's planform and the plain sections
// (hull and mass, propeller, fluid and run). A row's unit says the kind of input: a unit, a number;
// "check", a checkbox; "table", a textarea of rows; a list, a select.

// [key, label, step]; the unit is the core's (GET /catalog/design-fields)
export const FIN = [
  ["area_m2", "Area", 0.0001],
  ["span_m", "Span", 0.001],
  ["taper_ratio", "Taper ratio", 0.05],
  ["sweep_deg", "Sweep", 1],
  ["position_from_nose_m", "Position from nose", 0.01],
];

// The sections without a rule of their own, by the id of their box: [path, label, unit, step]; a
// null unit is the declared field's or setting's (GET /catalog/design-fields, /catalog/scenario-settings).
export const SECTIONS = {
  "#hull-fields": [
    ["design:hull.length_m", "Length L", null],
    ["design:hull.diameter_m", "Diameter D", null],
    ["design:mass.mass_kg", "Mass (blank: neutrally buoyant)", null],
    ["design:mass.xg_m", "CG ahead of CB, x_G", null],
    ["design:mass.zg_m", "CG below CB, z_G", null],
    ["design:speed_m_s", "Speed", null],
    ["design:mass.inertia_kg_m2.ixx", "Ixx (blank: ITTC estimate)", null],
    ["design:mass.inertia_kg_m2.iyy", "Iyy", null],
    ["design:mass.inertia_kg_m2.izz", "Izz", null],
  ],
  "#propeller-fields": [
    ["design:propeller.diameter_m", "Diameter D_p", null],
    ["design:propeller.kt[0]", "k0", null],
    ["design:propeller.kt[1]", "k1", null],
    ["design:propeller.kt[2]", "k2", null],
    ["design:propeller.wake_fraction", "Wake fraction w", null],
    ["design:propeller.thrust_deduction", "Thrust deduction t", null],
  ],
  "#fluid-fields": [
    ["design:fluid.density_kg_m3", "Density ρ", null],
    ["design:fluid.gravity_m_s2", "Gravity g", null],
    ["design:fluid.kinematic_viscosity_m2_s", "Kinematic viscosity ν", null],
    ["scenario:duration_s", "Time", null],
    ["scenario:dt_s", "Time step", null],
    ["scenario:output_every", "Output every", "steps", 1],
    ["scenario:integrator", "Integrator", null],
    ["scenario:initial_depth_m", "Initial depth", null],
    ["scenario:initial_heading_deg", "Initial heading", null],
  ],
};
