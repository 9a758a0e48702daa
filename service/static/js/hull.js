// The live side view and cross-section of the hull with its C-type fins (SVG), drawn from the
// profile of POST /geometry and the fin planforms of the design document.

import { designField, shownUnit } from "./form/catalog.js";

const NS = "http://www.w3.org/2000/svg";

function svg(tag, attrs = {}) {
  const node = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  return node;
}

function radiusAt(profile, x) {
  const xs = profile.x_m;
  const rs = profile.r_m;
  if (x <= xs[0]) return rs[0];
  for (let i = 1; i < xs.length; i++) {
    if (x <= xs[i]) {
      const f = (x - xs[i - 1]) / (xs[i] - xs[i - 1] || 1);
      return rs[i - 1] + f * (rs[i] - rs[i - 1]);
    }
  }
  return rs[rs.length - 1];
}

// Root chord, tip chord and leading-edge offset of the tip of a trapezoidal fin [m].
function planform(fin) {
  const taper = fin.taper_ratio ?? designField("fins.rudder.taper_ratio").default; // the core's, when left out
  const root = (2 * fin.area_m2) / (fin.span_m * (1 + taper));
  const tip = taper * root;
  const sweep = Math.tan(((fin.sweep_deg ?? designField("fins.rudder.sweep_deg").default) * Math.PI) / 180) * fin.span_m;
  return { root, tip, sweep };
}

export function drawHull(sideEl, sectionEl, geometry, design) {
  const { profile } = geometry;
  const L = geometry.length_m;
  const R = geometry.diameter_m / 2;
  const fins = design.fins || {};
  const span = Math.max(fins.rudder?.span_m || 0, fins.stern_plane?.span_m || 0);
  const H = R + span + 0.02 * L;
  const pad = 0.03 * L;
  // side view: x to the right (nose at the left), z down
  sideEl.replaceChildren();
  sideEl.setAttribute("viewBox", `${-pad} ${-H - pad} ${L + 2 * pad} ${2 * (H + pad)}`);
  const top = profile.x_m.map((x, i) => `${x},${-profile.r_m[i]}`);
  const bottom = profile.x_m.map((x, i) => `${x},${profile.r_m[i]}`).reverse();
  sideEl.append(svg("line", { x1: -pad, y1: 0, x2: L + pad, y2: 0, class: "axis" }));
  sideEl.append(svg("polygon", { points: [...top, ...bottom].join(" "), class: "hull" }));
  for (const [fin, cls] of [[fins.rudder, "rudder"], [fins.stern_plane, "plane"]]) {
    if (!fin?.area_m2 || !fin?.span_m || !fin?.position_from_nose_m) continue;
    const { root, tip, sweep } = planform(fin);
    const le = fin.position_from_nose_m - root / 2;
    const r = radiusAt(profile, fin.position_from_nose_m);
    if (cls === "rudder") {
      for (const s of [-1, 1]) {
        const pts = [
          [le, s * r],
          [le + sweep, s * (r + fin.span_m)],
          [le + sweep + tip, s * (r + fin.span_m)],
          [le + root, s * r],
        ];
        sideEl.append(svg("polygon", { points: pts.map((p) => p.join(",")).join(" "), class: "fin rudder" }));
      }
    } else {
      // the stern planes lie in the horizontal plane: seen edge-on, their root chord along the axis
      const t = Math.max(0.004 * L, 0.12 * root * 0.12);
      sideEl.append(svg("rect", { x: le, y: -t / 2, width: root, height: t, class: "fin plane" }));
    }
  }
  const cb = geometry.cb_from_nose_m;
  const xg = design.mass?.xg_m ?? designField("mass.xg_m").default; // the core's, when left out
  const mark = 0.012 * L;
  sideEl.append(svg("circle", { cx: cb, cy: 0, r: mark, class: "cb" }));
  const cg = svg("circle", { cx: cb - xg, cy: design.mass?.zg_m ?? designField("mass.zg_m").default, r: mark * 0.7, class: "cg" });
  sideEl.append(cg);
  const label = (x, y, text) => {
    const t = svg("text", { x, y, class: "svg-label", "font-size": 0.035 * L });
    t.textContent = text;
    sideEl.append(t);
  };
  label(cb + mark * 1.5, -mark * 1.5, "CB");
  const unit = (key) => shownUnit(geometry.units[key]); // the geometry answer's
  label(0, H + pad * 0.6, `L = ${L.toFixed(3)} ${unit("length_m")}, D = ${geometry.diameter_m.toFixed(3)} ${unit("diameter_m")}`);

  // cross-section seen from aft: hull circle, rudders up and down, stern planes to the sides
  const S = R + span;
  const p2 = 0.1 * S;
  sectionEl.replaceChildren();
  sectionEl.setAttribute("viewBox", `${-S - p2} ${-S - p2} ${2 * (S + p2)} ${2 * (S + p2)}`);
  sectionEl.append(svg("circle", { cx: 0, cy: 0, r: R, class: "hull" }));
  for (const [fin, cls, dir] of [
    [fins.rudder, "rudder", [0, 1]],
    [fins.stern_plane, "plane", [1, 0]],
  ]) {
    if (!fin?.span_m || !fin?.position_from_nose_m) continue;
    const r = radiusAt(profile, fin.position_from_nose_m);
    const t = Math.max(0.06 * R, 0.012 * S);
    for (const s of [-1, 1]) {
      const [dx, dy] = dir;
      const x = dx ? (s > 0 ? r : -r - fin.span_m) : -t / 2;
      const y = dy ? (s > 0 ? r : -r - fin.span_m) : -t / 2;
      sectionEl.append(
        svg("rect", { x, y, width: dx ? fin.span_m : t, height: dy ? fin.span_m : t, class: `fin ${cls}` }),
      );
    }
  }
}
