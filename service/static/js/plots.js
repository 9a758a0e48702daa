// The result panels: time series with the vendored uPlot, the plan view as an equal-aspect x–y
// canvas plot, and a 3-D projection of the path that the user rotates (drag, or the arrow keys).
// Every panel takes one or more runs, so that the comparison overlays them on the same axes.

import uPlot from "../vendor/uplot/uPlot.esm.js";
import { axisLabel, columnUnit } from "./form/catalog.js";

export const COLORS = ["#1f5fa8", "#c8421b", "#2a8a3e", "#8a3fb0", "#b08a00", "#127f8a", "#555"];
export const DASH = [[], [6, 4], [2, 3], [10, 3, 2, 3]];

// Each panel: title, y-axis title, series [key, label]; a second axis where the units differ. An
// axis's unit is its series' (GET /catalog/trajectory-columns): ``axisLabel``.
export const PANELS = [
  { id: "depth", title: "Depth and pitch", y: "depth", series: [["z_m", "depth z"]], y2: "pitch θ", series2: [["theta_deg", "pitch θ"]], invert: true },
  { id: "speed", title: "Axial velocity and speed", y: "", series: [["u_m_s", "axial u"], ["speed_water_m_s", "speed U"]] },
  { id: "angles", title: "Drift angle and effective fin angles", y: "", series: [["drift_deg", "drift β"], ["rudder_eff_deg", "rudder, effective"], ["stern_eff_deg", "stern planes, effective"]] },
  { id: "rates", title: "Yaw and pitch rate", y: "", series: [["r_deg_s", "yaw rate r"], ["q_deg_s", "pitch rate q"]] },
];

// The title of a panel's axis ``y`` or ``y2``, its series' unit in brackets.
const panelAxis = (panel, axis) => axisLabel(panel[axis], ...panel[axis === "y" ? "series" : "series2"].map(([k]) => k));

export function width(el) {
  return Math.max(260, Math.floor(el.clientWidth || el.parentElement?.clientWidth || 480) - 4);
}

// runs: [{label, data: plot-data}] ; returns the uPlot instances.
export function drawTimeSeries(container, runs, charts = []) {
  for (const c of charts) c.destroy();
  container.replaceChildren();
  const out = [];
  for (const panel of PANELS) {
    const box = document.createElement("figure");
    box.className = "chart";
    box.dataset.panel = panel.id;
    const cap = document.createElement("figcaption");
    cap.textContent = panel.title;
    box.append(cap);
    container.append(box);
    const tables = [];
    const series = [{ label: axisLabel("t", "t_s") }];
    const all = [...panel.series.map((s) => [...s, "y"]), ...(panel.series2 || []).map((s) => [...s, "y2"])];
    runs.forEach((run, ri) => {
      const s = run.data.series;
      const keys = all.filter(([k]) => s[k]);
      tables.push([s.t_s, ...keys.map(([k]) => s[k].map((v) => (v === null ? null : v)))]);
      keys.forEach(([, label, scale], si) => {
        const color = runs.length > 1 ? COLORS[ri % COLORS.length] : COLORS[(si + (scale === "y2" ? 3 : 0)) % COLORS.length];
        series.push({
          label: runs.length > 1 ? `${label} · ${run.label}` : label,
          stroke: color,
          width: 1.6,
          dash: runs.length > 1 ? DASH[si % DASH.length] : scale === "y2" ? [6, 4] : DASH[si % DASH.length],
          scale,
          spanGaps: true,
          value: (u, v) => (v === null || v === undefined ? "–" : v.toFixed(3)),
        });
      });
    });
    const data = tables.length === 1 ? tables[0] : uPlot.join(tables);
    const points = data[0].length;
    box.dataset.points = String(points);
    const axes = [
      { label: axisLabel("time", "t_s"), stroke: "#333", grid: { stroke: "#e3e6ea" } },
      { label: panelAxis(panel, "y"), scale: "y", stroke: "#333", grid: { stroke: "#e3e6ea" }, size: 56 },
    ];
    const scales = { x: { time: false }, y: { dir: panel.invert ? -1 : 1 } };
    if (panel.series2) {
      axes.push({ label: panelAxis(panel, "y2"), scale: "y2", side: 1, stroke: "#555", grid: { show: false }, size: 56 });
      scales.y2 = {};
    }
    box.dataset.axes = axes.map((a) => a.label).join(" | "); // uPlot draws them on its canvas
    const chart = new uPlot(
      { width: width(box), height: 230, series, axes, scales, legend: { live: true }, cursor: { drag: { x: true, y: false } } },
      data,
      box,
    );
    out.push(chart);
  }
  return out;
}

// Equal-aspect x–y plot (plan view: east to the right, north up) on a canvas; ``fans`` (an
// uncertainty study's, one per run, or null): each run's median path dotted, with the 5–95 % band
// of east y and of north x as a cross at every few rows (the fan bands them apart: a cross, not a
// region).
export function drawPlan(canvas, runs, fans = []) {
  const ctx = setup(canvas);
  const { w, h } = canvas.dataset;
  const W = Number(w);
  const Hh = Number(h);
  const paths = runs.map((r) => ({ xs: r.data.series.y_m, ys: r.data.series.x_m }));
  const edges = fans.filter(Boolean).flatMap((f) => ["p05", "p95"].map((p) => ({ xs: f.y_m[p], ys: f.x_m[p] })));
  let [x0, x1, y0, y1] = bounds([...paths, ...edges]);
  const m = { l: 56, r: 14, t: 14, b: 40 };
  const sx = (W - m.l - m.r) / (x1 - x0 || 1);
  const sy = (Hh - m.t - m.b) / (y1 - y0 || 1);
  const s = Math.min(sx, sy);
  const cx = (x0 + x1) / 2;
  const cy = (y0 + y1) / 2;
  x0 = cx - (W - m.l - m.r) / (2 * s);
  x1 = cx + (W - m.l - m.r) / (2 * s);
  y0 = cy - (Hh - m.t - m.b) / (2 * s);
  y1 = cy + (Hh - m.t - m.b) / (2 * s);
  const X = (x) => m.l + (x - x0) * s;
  const Y = (y) => Hh - m.b - (y - y0) * s;
  const titles = [axisLabel("east y", "y_m"), axisLabel("north x", "x_m")];
  axesBox(ctx, m, W, Hh, [x0, x1], [y0, y1], X, Y, ...titles);
  canvas.dataset.axes = titles.join(" | ");
  paths.forEach((p, i) => {
    ctx.strokeStyle = COLORS[i % COLORS.length];
    ctx.lineWidth = 1.8;
    ctx.setLineDash(runs.length > 1 ? DASH[i % DASH.length] : []);
    line(ctx, p.xs.map(X), p.ys.map(Y));
    ctx.setLineDash([]);
    ctx.fillStyle = ctx.strokeStyle;
    ctx.beginPath();
    ctx.arc(X(p.xs[0]), Y(p.ys[0]), 3.5, 0, 2 * Math.PI);
    ctx.fill();
  });
  let crosses = 0;
  fans.forEach((f, i) => {
    if (!f) return;
    ctx.strokeStyle = COLORS[i % COLORS.length];
    ctx.globalAlpha = 0.6;
    ctx.lineWidth = 1.2;
    ctx.setLineDash([2, 3]);
    line(ctx, f.y_m.p50.map(X), f.x_m.p50.map(Y));
    ctx.setLineDash([]);
    const every = Math.max(1, Math.ceil(f.t_s.length / 12));
    for (let k = every; k < f.t_s.length; k += every) {
      ctx.beginPath();
      ctx.moveTo(X(f.y_m.p05[k]), Y(f.x_m.p50[k]));
      ctx.lineTo(X(f.y_m.p95[k]), Y(f.x_m.p50[k]));
      ctx.moveTo(X(f.y_m.p50[k]), Y(f.x_m.p05[k]));
      ctx.lineTo(X(f.y_m.p50[k]), Y(f.x_m.p95[k]));
      ctx.stroke();
      crosses++;
    }
    ctx.globalAlpha = 1;
  });
  legend(ctx, runs, W - m.r, m.t);
  canvas.dataset.points = String(paths.reduce((n, p) => n + p.xs.length, 0));
  canvas.dataset.crosses = String(crosses);
}

// A canvas sized to its parent's width (its height from ``height-css``) at the screen's pixel ratio,
// cleared to white; its CSS size in ``dataset.w`` and ``dataset.h``.
export function setup(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(260, canvas.parentElement.clientWidth - 4);
  const h = Number(canvas.getAttribute("height-css") || 320);
  canvas.style.width = `${w}px`;
  canvas.style.height = `${h}px`;
  canvas.width = w * dpr;
  canvas.height = h * dpr;
  canvas.dataset.w = w;
  canvas.dataset.h = h;
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, w, h);
  ctx.font = "12px system-ui, sans-serif";
  return ctx;
}

function bounds(paths) {
  let x0 = Infinity;
  let x1 = -Infinity;
  let y0 = Infinity;
  let y1 = -Infinity;
  for (const p of paths) {
    for (let i = 0; i < p.xs.length; i++) {
      const x = p.xs[i];
      const y = p.ys[i];
      if (x === null || y === null) continue;
      x0 = Math.min(x0, x);
      x1 = Math.max(x1, x);
      y0 = Math.min(y0, y);
      y1 = Math.max(y1, y);
    }
  }
  if (!Number.isFinite(x0)) return [0, 1, 0, 1];
  const px = 0.05 * (x1 - x0 || 1);
  const py = 0.05 * (y1 - y0 || 1);
  return [x0 - px, x1 + px, y0 - py, y1 + py];
}

// Round tick values between a and b (about n of them).
export function ticks(a, b, n = 6) {
  const span = b - a;
  const step0 = span / n;
  const mag = 10 ** Math.floor(Math.log10(step0));
  const step = [1, 2, 5, 10].map((k) => k * mag).find((k) => k >= step0) || mag;
  const out = [];
  for (let v = Math.ceil(a / step) * step; v <= b + 1e-9; v += step) out.push(Math.abs(v) < 1e-12 ? 0 : v);
  return out;
}

function axesBox(ctx, m, W, H, [x0, x1], [y0, y1], X, Y, xl, yl) {
  ctx.strokeStyle = "#e3e6ea";
  ctx.fillStyle = "#333";
  ctx.lineWidth = 1;
  ctx.textAlign = "center";
  for (const v of ticks(x0, x1)) {
    ctx.beginPath();
    ctx.moveTo(X(v), m.t);
    ctx.lineTo(X(v), H - m.b);
    ctx.stroke();
    ctx.fillText(String(+v.toPrecision(6)), X(v), H - m.b + 14);
  }
  ctx.textAlign = "right";
  for (const v of ticks(y0, y1)) {
    ctx.beginPath();
    ctx.moveTo(m.l, Y(v));
    ctx.lineTo(W - m.r, Y(v));
    ctx.stroke();
    ctx.fillText(String(+v.toPrecision(6)), m.l - 6, Y(v) + 4);
  }
  ctx.strokeStyle = "#888";
  ctx.strokeRect(m.l, m.t, W - m.l - m.r, H - m.t - m.b);
  axisTitles(ctx, m, W, H, xl, yl);
}

// The titles of a plot's axes (``m``: the margins of its box, W × H the canvas [px]): x centred
// under the box, ``below`` above the canvas's bottom; y upwards, ``left`` from its left edge [px].
export function axisTitles(ctx, m, W, H, xLabel, yLabel, below = 8, left = 14) {
  ctx.textAlign = "center";
  ctx.fillText(xLabel, m.l + (W - m.l - m.r) / 2, H - below);
  upwards(ctx, yLabel, left, m.t + (H - m.t - m.b) / 2);
}

// ``text`` written upwards about (x, y) [px] (with the context's alignment).
export function upwards(ctx, text, x, y) {
  ctx.save();
  ctx.translate(x, y);
  ctx.rotate(-Math.PI / 2);
  ctx.fillText(text, 0, 0);
  ctx.restore();
}

function line(ctx, xs, ys) {
  ctx.beginPath();
  let pen = false;
  for (let i = 0; i < xs.length; i++) {
    if (!Number.isFinite(xs[i]) || !Number.isFinite(ys[i])) {
      pen = false;
      continue;
    }
    if (pen) ctx.lineTo(xs[i], ys[i]);
    else ctx.moveTo(xs[i], ys[i]);
    pen = true;
  }
  ctx.stroke();
}

function legend(ctx, runs, right, top) {
  if (runs.length < 2) return;
  ctx.textAlign = "right";
  runs.forEach((r, i) => {
    ctx.fillStyle = COLORS[i % COLORS.length];
    ctx.fillText(r.label, right - 6, top + 14 + 15 * i);
  });
}

// A 3-D projection of the path (north, east, depth down) that the user rotates.
export class PathView3D {
  constructor(canvas) {
    this.canvas = canvas;
    this.az = -0.7;
    this.el = 0.45;
    this.runs = [];
    let drag = null;
    canvas.addEventListener("pointerdown", (e) => {
      drag = { x: e.clientX, y: e.clientY, az: this.az, el: this.el };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener("pointermove", (e) => {
      if (!drag) return;
      this.az = drag.az + (e.clientX - drag.x) * 0.01;
      this.el = Math.max(-1.5, Math.min(1.5, drag.el + (e.clientY - drag.y) * 0.01));
      this.draw();
    });
    canvas.addEventListener("pointerup", () => {
      drag = null;
    });
    canvas.addEventListener("keydown", (e) => {
      const step = { ArrowLeft: [-0.1, 0], ArrowRight: [0.1, 0], ArrowUp: [0, 0.1], ArrowDown: [0, -0.1] }[e.key];
      if (!step) return;
      e.preventDefault();
      this.az += step[0];
      this.el = Math.max(-1.5, Math.min(1.5, this.el + step[1]));
      this.draw();
    });
  }

  show(runs) {
    this.runs = runs;
    this.draw();
  }

  draw() {
    const ctx = setup(this.canvas);
    const W = Number(this.canvas.dataset.w);
    const H = Number(this.canvas.dataset.h);
    const pts = this.runs.map((r) => {
      const s = r.data.series;
      return s.x_m.map((x, i) => [s.y_m[i], x, -s.z_m[i]]); // east, north, up
    });
    const flat = pts.flat().filter((p) => p.every(Number.isFinite));
    if (!flat.length) return;
    const lo = [0, 1, 2].map((k) => Math.min(...flat.map((p) => p[k])));
    const hi = [0, 1, 2].map((k) => Math.max(...flat.map((p) => p[k])));
    const c = lo.map((l, k) => (l + hi[k]) / 2);
    const size = Math.max(...hi.map((h, k) => h - lo[k]), 1e-6);
    const [ca, sa, ce, se] = [Math.cos(this.az), Math.sin(this.az), Math.cos(this.el), Math.sin(this.el)];
    const scale = (0.62 * Math.min(W, H)) / size;
    const project = ([x, y, z]) => {
      const dx = x - c[0];
      const dy = y - c[1];
      const dz = z - c[2];
      const rx = ca * dx - sa * dy;
      const ry = sa * dx + ca * dy;
      const sy = ce * dz - se * ry;
      return [W / 2 + scale * rx, H / 2 - scale * sy];
    };
    // the bounding box, its edges light
    ctx.strokeStyle = "#d5d9de";
    ctx.lineWidth = 1;
    const corners = [];
    for (const i of [0, 1]) for (const j of [0, 1]) for (const k of [0, 1]) corners.push([[lo, hi][i][0], [lo, hi][j][1], [lo, hi][k][2]]);
    for (let a = 0; a < 8; a++) {
      for (let b = a + 1; b < 8; b++) {
        const diff = [0, 1, 2].filter((k) => corners[a][k] !== corners[b][k]).length;
        if (diff !== 1) continue;
        const [x1, y1] = project(corners[a]);
        const [x2, y2] = project(corners[b]);
        ctx.beginPath();
        ctx.moveTo(x1, y1);
        ctx.lineTo(x2, y2);
        ctx.stroke();
      }
    }
    ctx.fillStyle = "#555";
    const mark = (p, text) => {
      const [x, y] = project(p);
      ctx.fillText(text, x, y);
    };
    const [east, north, depth] = ["y_m", "x_m", "z_m"].map(columnUnit);
    mark([hi[0], lo[1], lo[2]], `east ${hi[0].toFixed(1)} ${east}`);
    mark([lo[0], hi[1], lo[2]], `north ${hi[1].toFixed(1)} ${north}`);
    mark([lo[0], lo[1], hi[2]], `depth ${(-hi[2]).toFixed(1)} ${depth}`);
    if (hi[2] - lo[2] > 0.08 * size) mark([lo[0], lo[1], lo[2]], `depth ${(-lo[2]).toFixed(1)} ${depth}`);
    pts.forEach((p, i) => {
      const xy = p.map(project);
      ctx.strokeStyle = COLORS[i % COLORS.length];
      ctx.lineWidth = 1.8;
      line(ctx, xy.map((q) => q[0]), xy.map((q) => q[1]));
    });
    legend(ctx, this.runs, W - 8, 8);
    ctx.fillStyle = "#777";
    ctx.textAlign = "left";
    ctx.fillText("drag or arrow keys to rotate", 8, H - 8);
    this.canvas.dataset.points = String(flat.length);
  }
}
