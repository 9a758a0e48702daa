// A comparison's view: the designs' runs overlaid in the result view, the metrics side by side.

import { api } from "../api.js";
import { $ } from "../dom.js";
import { scenarioSetting, shownUnit } from "../form/catalog.js";
import { FAMILIES, learnMetrics, page, state } from "./state.js";
import { title } from "./status.js";

// A comparison: the designs' runs overlaid in the result view, with the metrics side by side.
export async function showComparison(s, open) {
  const path = `/comparisons/${s.id}`;
  const [doc, out, plot] = await Promise.all([api.get(`${path}/document`), api.get(`${path}/summary`), api.get(`${path}/plot-data`)]);
  const table = out.comparison;
  learnMetrics(table.rows.map((r) => r.metric));
  const runs = [];
  table.designs.forEach((label, i) => {
    const data = plot.plot_data[label];
    if (!data) return;
    const metrics = Object.fromEntries(table.rows.map((r) => [r.metric, r.values[i]]));
    runs.push({ id: `${s.id}-${i}`, label, data, metrics, scenario: { ...doc.scenario, design: doc.designs[i] } });
  });
  const heading = `Comparison of ${runs.length} designs (${FAMILIES.comparison.noun} ${s.id.slice(0, 8)})`;
  state.comparison = { id: s.id, summary: s, runs, heading };
  $("#comparison-title").textContent = title(s);
  const failed = Object.entries(table.errors || {}).map(([label, why]) => `${label}: ${why}`);
  $("#comparison-note").textContent = `${table.designs.join(", ")} through ${doc.scenario.maneuver?.type || "the"} maneuver, ${doc.scenario.duration_s} ${shownUnit(scenarioSetting("duration_s").unit)}.${failed.length ? ` Failed — ${failed.join("; ")}` : ""}`;
  $("#cmp-show").disabled = !runs.length;
  if (open && runs.length) page.showRuns(runs, heading, s.id);
}
