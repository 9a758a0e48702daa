// The views of a study's results: a metric against a sweep's axis (uPlot, a line per value of the
// other axes), the map of a metric over a two-axis grid (a canvas heat map with its colour scale),
// the tornado of a sensitivity (ranked horizontal bars about the base), and an optimisation's
// objective against the evaluation. Each takes the body of a route as it comes.

import uPlot from "../vendor/uplot/uPlot.esm.js";
import { COLORS, DASH, axisTitles, setup, ticks, upwards, width } from "./plots.js";

const short = (v) => (v === null || v === undefined ? "–" : String(+Number(v).toPrecision(4)));
const tickValues = (u, splits) => splits.map((v) => (v === null ? "" : String(+v.toPrecision(6)))); // 0.0075, not 0.008

// ---- metric against an axis ---------------------------------------------------------------------

// plot: GET /sweeps/{id}/plot-data; names: a readable name for each path; returns the uPlot.
// Many one-point series (a Latin hypercube, a list) are drawn as one cloud of points instead.
export function drawSweepLines(box, plot, names, yLabel, chart) {
  chart?.destroy();
  const rename = (text) => Object.entries(names).reduce((t, [path, name]) => t.replaceAll(path, name), text);
  let groups = plot.series;
  const scatter = groups.length > COLORS.length || (groups.length > 1 && groups.every((s) => s.x.length === 1));
  if (scatter) {
    const pairs = groups.flatMap((s) => s.x.map((x, i) => [x, s.y[i]])).sort((a, b) => a[0] - b[0]);
    groups = [{ label: "every point", x: pairs.map((p) => p[0]), y: pairs.map((p) => p[1]) }];
  }
  const series = [{ label: names[plot.x] || plot.x }];
  groups.forEach((s, i) => {
    series.push({
      label: s.label ? rename(s.label) : yLabel,
      stroke: COLORS[i % COLORS.length],
      width: scatter ? 0 : 1.8,
      dash: DASH[Math.floor(i / COLORS.length) % DASH.length],
      paths: scatter ? () => null : undefined,
      points: { show: true, size: scatter ? 6 : 7, fill: COLORS[i % COLORS.length] },
      spanGaps: false,
      value: (u, v) => short(v),
    });
  });
  const tables = groups.map((s) => [s.x, s.y]);
  const data = tables.length === 1 ? tables[0] : uPlot.join(tables);
  const made = new uPlot(
    {
      width: width(box),
      height: 300,
      series,
      axes: [
        { label: names[plot.x] || plot.x, stroke: "#333", grid: { stroke: "#e3e6ea" }, values: tickValues },
        { label: yLabel, stroke: "#333", grid: { stroke: "#e3e6ea" }, size: 60, values: tickValues },
      ],
      scales: { x: { time: false } },
      legend: { live: true },
      cursor: { drag: { x: true, y: false } },
    },
    data,
    box,
  );
  box.dataset.series = String(groups.length);
  box.dataset.points = String(groups.reduce((n, s) => n + s.y.filter((v) => v !== null).length, 0));
  return made;
}

// ---- the map of a two-axis grid -------------------------------------------------------------------

// viridis at nine even steps (perceptually uniform, readable in grey and by most colour-blind eyes)
const VIRIDIS = ["#440154", "#472d7b", "#3b528b", "#2c728e", "#21918c", "#28ae80", "#5ec962", "#addc30", "#fde725"].map((h) => [
  parseInt(h.slice(1, 3), 16),
  parseInt(h.slice(3, 5), 16),
  parseInt(h.slice(5, 7), 16),
]);

export function colourOf(t) {
  const f = Math.max(0, Math.min(1, t)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(f));
  const a = VIRIDIS[i];
  const b = VIRIDIS[i + 1];
  const rgb = a.map((c, k) => Math.round(c + (f - i) * (b[k] - c)));
  return { rgb, css: `rgb(${rgb.join(",")})`, dark: 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2] < 140 };
}

// grid: the ``grid`` of GET /sweeps/{id}/plot-data (values[j][i] at axis_values[j], x[i]); the cells
// drawn, with their values and places, are in ``canvas.dataset.cells``; ``missing(x, y)`` says why a
// cell has no value ("failed", "undefined"); ``onHover(text)`` names the cell under the pointer.
export function drawHeatMap(canvas, grid, { xLabel, yLabel, zLabel, missing, onHover }) {
  const ctx = setup(canvas);
  const W = Number(canvas.dataset.w);
  const H = Number(canvas.dataset.h);
  const m = { l: 70, r: 96, t: 12, b: 46 };
  const nx = grid.x.length;
  const ny = grid.axis_values.length;
  const cw = (W - m.l - m.r) / nx;
  const ch = (H - m.t - m.b) / ny;
  const finite = grid.values.flat().filter((v) => typeof v === "number" && Number.isFinite(v));
  const lo = finite.length ? Math.min(...finite) : 0;
  const hi = finite.length ? Math.max(...finite) : 1;
  const scale = (v) => (hi > lo ? (v - lo) / (hi - lo) : 0.5);
  const cells = [];
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  grid.axis_values.forEach((b, j) => {
    grid.x.forEach((a, i) => {
      const v = grid.values[j][i];
      const left = m.l + i * cw;
      const top = H - m.b - (j + 1) * ch; // the first value of the vertical axis at the bottom
      const ok = typeof v === "number" && Number.isFinite(v);
      const c = ok ? colourOf(scale(v)) : null;
      const why = ok ? null : missing?.(a, b) || "no value";
      ctx.fillStyle = ok ? c.css : "#d5d9de";
      ctx.fillRect(left + 0.5, top + 0.5, cw - 1, ch - 1);
      if (cw > 40 && ch > 16) {
        ctx.fillStyle = ok && c.dark ? "#fff" : "#1d232b";
        ctx.fillText(ok ? short(v) : why, left + cw / 2, top + ch / 2);
      }
      cells.push({ i, j, x: a, y: b, value: ok ? v : null, why, left, top, width: cw, height: ch });
    });
  });
  // the axes: a tick at each column's and row's middle (thinned when they crowd)
  ctx.fillStyle = "#333";
  ctx.textBaseline = "alphabetic";
  const everyX = Math.max(1, Math.ceil(60 / cw));
  grid.x.forEach((a, i) => i % everyX === 0 && ctx.fillText(short(a), m.l + (i + 0.5) * cw, H - m.b + 15));
  ctx.textAlign = "right";
  const everyY = Math.max(1, Math.ceil(16 / ch));
  grid.axis_values.forEach((b, j) => j % everyY === 0 && ctx.fillText(short(b), m.l - 6, H - m.b - (j + 0.5) * ch + 4));
  axisTitles(ctx, m, W, H, xLabel, yLabel, 10, 13);
  // the colour scale
  const bx = W - m.r + 14;
  const bw = 14;
  const top = m.t;
  const bh = H - m.t - m.b;
  const steps = 64;
  for (let k = 0; k < steps; k++) {
    ctx.fillStyle = colourOf(k / (steps - 1)).css;
    ctx.fillRect(bx, top + bh - ((k + 1) * bh) / steps, bw, bh / steps + 0.5);
  }
  ctx.strokeStyle = "#888";
  ctx.strokeRect(bx, top, bw, bh);
  ctx.textAlign = "left";
  ctx.fillStyle = "#333";
  const marks = hi > lo ? ticks(lo, hi, 4) : [lo];
  for (const v of marks) ctx.fillText(short(v), bx + bw + 4, top + bh - scale(v) * bh + 4);
  ctx.textAlign = "center";
  upwards(ctx, zLabel, W - 6, top + bh / 2);
  canvas.dataset.cells = JSON.stringify(cells);
  canvas.dataset.range = JSON.stringify([lo, hi]);
  canvas.onpointermove = (e) => {
    const r = canvas.getBoundingClientRect();
    const x = e.clientX - r.left;
    const y = e.clientY - r.top;
    const cell = cells.find((c) => x >= c.left && x < c.left + c.width && y >= c.top && y < c.top + c.height);
    onHover?.(cell ? `${xLabel} = ${short(cell.x)}, ${yLabel} = ${short(cell.y)}: ${zLabel} = ${cell.value === null ? cell.why : short(cell.value)}` : "");
  };
}

// ---- the tornado of a sensitivity ----------------------------------------------------------------

// entry: one metric of the tornado table (bars ranked by |Δ|); the bars drawn, top to bottom, are in
// ``canvas.dataset.bars``.
export function drawTornado(canvas, entry, stepPercent, names) {
  const row = 30;
  const m = { t: 34, b: 62, r: 90 };
  canvas.setAttribute("height-css", String(m.t + m.b + row * Math.max(1, entry.bars.length)));
  const ctx = setup(canvas);
  const W = Number(canvas.dataset.w);
  const H = Number(canvas.dataset.h);
  const labels = entry.bars.map((b) => names[b.parameter] || b.parameter);
  m.l = Math.min(0.45 * W, 12 + Math.max(60, ...labels.map((t) => ctx.measureText(t).width)));
  const values = [entry.base, ...entry.bars.flatMap((b) => [b.low, b.high])].filter((v) => typeof v === "number");
  let lo = Math.min(...values);
  let hi = Math.max(...values);
  if (!(hi > lo)) [lo, hi] = [lo - 1, hi + 1];
  const pad = 0.06 * (hi - lo);
  lo -= pad;
  hi += pad;
  const X = (v) => m.l + ((v - lo) / (hi - lo)) * (W - m.l - m.r);
  ctx.strokeStyle = "#e3e6ea";
  ctx.fillStyle = "#333";
  ctx.textAlign = "center";
  for (const v of ticks(lo, hi, 5)) {
    ctx.beginPath();
    ctx.moveTo(X(v), m.t - 4);
    ctx.lineTo(X(v), H - m.b);
    ctx.stroke();
    ctx.fillText(short(v), X(v), H - m.b + 15);
  }
  ctx.fillText(`${entry.metric} [${entry.unit}]`, m.l + (W - m.l - m.r) / 2, H - 8);
  const [colLow, colHigh] = [COLORS[0], COLORS[1]];
  ctx.textAlign = "left";
  ctx.fillStyle = colLow;
  ctx.fillRect(m.l, 8, 12, 12);
  ctx.fillStyle = "#333";
  ctx.fillText(`× (1 − ${stepPercent} %)`, m.l + 16, 18);
  ctx.fillStyle = colHigh;
  ctx.fillRect(m.l + 120, 8, 12, 12);
  ctx.fillStyle = "#333";
  ctx.fillText(`× (1 + ${stepPercent} %)`, m.l + 136, 18);
  const base = typeof entry.base === "number" ? X(entry.base) : null;
  const drawn = [];
  entry.bars.forEach((b, k) => {
    const y = m.t + k * row;
    ctx.fillStyle = "#333";
    ctx.textAlign = "right";
    ctx.fillText(labels[k], m.l - 8, y + row / 2 + 4);
    for (const [v, colour] of [[b.low, colLow], [b.high, colHigh]]) {
      if (typeof v !== "number" || base === null) continue;
      ctx.fillStyle = colour;
      ctx.fillRect(Math.min(base, X(v)), y + 5, Math.max(1.5, Math.abs(X(v) - base)), row - 10);
    }
    ctx.textAlign = "left";
    ctx.fillStyle = "#333";
    const ends = [b.low, b.high].filter((v) => typeof v === "number").map(X);
    const right = Math.max(base ?? m.l, ...ends);
    ctx.fillText(b.delta === null ? "undefined" : `Δ ${short(b.delta)}`, Math.min(W - m.r + 4, right + 6), y + row / 2 + 4);
    drawn.push({ parameter: b.parameter, delta: b.delta, low: b.low, high: b.high, top: y });
  });
  if (base !== null) {
    ctx.strokeStyle = "#1d232b";
    ctx.beginPath();
    ctx.moveTo(base, m.t - 4);
    ctx.lineTo(base, H - m.b);
    ctx.stroke();
    ctx.fillStyle = "#1d232b";
    ctx.textAlign = "center";
    ctx.fillText(`base ${short(entry.base)}`, base, H - m.b + 31);
  }
  canvas.dataset.bars = JSON.stringify(drawn);
  canvas.dataset.metric = entry.metric;
}

// ---- an optimisation's history ----------------------------------------------------------------------

// plot: ``plot_data`` of an optimisation's summary; returns the uPlot.
export function drawHistory(box, plot, yLabel, chart) {
  chart?.destroy();
  const feasible = plot.objective.map((v, i) => (plot.feasible[i] ? v : null));
  const infeasible = plot.objective.map((v, i) => (plot.feasible[i] ? null : v));
  const dots = (colour) => ({ show: true, size: 6, fill: colour, stroke: colour });
  const made = new uPlot(
    {
      width: width(box),
      height: 280,
      series: [
        { label: "evaluation" },
        { label: "objective, feasible", stroke: COLORS[0], paths: () => null, points: dots(COLORS[0]), value: (u, v) => short(v) },
        { label: "objective, infeasible", stroke: "#999", paths: () => null, points: dots("#999"), value: (u, v) => short(v) },
        { label: `best so far (${plot.sense})`, stroke: COLORS[1], width: 2, paths: uPlot.paths.stepped({ align: 1 }), points: { show: false }, value: (u, v) => short(v) },
      ],
      axes: [
        { label: "evaluation", stroke: "#333", grid: { stroke: "#e3e6ea" } },
        { label: yLabel, stroke: "#333", grid: { stroke: "#e3e6ea" }, size: 60, values: tickValues },
      ],
      scales: { x: { time: false } },
      legend: { live: true },
    },
    [plot.evaluation, feasible, infeasible, plot.best_so_far],
    box,
  );
  box.dataset.points = String(plot.evaluation.length);
  return made;
}
