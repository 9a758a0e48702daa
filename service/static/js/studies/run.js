// A study submitted (POST /sweeps, …, with an Idempotency-Key) from its builder, and followed by
// its events with a progress bar and a Cancel button: its views redrawn from the points stored so
// far while it runs (at most every 1.5 s), then shown when it ends.

import { api, explain, followEvents } from "../api.js";
import { $, banner, el } from "../dom.js";
import { clearStudyErrors, reportStudy } from "./errors.js";
import { refreshList } from "./list.js";
import { FAMILIES, page } from "./state.js";
import { describeStatus } from "./status.js";
import { show } from "./views.js";

const REFRESH_MS = 1500; // partial views of a running study, at most this often
const bars = {};
export function runBar(kind) {
  const root = document.querySelector(`#${kind}-form .study-run`);
  const bar = {
    submit: el("button", { type: "submit", class: "primary", id: `${kind}-run`, text: FAMILIES[kind].submit }),
    cancel: el("button", { type: "button", id: `${kind}-cancel`, text: "Cancel", hidden: true }),
    progress: el("progress", { id: `${kind}-progress`, max: 1, value: 0, hidden: true, "aria-label": `progress of the ${FAMILIES[kind].noun}` }),
    status: el("span", { id: `${kind}-status`, role: "status", "aria-live": "polite" }),
    follow: null,
    id: null,
  };
  root.append(bar.submit, bar.cancel, bar.progress, bar.status);
  bar.cancel.addEventListener("click", async () => {
    try {
      await api.post(`${FAMILIES[kind].path}/${bar.id}/cancel`);
      bar.status.textContent = "cancelling…";
    } catch (err) {
      banner($("#study-error"), explain(err));
    }
  });
  bars[kind] = bar;
}

async function submit(kind, formNode, body, before) {
  const bar = bars[kind];
  bar.submit.disabled = true;
  bar.status.textContent = "submitting…";
  try {
    const then = before ? await before(body) : null;
    if (then === false) {
      bar.submit.disabled = false;
      bar.status.textContent = "";
      return;
    }
    const study = await api.create(FAMILIES[kind].path, body);
    follow(kind, study);
    then?.(study);
  } catch (err) {
    bar.submit.disabled = false;
    bar.status.textContent = "";
    reportStudy(err, formNode);
  }
}

export async function follow(kind, study) {
  const bar = bars[kind];
  bar.follow?.abort();
  const controller = new AbortController();
  bar.follow = controller;
  bar.id = study.id;
  bar.submit.disabled = true;
  bar.cancel.hidden = false;
  bar.progress.hidden = false;
  let last = 0;
  let seen = -1;
  const onEvent = (event, s) => {
    bar.progress.value = s.progress;
    bar.status.textContent = describeStatus(kind, s);
    if (s.n_done > 0 && s.n_done !== seen && Date.now() - last > REFRESH_MS && kind !== "comparison" && kind !== "optimization") {
      seen = s.n_done;
      last = Date.now();
      show(kind, s, { partial: true });
    }
  };
  let end = null;
  try {
    end = await followEvents(`${FAMILIES[kind].path}/${study.id}/events`, onEvent, controller.signal);
  } catch (err) {
    if (!controller.signal.aborted) banner($("#study-error"), explain(err));
  }
  if (bar.follow !== controller) return; // another study of the kind is followed now
  bar.follow = null;
  bar.submit.disabled = false;
  bar.cancel.hidden = true;
  bar.progress.hidden = true;
  refreshList();
  if (!end) return;
  bar.status.textContent = describeStatus(kind, end);
  await show(kind, end, { open: true });
}

function base(formNode) {
  try {
    const { design, scenario } = page.readBase();
    return { ...scenario, design };
  } catch (err) {
    reportStudy(err, formNode);
    return null;
  }
}

export function named(body, input) {
  const name = input.value.trim();
  return name ? { name, ...body } : body;
}

// ``build(scenario)``: the study's body (or null); ``before(body)``, what comes first (a
// comparison's uncertainty study): false when it was refused (nothing runs), or what follows the
// study's creation, ``then(study)``, or null.
export function onSubmit(kind, build, before) {
  const formNode = $(`#${kind}-form`);
  formNode.addEventListener("submit", (e) => {
    e.preventDefault();
    clearStudyErrors(formNode);
    const scenario = base(formNode);
    if (!scenario) return;
    const body = build(scenario);
    if (body) submit(kind, formNode, body, before);
  });
}
