// The views of the Studies tab: the chosen kind's builder and view shown, a study's view drawn by
// its kind, and its results table to download (csv, json).

import { download, explain } from "../api.js";
import { $, banner, el } from "../dom.js";
import { showComparison } from "./comparison.js";
import { showOptimization } from "./optimization.js";
import { showTornado } from "./sensitivity.js";
import { FAMILIES, state } from "./state.js";
import { showSweep } from "./sweep.js";

function downloads(kind, s) {
  const box = document.querySelector(`#${kind}-view .downloads`);
  box.replaceChildren(
    ...["csv", "json"].map((format) => {
      const href = `${FAMILIES[kind].path}/${s.id}/results?format=${format}`;
      const a = el("a", { href, class: "button-link", id: `${kind}-results-${format}`, download: `${kind}-${s.id}.${format}`, text: `Results .${format}` });
      a.addEventListener("click", async (e) => {
        e.preventDefault(); // fetched with the tab's key, which a plain link cannot send
        try {
          await download("GET", href, undefined, `${kind}-${s.id}.${format}`);
        } catch (err) {
          banner($("#study-error"), explain(err));
        }
      });
      return a;
    }),
  );
}

function showView(kind) {
  for (const v of document.querySelectorAll(".study-view")) v.hidden = v.dataset.kind !== kind || !state[viewKey(kind)];
}
const viewKey = (kind) => ({ sensitivity: "tornado" })[kind] || kind;

export async function show(kind, s, { open = false, partial = false } = {}) {
  try {
    if (kind === "sweep") await showSweep(s);
    else if (kind === "sensitivity") await showTornado(s);
    else if (kind === "comparison") await showComparison(s, open);
    else await showOptimization(s);
    downloads(kind, s);
    showView(selectedKind());
  } catch (err) {
    if (!partial) banner($("#study-error"), explain(err));
  }
}

export function selectedKind() {
  return document.querySelector('input[name="study-kind"]:checked').value;
}

export function selectKind(kind) {
  document.querySelector(`input[name="study-kind"][value="${kind}"]`).checked = true;
  for (const f of document.querySelectorAll(".study-form")) f.hidden = f.dataset.kind !== kind;
  showView(kind);
}
