// The paper's Fig. 5 inputs (auvsim_core/data/designs/fig5-myring.json), its turning maneuver, and a
// duration for each kind of maneuver (the form's Time when the maneuver type changes).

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

export const MANEUVER_DURATION = { turning: 250, depth_change: 150, helical: 75, zigzag: 120, schedule: 90, straight: 60 };
