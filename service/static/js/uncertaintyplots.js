// The views of an uncertainty study's result: the trajectory's fan (the 5–95 % band of each series
// filled about its median line, uPlot bands, a design's band in its colour) and the indices of a
// metric as a ranked bar list. Each takes the result's parts as the service gives them.

import uPlot from "../vendor/uplot/uPlot.esm.js";
import { el, fmt } from "./dom.js";
import { axisLabel } from "./form/catalog.js";
import { COLORS, PANELS, width } from "./plots.js";

// The fan's panels, a series of the result's ``fan`` each (those it has, in its order), titled as
// the run's views title them (the plan view's two axes, the depth, the yaw rate); x and y are
// banded apart (not a joint region). A series the page does not know is titled by its key. An axis's
// unit is its series' (GET /catalog/trajectory-columns).
const label = (key) => PANELS.flatMap((p) => [...p.series, ...(p.series2 || [])]).find(([k]) => k === key)?.[1];
const TITLES = {
  x_m: { title: "Plan view: north x", y: "north x" },
  y_m: { title: "Plan view: east y", y: "east y" },
  z_m: { title: `Depth (${label("z_m")})`, y: "depth", invert: true },
  r_deg_s: { title: `Yaw rate (${label("r_deg_s")})`, y: "" },
};
const fanPanels = (fan) =>
  Object.keys(fan)
    .filter((k) => fan[k]?.p50)
    .map((key) => ({ key, title: key, ...TITLES[key], y: axisLabel(TITLES[key]?.y ?? key, key) }));

// A colour at a given opacity (the band's fill).
const alpha = (hex, a) => `rgba(${[1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)).join(",")},${a})`;

// fans: [{label, fan}] (a design's fan, or null when no run of it finished); returns the uPlots.
// Each panel's series are, per design, p95, p50, p05 (in that order: the band fills from p95 down
// to p05); ``dataset.series`` names them, for the tests.
export function drawFan(container, fans, charts = []) {
  for (const c of charts) c.destroy();
  container.replaceChildren();
  const shown = fans.filter((f) => f.fan);
  const out = [];
  if (!shown.length) return out;
  for (const panel of fanPanels(shown[0].fan)) {
    const box = el("figure", { class: "chart", "data-fan": panel.key }, el("figcaption", { text: `${panel.title}: median and 5–95 % band` }));
    container.append(box);
    const series = [{ label: axisLabel("t", "t_s") }];
    const bands = [];
    const tables = [];
    const names = [];
    shown.forEach(({ label: design, fan }, d) => {
      const color = COLORS[d % COLORS.length];
      const band = fan[panel.key];
      const suffix = shown.length > 1 ? ` · ${design}` : "";
      const at = series.length;
      for (const [p, width, dash] of [["p95", 1, [3, 3]], ["p50", 1.8, []], ["p05", 1, [3, 3]]]) {
        series.push({ label: `${p === "p50" ? "median" : p}${suffix}`, stroke: color, width, dash, value: (u, v) => fmt(v, 4) });
        names.push(`${design}:${p}`);
      }
      bands.push({ series: [at, at + 2], fill: alpha(color, 0.18) });
      tables.push([fan.t_s, band.p95, band.p50, band.p05]);
    });
    const data = tables.length === 1 ? tables[0] : uPlot.join(tables);
    box.dataset.series = names.join(" ");
    const axes = [
      { label: axisLabel("time", "t_s"), stroke: "#333", grid: { stroke: "#e3e6ea" } },
      { label: panel.y, stroke: "#333", grid: { stroke: "#e3e6ea" }, size: 56 },
    ];
    box.dataset.axes = axes.map((a) => a.label).join(" | "); // uPlot draws them on its canvas
    const chart = new uPlot(
      {
        width: width(box),
        height: 220,
        series,
        bands,
        axes,
        scales: { x: { time: false }, y: { dir: panel.invert ? -1 : 1 } },
        legend: { live: true },
        cursor: { drag: { x: true, y: false } },
      },
      data,
      box,
    );
    out.push(chart);
  }
  return out;
}

// A metric's indices by family (``[{name, first_order, total}]``) as bars, largest first: the
// first-order index, and the total where the estimator gives one.
export function indexBars(rows) {
  const ranked = [...rows].sort((a, b) => (b.total ?? b.first_order) - (a.total ?? a.first_order));
  const bar = (v, cls) => el("span", { class: `bar ${cls}`, style: `width: ${Math.round(100 * Math.max(0, Math.min(1, v ?? 0)))}%` });
  return el(
    "ul",
    { class: "bars" },
    ...ranked.map((r) =>
      el(
        "li",
        { "data-family": r.name },
        el("span", { class: "bar-name", text: r.name.replaceAll("_", " ") }),
        el("span", { class: "bar-track" }, bar(r.first_order, "first"), r.total === null ? null : bar(r.total, "total")),
        el("span", { class: "bar-value", text: r.total === null ? fmt(r.first_order, 2) : `${fmt(r.first_order, 2)} (total ${fmt(r.total, 2)})` }),
      ),
    ),
  );
}
