// The viewer's control panel for a live run (docs/api.md, "Steering a run"): a field for each
// steerable number of the run's case, with the range and unit the case schema gives it, and an
// Apply that sends the changed ones as one merge patch (PATCH /api/v1/runs/{id}) with the run's
// steering ETag as If-Match. steerableNumbers is pure, and tested in Node.

import * as api from "./api.js";
import { childPointer, mergePatch } from "./json_patch.js";
import { element } from "./ui.js";

// Follows a schema node to the nodes marked x-steerable, as sim/case/case_steering.cpp does:
// an object's members and its branches (oneOf, anyOf, allOf) are at the same pointer.
function collectSteerable(node, pointer, found) {
  if (!node || typeof node !== "object") return;
  if (node["x-steerable"] === true) {
    found.push({ pointer, node });
    return;
  }
  for (const [key, member] of Object.entries(node.properties ?? {})) {
    collectSteerable(member, childPointer(pointer, key), found);
  }
  for (const branches of ["oneOf", "anyOf", "allOf"]) {
    for (const branch of node[branches] ?? []) collectSteerable(branch, pointer, found);
  }
}

const unescapeToken = (token) => token.replaceAll("~1", "/").replaceAll("~0", "~");

function valueAt(value, pointer) {
  let at = value;
  for (const token of pointer.split("/").slice(1)) {
    if (at === null || typeof at !== "object") return undefined;
    at = at[unescapeToken(token)];
  }
  return at;
}

// The steerable numbers the case has: [{pointer, label, unit, minimum, maximum, value}], a vector
// as one field per component (pointer .../0, .../1); members the case lacks (a feed of a case
// without one) and lists (an inflow profile) have none. A ramped member is left out: its ramp
// drives it.
export function steerableNumbers(schema, caseValue) {
  const found = [];
  collectSteerable(schema, "", found);
  const ramped = new Set((caseValue?.schedule?.ramps ?? []).map((r) => r.member));
  const fields = [];
  const seen = new Set();
  const add = (pointer, node, value) => {
    if (seen.has(pointer) || ramped.has(pointer) || typeof value !== "number") return;
    seen.add(pointer);
    fields.push({
      pointer, value, unit: node["x-unit"] ?? node.items?.["x-unit"] ?? "",
      label: pointer.slice(1).replaceAll("/", " · "),
      minimum: node.minimum ?? node.exclusiveMinimum ?? node.items?.minimum,
      maximum: node.maximum ?? node.exclusiveMaximum ?? node.items?.maximum,
    });
  };
  for (const { pointer, node } of found) {
    const value = valueAt(caseValue, pointer);
    if (Array.isArray(value) && node.type === "array" && node.items?.type === "number") {
      value.forEach((component, k) => add(`${pointer}/${k}`, node, component));
    } else {
      add(pointer, node, value);
    }
  }
  return fields;
}

// The merge patch that sets each pointer's value in the case (a vector component changes the
// whole vector, as a merge patch replaces arrays).
export function mergePatchOf(changes, caseValue) {
  const target = structuredClone(caseValue);
  for (const { pointer, value } of changes) {
    const tokens = pointer.split("/").slice(1).map(unescapeToken);
    const holder = tokens.slice(0, -1).reduce((at, token) => at[token], target);
    holder[tokens[tokens.length - 1]] = value;
  }
  return mergePatch(caseValue, target);
}

export class SteeringPanel {
  // `run` is the run as GET /api/v1/runs/{id} answers it; `steered` hears each change taken.
  constructor(container, schema, run, steered) {
    this.run = run;
    this.steered = steered;
    this.fields = steerableNumbers(schema, run.case);
    this.inputs = this.fields.map((field) => element("input", {
      type: "text", inputmode: "decimal", size: "7", name: field.pointer, value: String(field.value),
      "aria-label": field.pointer, "data-pointer": field.pointer,
    }));
    this.status = element("div", { class: "steer-status", role: "status", "data-testid": "steer-status" });
    const rows = this.fields.map((field, k) => element("label", { class: "steer-field" }, [
      `${field.label} `, this.inputs[k],
      ` ${field.unit}`,
      element("span", { class: "range" },
              field.minimum !== undefined && field.maximum !== undefined
                ? ` [${field.minimum}, ${field.maximum}]` : ""),
    ]));
    this.apply = element("button", { type: "submit" }, "Apply");
    this.form = element("form", { class: "steering", "data-testid": "steering" }, [
      element("h3", {}, "Steer the run"), ...rows, this.apply, this.status]);
    this.form.addEventListener("submit", (event) => {
      event.preventDefault();
      this.send();
    });
    container.append(this.form);
  }

  // The run's latest state: its ETag, its case (values in force) and whether it can be steered.
  update(run) {
    this.run = { ...this.run, ...run };
    this.form.hidden = api.terminalStates.has(this.run.state);
  }

  async send() {
    const changes = [];
    for (const [k, field] of this.fields.entries()) {
      const value = Number(this.inputs[k].value);
      if (!Number.isFinite(value) || this.inputs[k].value.trim() === "") {
        this.status.textContent = `${field.pointer}: a number, please`;
        return;
      }
      if (value !== field.value) changes.push({ pointer: field.pointer, value });
    }
    if (changes.length === 0) {
      this.status.textContent = "Nothing changed.";
      return;
    }
    this.apply.disabled = true;
    try {
      const answer = await api.steerRun(this.run.id, mergePatchOf(changes, this.run.case),
                                        this.run.steering_etag);
      for (const change of changes) this.fields.find((f) => f.pointer === change.pointer).value = change.value;
      this.run = { ...this.run, steering_etag: answer.steering_etag };
      this.status.textContent = `Taken at step ${answer.steered.step} (t = ${answer.steered.time_s.toFixed(4)} s).`;
      this.status.dataset.step = String(answer.steered.step);
      this.steered(answer);
    } catch (error) {
      const errors = error.problem?.errors ?? [];
      this.status.textContent = errors.length
        ? errors.map((e) => `${e.pointer || "the patch"}: ${e.detail}`).join("; ")
        : error.message;
    } finally {
      this.apply.disabled = false;
    }
  }
}
