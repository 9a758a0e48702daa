// The errors of the API next to the input that they name: the form path of a problem's field, the
// input it names, marked and its message shown, and cleared again.

import { input, val } from "./documents.js";

export function clearErrors(root, doc) {
  for (const node of root.querySelectorAll(doc ? `[data-path^="${doc}:"]` : "[data-path]")) {
    node.removeAttribute("aria-invalid");
    const err = errorNode(node);
    if (err) {
      err.hidden = true;
      err.textContent = "";
    }
  }
}

function errorNode(node) {
  return node.closest(".field, .radios")?.querySelector(".field-error");
}

// ``node`` marked invalid, ``message`` in its error paragraph (if it has one).
export function markInvalid(node, message) {
  node.setAttribute("aria-invalid", "true");
  const err = errorNode(node);
  if (err) {
    err.textContent = message;
    err.hidden = false;
  }
}

// The input a problem's field names: the exact path, else its nearest named parent
// ("design:hull.offsets.x_m[2]" → "design:hull.offsets"); a maneuver key lives under its type.
function inputFor(root, path) {
  const [doc, rest] = path.split(":");
  let p = rest;
  const kind = val(root, "scenario:maneuver.type");
  while (p) {
    const candidates = [`${doc}:${p}`];
    if (doc === "scenario" && p.startsWith("maneuver.") && p !== "maneuver.type") {
      candidates.unshift(`scenario:maneuver.${kind}.${p.slice(9)}`);
    }
    if (doc === "design" && /^fins\.(rudder|stern_plane)$/.test(p)) candidates.push(`${doc}:${p}.present`);
    if (doc === "scenario" && p === "current") candidates.push("scenario:current.mode");
    for (const c of candidates) {
      const node = input(root, c);
      if (node) return node;
    }
    const cut = Math.max(p.lastIndexOf("."), p.lastIndexOf("["));
    if (cut < 0) break;
    p = p.slice(0, cut);
  }
  return null;
}

// Show ``message`` next to the field that ``path`` names; false when no input shows it.
export function showError(root, path, message) {
  const node = inputFor(root, path);
  if (!node) return false;
  markInvalid(node, message);
  const box = node.closest("details");
  if (box) box.open = true;
  return true;
}

// The form path of a problem's field, by the route that answered it.
export function problemPath(field, context) {
  if (!field) return null;
  if (context === "job") {
    if (field.startsWith("scenario.design.")) return `design:${field.slice(16)}`;
    if (field.startsWith("scenario.")) return `scenario:${field.slice(9)}`;
    return null;
  }
  return `design:${field.replace(/^body\./, "")}`;
}
