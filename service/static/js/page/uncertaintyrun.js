// "With uncertainty": an uncertainty study (POST /uncertainties) started beside a run or a
// comparison, with the sample count the user asks for (bounded by GET /uncertainties/limits),
// followed by its events with a progress bar and a Cancel button, its result then attached to the
// runs it belongs to (the Results tab, the stability table of "Design & run"); one opened alone
// from the list of studies.

import { ConnectionLost, api, explain, followEvents } from "../api.js";
import { $, banner, el, fmt } from "../dom.js";
import { refreshStability } from "./preview.js";
import { redrawRuns, showRuns } from "./results.js";
import { state } from "./state.js";

const NOUN = "uncertainty study";

// The sample inputs (``input.unc-samples``) bounded by the service's limit, once.
export async function loadLimits() {
  try {
    state.uncertaintyLimits = await api.get("/uncertainties/limits");
  } catch (err) {
    if (!(err instanceof ConnectionLost)) banner($("#global-error"), explain(err));
    return;
  }
  for (const input of document.querySelectorAll("input.unc-samples")) {
    input.max = String(state.uncertaintyLimits.max_samples);
    input.title = `at most ${state.uncertaintyLimits.max_samples} on this service (a request without a count takes ${state.uncertaintyLimits.default_samples})`;
  }
}

// A progress bar, a status line and a Cancel button in ``root`` (id prefix ``prefix``).
export function uncertaintyBar(root, prefix) {
  const bar = {
    cancel: el("button", { type: "button", id: `${prefix}-cancel`, text: "Cancel the uncertainty", hidden: true }),
    progress: el("progress", { id: `${prefix}-progress`, max: 1, value: 0, hidden: true, "aria-label": `progress of the ${NOUN}` }),
    status: el("span", { id: `${prefix}-status`, role: "status", "aria-live": "polite" }),
    id: null,
    follow: null,
  };
  root.append(bar.progress, bar.status, bar.cancel);
  bar.cancel.addEventListener("click", async () => {
    try {
      await api.post(`/uncertainties/${bar.id}/cancel`);
      bar.status.textContent = "cancelling…";
    } catch (err) {
      banner($("#global-error"), explain(err));
    }
  });
  return bar;
}

function describe(s) {
  const what = `${NOUN} ${s.id.slice(0, 8)}`;
  const failed = s.n_failed ? `, ${s.n_failed} with a failed run` : "";
  if (s.status === "queued") return `${what}: queued`;
  if (s.status === "running") return `${what}: ${s.n_done} of ${s.n_samples} samples${failed} (${Math.round(100 * s.progress)} %)`;
  if (s.status === "succeeded") return `${what} succeeded: ${s.n_done} samples${failed}, in ${fmt((new Date(s.finished_at) - new Date(s.started_at)) / 1000, 3)} s`;
  if (s.status === "cancelled") return `${what} cancelled: ${s.n_done} of ${s.n_samples} samples done`;
  return `${what} failed: ${s.error?.detail || "no reason given"}`;
}

// Submit the study ``body`` (its problem thrown when it is refused: a 422 names its field).
export async function submitUncertainty(bar, body) {
  bar.follow?.abort();
  bar.status.textContent = "submitting the uncertainty…";
  try {
    return await api.create("/uncertainties", body);
  } catch (err) {
    bar.status.textContent = "";
    throw err;
  }
}

// Follow ``study`` for the runs of ``owner`` (a job's id, a comparison's; null: shown alone), its
// designs' documents as JSON in ``keys`` (the stability table shows the share of the one typed in
// the form); ``onError(err)`` shows a lost study.
export async function followUncertainty(bar, study, owner, keys, onError) {
  const controller = new AbortController();
  Object.assign(bar, { id: study.id, follow: controller });
  bar.cancel.hidden = false;
  bar.progress.hidden = false;
  let end = null;
  try {
    end = await followEvents(
      `/uncertainties/${study.id}/events`,
      (kind, s) => {
        bar.progress.value = s.progress;
        bar.status.textContent = describe(s);
      },
      controller.signal,
    );
  } catch (err) {
    if (!controller.signal.aborted) onError(err);
  }
  if (bar.follow !== controller) return; // another study is followed by this bar now
  bar.follow = null;
  bar.cancel.hidden = true;
  bar.progress.hidden = true;
  if (!end) return;
  bar.status.textContent = describe(end);
  if (end.status !== "failed") await attach(study.id, owner, keys);
}

// The study's result attached to the runs of ``owner`` (null: shown alone).
async function attach(id, owner, keys) {
  const s = await api.get(`/uncertainties/${id}`);
  state.uncertainty = { id, owner, keys, summary: s, result: s.result };
  refreshStability();
  redrawRuns();
}

// A study of the list opened alone in the Results tab: its intervals, its fan and its ranking.
export async function openUncertainty(id) {
  try {
    const s = await api.get(`/uncertainties/${id}`);
    state.uncertainty = { id, owner: null, keys: [], summary: s, result: s.result };
    showRuns([], `Uncertainty: ${s.name} (${id.slice(0, 8)})`, null);
  } catch (err) {
    banner($("#global-error"), explain(err));
  }
}
