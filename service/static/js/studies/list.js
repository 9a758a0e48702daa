// The team's recent studies of every kind (opened again, a running one followed; an uncertainty
// study's result in the Results tab), and its saved designs to tick for a comparison.

import { ConnectionLost, api, explain } from "../api.js";
import { $, banner, button, el, emptyRow, headRow, statusCell } from "../dom.js";
import { follow } from "./run.js";
import { FAMILIES, checkbox, page } from "./state.js";
import { selectKind, show } from "./views.js";

export async function refreshList() {
  try {
    const pages = await Promise.all(Object.entries(FAMILIES).map(([, f]) => api.get(f.path, { query: { limit: 10 } })));
    const uncertain = (await api.get("/uncertainties", { query: { limit: 10 } })).items.map((u) => ({ ...u, kind: "uncertainty" }));
    const items = [...pages.flatMap((p) => p.items), ...uncertain].sort((a, b) => (a.created_at < b.created_at ? 1 : -1)).slice(0, 20);
    const body = el("tbody");
    for (const s of items) {
      const uncertainty = s.kind === "uncertainty"; // opened in the Results tab once it has ended
      const open = button("Open", () => {
        if (uncertainty) return page.uncertainty.open(s.id);
        selectKind(s.kind);
        if (["queued", "running"].includes(s.status)) follow(s.kind, s);
        else show(s.kind, s, { open: true });
      }, `open ${s.kind} ${s.id.slice(0, 8)}`);
      open.disabled = uncertainty && ["queued", "running"].includes(s.status);
      body.append(
        el("tr", { "data-study": s.id },
          el("td", { text: uncertainty ? "uncertainty" : FAMILIES[s.kind].noun }), el("td", { text: s.name }), el("td", { text: s.id.slice(0, 8) }),
          statusCell(s),
          el("td", { text: `${s.n_done} / ${s.n_points ?? s.n_samples}${s.n_failed ? ` (${s.n_failed} failed)` : ""}` }),
          el("td", { text: new Date(s.created_at).toLocaleString() }), el("td", { class: "actions" }, open)),
      );
    }
    if (!items.length) body.append(emptyRow(7, "No studies yet."));
    $("#study-list").replaceChildren(headRow(["Kind", "Name", "Id", "Status", "Points", "Created", ""]), body);
  } catch (err) {
    if (!(err instanceof ConnectionLost)) banner($("#study-error"), explain(err));
  }
}

export async function refreshDesigns() {
  try {
    const designs = await api.get("/designs", { query: { limit: 200 } });
    const box = $("#cmp-designs");
    const checked = new Set([...box.querySelectorAll("input:checked")].map((b) => b.value));
    box.replaceChildren(checkbox("", "the design in “Design & run”, as typed", checked.has("")));
    for (const d of designs.items) box.append(checkbox(d.id, `${d.name} (version ${d.version}, ${d.hull_family})`, checked.has(d.id)));
    if (!designs.items.length) box.append(el("p", { class: "note", text: "No saved designs: save some under “Design & run”." }));
  } catch (err) {
    if (!(err instanceof ConnectionLost)) banner($("#study-error"), explain(err));
  }
}
