// The form built into the page's boxes (index.html) from its spec (form/spec.js), the hull
// families of GET /catalog/hull-families, the fin sections of GET /catalog/fin-sections, the
// switches of GET /catalog/hydro-switches, the design's methods of GET /catalog/design-fields and
// the maneuvers of GET /catalog/maneuvers.

import { el } from "../dom.js";
import { catalog, designField, designUnit, scenarioSetting, settingPath, shownUnit } from "./catalog.js";
import { tableText } from "./documents.js";
import { checkField, errorParagraph, inputId, numberField, selectField, specField, textField } from "./fields.js";
import { FIN, SECTIONS } from "./spec.js";

export function buildForm(root, families, switches) {
  const q = (sel) => root.querySelector(sel);
  q("#hydro-fields").append(
    selectField("design:method", "Method", designField("method").choices),
    ...switches.map((s) => selectField(`design:hydro.${s.key}`, s.label, [{ value: "", label: `default (${s.default ?? "none"})` }, ...s.choices])),
    numberField("design:hydro.fin_aspect_ratio_factor", "Fin AR factor (blank: default)", designUnit("design:hydro.fin_aspect_ratio_factor"), {
      step: 0.1,
      placeholder: `default: ${designField("hydro.fin_aspect_ratio_factor").default_rule}`,
    }),
  );
  q("#override-fields").append(
    textField("design:derivatives_override", "Imported derivatives: JSON {\"Yvv\": -1310} or one “Name value” a line", {
      rows: 5,
      placeholder: '{"Yvv": -113.4, "Nrr": -9.2}',
    }),
  );
  q("#family-select").append(familySelect(families));
  for (const f of families) q("#family-params").append(familyParams(f));
  q("#hull-fields").append(...sectionFields("#hull-fields"));
  for (const [key, title] of [
    ["rudder", "Rudders (upper and lower)"],
    ["stern_plane", "Stern planes (port and starboard)"],
  ]) {
    const box = el("fieldset", { class: "sub grid" }, el("legend", { text: title }));
    box.append(checkField(`design:fins.${key}.present`, "fitted"));
    for (const [name, label, step] of FIN) {
      const path = `design:fins.${key}.${name}`;
      box.append(numberField(path, label, designUnit(path), { step }));
    }
    q("#fin-fields").append(box);
  }
  q("#fin-fields").append(
    el(
      "div",
      { class: "grid" },
      numberField("design:fins.max_deflection_deg", "Max deflection", designUnit("design:fins.max_deflection_deg")),
      numberField("design:fins.max_rate_deg_s", "Max rate", designUnit("design:fins.max_rate_deg_s")),
    ),
  );
  q("#section-fields").append(sectionRadios());
  q("#propeller-fields").append(...sectionFields("#propeller-fields"));
  q("#fluid-fields").append(...sectionFields("#fluid-fields"));
  q("#current-fields").append(
    selectField("scenario:current.mode", "Current", [
      { value: "constant", label: "constant" },
      { value: "profile", label: "depth profile" },
    ]),
    numberField("scenario:current.speed_m_s", "Speed", declaredUnit("scenario:current.speed_m_s")),
    numberField("scenario:current.direction_deg", "Towards (from north)", declaredUnit("scenario:current.direction_deg")),
    textField("scenario:current.profile", `Profile: ${columnsText(catalog.scenarioSettings.profile)}, one a line`, {
      rows: 3,
      placeholder: "0 0.2 90\n10 0.1 45",
    }),
  );
  q("#maneuver-type").append(
    selectField("scenario:maneuver.type", "Maneuver type", catalog.maneuvers.map((m) => ({ value: m.type, label: m.title }))),
  );
  for (const m of catalog.maneuvers) {
    const box = el("div", { class: "grid maneuver", "data-maneuver": m.type, hidden: true });
    for (const s of m.settings) box.append(settingField(m.type, s));
    q("#maneuver-fields").append(box);
  }
}

// A maneuver's setting (GET /catalog/maneuvers) as the input of its kind; a default that depends on
// the design is left blank, the rule as the placeholder (the core applies it).
function settingField(type, s) {
  const path = settingPath(type, s);
  if (s.kind === "flag") return checkField(path, s.label);
  if (s.kind === "choice") return selectField(path, s.label, s.choices);
  if (s.kind === "table") return tableField(path, s);
  return numberField(path, s.label, shownUnit(s.unit), { placeholder: s.default_rule ? `default: ${s.default_rule}` : undefined });
}

// The input of a declared table (a maneuver's setting, a hull family's own table): one row a line,
// its columns' labels and units in its label, its example (if any) as the placeholder.
function tableField(path, table, hint) {
  const node = specField(path, `${table.label}: ${columnsText(table.columns)}, one row a line${hint ? ` (${hint})` : ""}`, "table", {
    columns: table.columns.map((c) => c.name),
  });
  if (table.example) node.querySelector("textarea").placeholder = tableText(table.example, table);
  return node;
}

// A table's columns (declared settings) for its label: "time [s]  depth [m]".
function columnsText(columns) {
  return columns.map((c) => `${c.label.toLowerCase()} [${shownUnit(c.unit)}]`).join("  ");
}

// A row's unit left null: the design field's, or the scenario setting's (a choice's: its choices).
function declaredUnit(path) {
  if (!path.startsWith("scenario:")) return designUnit(path);
  const setting = scenarioSetting(path.slice(9));
  return setting.kind === "choice" ? setting.choices : shownUnit(setting.unit);
}

function sectionFields(box) {
  return SECTIONS[box].map(([path, label, unit, step]) => specField(path, label, unit ?? declaredUnit(path), { step }));
}

function familySelect(families) {
  return selectField(
    "design:hull.family",
    "Hull form class",
    families.map((f) => ({ value: f.name, label: f.title })),
  );
}

// A family's own shape parameters, shown while it is the chosen one.
function familyParams(f) {
  const box = el("div", { class: "family-params grid", "data-family": f.name, hidden: true });
  for (const p of f.parameters) {
    const node = numberField(`design:hull.${f.name}.${p.name}`, p.label, shownUnit(p.unit), { step: "any" });
    node.querySelector("input").dataset.default = p.default;
    box.append(node);
  }
  if (f.table) box.append(tableField(`design:hull.${f.table.name}`, f.table, "paste from a spreadsheet"));
  if (!f.parameters.length && !f.table) {
    box.append(el("p", { class: "note", text: "No shape parameters: the standard body scaled to L and D." }));
  }
  box.append(el("p", { class: "note", text: f.constraints.join("; ") }));
  return box;
}

// The wing section profile of the fins: one radio a section of GET /catalog/fin-sections.
function sectionRadios() {
  const sections = el("div", { class: "radios", role: "radiogroup", "aria-label": "Wing section profile" });
  for (const { name: value } of catalog.sections) {
    const label = value.replace(/^NACA/, "NACA ");
    const id = inputId(value);
    sections.append(
      el("span", { class: "radio" },
        el("input", { type: "radio", name: "fin-section", id, value, "data-path": "design:fins.section" }),
        el("label", { for: id, text: label })),
    );
  }
  sections.append(errorParagraph());
  return sections;
}
