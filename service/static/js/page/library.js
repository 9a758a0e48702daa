// The Designs & jobs tab: the team's designs (open, delete) and its recent jobs (open the results
// of one, compare two or more).

import { api, explain } from "../api.js";
import { $, banner, button, el, emptyRow, fmt, headRow, statusCell } from "../dom.js";
import { openDesign, setDesignState } from "./designs.js";
import { openJobs } from "./results.js";
import { state } from "./state.js";
import { onShown } from "./tabs.js";

async function deleteDesign(summary) {
  if (!window.confirm(`Delete the design “${summary.name}”?`)) return;
  try {
    await api.del(`/designs/${summary.id}`, { headers: { "If-Match": summary.etag } });
    if (state.design?.id === summary.id) {
      state.design = null;
      setDesignState();
    }
    refreshLibrary();
  } catch (err) {
    banner($("#global-error"), explain(err));
  }
}

const when = (iso) => (iso ? new Date(iso).toLocaleString() : "–");

export async function refreshLibrary() {
  banner($("#global-error"), "");
  try {
    const [designs, jobs] = await Promise.all([api.get("/designs", { query: { limit: 200 } }), api.get("/jobs", { query: { limit: 30 } })]);
    const dl = $("#design-list");
    dl.replaceChildren(headRow(["Name", "Hull", "Version", "Updated", ""]));
    const db = el("tbody");
    for (const d of designs.items) {
      db.append(
        el("tr", { "data-design": d.id },
          el("td", { text: d.name }), el("td", { text: d.hull_family }), el("td", { text: String(d.version) }), el("td", { text: when(d.updated_at) }),
          el("td", { class: "actions" }, button("Open", () => openDesign(d.id), `open ${d.name}`), button("Delete", () => deleteDesign(d), `delete ${d.name}`))),
      );
    }
    if (!designs.items.length) db.append(emptyRow(5, "No designs saved yet."));
    dl.append(db);
    const jl = $("#job-list");
    jl.replaceChildren(headRow(["Compare", "Job", "Maneuver", "Status", "Created", "Run [s]", ""]));
    const jb = el("tbody");
    for (const j of jobs.items) {
      const done = j.status === "succeeded";
      const box = el("input", { type: "checkbox", class: "pick", value: j.id, disabled: !done, "aria-label": `compare job ${j.id.slice(0, 8)}` });
      box.addEventListener("change", updateCompare);
      jb.append(
        el("tr", { "data-job": j.id },
          el("td", {}, box), el("td", { text: j.id.slice(0, 8) }), el("td", { text: j.maneuver }),
          statusCell(j),
          el("td", { text: when(j.created_at) }), el("td", { text: fmt(j.run_s, 3) }),
          el("td", { class: "actions" }, done ? button("Open results", () => openJobs([j.id]), `open results of job ${j.id.slice(0, 8)}`) : null)),
      );
    }
    if (!jobs.items.length) jb.append(emptyRow(7, "No jobs yet."));
    jl.append(jb);
    updateCompare();
  } catch (err) {
    banner($("#global-error"), explain(err));
  }
}

function updateCompare() {
  $("#compare").disabled = document.querySelectorAll(".pick:checked").length < 2;
}
$("#compare").addEventListener("click", () => openJobs([...document.querySelectorAll(".pick:checked")].map((b) => b.value)));
$("#refresh-library").addEventListener("click", refreshLibrary);
onShown("library", refreshLibrary);
