// RUN: the form's scenario submitted as a job (POST /jobs), followed by its events with a progress
// bar and a Cancel button, its results opened when it succeeds; "with uncertainty", an uncertainty
// study of the same design and scenario beside it (its samples as asked), attached to the job's
// results when it ends.

import { ApiError, api, explain, followEvents } from "../api.js";
import { $, banner, fmt } from "../dom.js";
import { clearErrors, markInvalid } from "../form/errors.js";
import { readScenario } from "../form/documents.js";
import { openJobs } from "./results.js";
import { designOrError, form, report, state } from "./state.js";
import { followUncertainty, submitUncertainty, uncertaintyBar } from "./uncertaintyrun.js";

const uncertainty = uncertaintyBar($("#unc-run"), "unc");

form.addEventListener("submit", async (e) => {
  e.preventDefault();
  clearErrors(form);
  banner($("#form-error"), "");
  const design = designOrError();
  if (!design) return;
  const scenario = { ...readScenario(form), design };
  $("#run").disabled = true;
  $("#run-status").textContent = "submitting…";
  const samples = $("#unc-samples");
  samples.removeAttribute("aria-invalid");
  banner($("#unc-samples-err"), "");
  let study = null;
  const followStudy = (s, owner) => followUncertainty(uncertainty, s, owner, [JSON.stringify(design)], (err) => report(err, "job", $("#form-error")));
  try {
    // with uncertainty, its study first: one refused (its field marked) runs nothing
    if ($("#with-uncertainty").checked) study = await submitUncertainty(uncertainty, { design, scenario: readScenario(form), samples: Number(samples.value) });
    const job = await api.create("/jobs", { scenario });
    state.job = job.id;
    follow(job.id);
    if (study) followStudy(study, job.id);
  } catch (err) {
    $("#run").disabled = false;
    $("#run-status").textContent = "";
    if (study) followStudy(study, null); // its job refused: the study shown alone when it ends
    if (!study && err.field === "samples") markInvalid(samples, err.message);
    else report(err, "job", $("#form-error"));
  }
});

export async function follow(jobId) {
  const controller = new AbortController();
  state.follow = controller;
  $("#cancel").hidden = false;
  $("#progress").hidden = false;
  try {
    const end = await followEvents(
      `/jobs/${jobId}/events`,
      (kind, s) => {
        $("#progress").value = s.progress;
        $("#run-status").textContent = `job ${jobId.slice(0, 8)}: ${s.status} ${Math.round(100 * s.progress)} %`;
      },
      controller.signal,
    );
    if (end.status === "succeeded") {
      $("#run-status").textContent = `job ${jobId.slice(0, 8)} succeeded in ${fmt(end.run_s, 3)} s`;
      await openJobs([jobId]);
    } else if (end.status === "failed") {
      const err = new ApiError(end.error || { detail: "failed" }, 422);
      $("#run-status").textContent = "the run failed";
      report(err, "job", $("#form-error"));
    } else {
      $("#run-status").textContent = `job ${jobId.slice(0, 8)} ${end.status}`;
    }
  } catch (err) {
    if (!controller.signal.aborted) report(err, "job", $("#form-error"));
  } finally {
    state.follow = null;
    $("#run").disabled = false;
    $("#cancel").hidden = true;
    $("#progress").hidden = true;
  }
}

$("#cancel").addEventListener("click", async () => {
  if (!state.job) return;
  try {
    await api.post(`/jobs/${state.job}/cancel`);
    $("#run-status").textContent = "cancelling…";
  } catch (err) {
    banner($("#form-error"), explain(err));
  }
});
