// A study's state in words: its progress line beside the run bar, its title above its views.

import { fmt } from "../dom.js";
import { FAMILIES } from "./state.js";

export function describeStatus(kind, s) {
  const what = `${FAMILIES[kind].noun} ${s.id.slice(0, 8)}`;
  const failed = s.n_failed ? `, ${s.n_failed} failed` : "";
  if (s.status === "queued") return `${what}: queued`;
  if (s.status === "running") return `${what}: running, ${s.n_done} of ${s.n_points} points${failed} (${Math.round(100 * s.progress)} %)`;
  if (s.status === "succeeded") return `${what} succeeded: ${s.n_done} points${failed}, in ${fmt(s.run_s, 3)} s`;
  if (s.status === "cancelled") return `${what} cancelled: ${s.n_done} of ${s.n_points} points done`;
  return `${what} failed: ${s.error?.detail || "no reason given"}`;
}

export function title(s) {
  const failed = s.n_failed ? `, ${s.n_failed} failed` : "";
  return `${s.name} ${s.id.slice(0, 8)}: ${s.status}, ${s.n_done} of ${s.n_points} points${failed}`;
}
