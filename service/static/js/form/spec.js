// The inputs of the form as data (the hydro switches come from GET /catalog/hydro-switches, the
// maneuvers and their settings from GET /catalog/maneuvers): a fin's planform and the plain sections
// (hull and mass, propeller, fluid and run). A row's unit says the kind of input: a unit, a number;
// "check", a checkbox; "table", a textarea of rows; a list, a select.

// [key, label, unit, step]
export const FIN = [
  ["area_m2", "Area", "m²", 0.0001],
  ["span_m", "Span", "m", 0.001],
  ["taper_ratio", "Taper ratio", "–", 0.05],
  ["sweep_deg", "Sweep", "deg", 1],
  ["position_from_nose_m", "Position from nose", "m", 0.01],
];

// The sections without a rule of their own, by the id of their box: [path, label, unit, step].
export const SECTIONS = {
  "#hull-fields": [
    ["design:hull.length_m", "Length L", "m"],
    ["design:hull.diameter_m", "Diameter D", "m"],
    ["design:mass.mass_kg", "Mass (blank: neutrally buoyant)", "kg"],
    ["design:mass.xg_m", "CG ahead of CB, x_G", "m"],
    ["design:mass.zg_m", "CG below CB, z_G", "m"],
    ["design:speed_m_s", "Speed", "m/s"],
    ["design:mass.inertia_kg_m2.ixx", "Ixx (blank: ITTC estimate)", "kg m²"],
    ["design:mass.inertia_kg_m2.iyy", "Iyy", "kg m²"],
    ["design:mass.inertia_kg_m2.izz", "Izz", "kg m²"],
  ],
  "#propeller-fields": [
    ["design:propeller.diameter_m", "Diameter D_p", "m"],
    ["design:propeller.kt[0]", "k0", "–"],
    ["design:propeller.kt[1]", "k1", "–"],
    ["design:propeller.kt[2]", "k2", "–"],
    ["design:propeller.wake_fraction", "Wake fraction w", "–"],
    ["design:propeller.thrust_deduction", "Thrust deduction t", "–"],
  ],
  "#fluid-fields": [
    ["design:fluid.density_kg_m3", "Density ρ", "kg/m³"],
    ["design:fluid.gravity_m_s2", "Gravity g", "m/s²"],
    ["design:fluid.kinematic_viscosity_m2_s", "Kinematic viscosity ν", "m²/s"],
    ["scenario:duration_s", "Time", "s"],
    ["scenario:dt_s", "Time step", "s"],
    ["scenario:output_every", "Output every", "steps", 1],
    ["scenario:integrator", "Integrator", ["rk4", "dopri5"]],
    ["scenario:initial_depth_m", "Initial depth", "m"],
    ["scenario:initial_heading_deg", "Initial heading", "deg"],
  ],
};
