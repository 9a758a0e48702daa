// What the parts of the page share: the form, the page's state (also ``window.auvsim``), the
// design as typed or its error at its field, and an error of the API shown beside the field it
// names.

import { ApiError, ConnectionLost, explain } from "../api.js";
import { $, banner } from "../dom.js";
import { readDesign } from "../form/documents.js";
import { problemPath, showError } from "../form/errors.js";

export const form = $("#design-form");
export const state = {
  families: [], design: null, job: null, follow: null, charts: [], runs: [], runsTitle: null, runsOwner: null, view3d: null, derivatives: null,
  uncertainty: null, uncCharts: [], uncertaintyLimits: null, stability: null,
};
window.auvsim = state; // for the browser tests and the curious

// An error from the API beside the field it names; otherwise in ``fallback``.
export function report(err, context, fallback) {
  if (err instanceof ConnectionLost) return; // the connection banner says it
  const path = err instanceof ApiError ? problemPath(err.field, context) : err.field;
  if (path && showError(form, path, err.message)) {
    banner(fallback, `${explain(err)} (see the field marked in red)`);
    return;
  }
  banner(fallback, explain(err));
}

// The design document of the form, or null with its error shown at its field.
export function designOrError() {
  try {
    return readDesign(form, state.families);
  } catch (err) {
    showError(form, err.field || "design:name", err.message);
    return null;
  }
}
