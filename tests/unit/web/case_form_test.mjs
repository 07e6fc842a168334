// The pure parts of web/js/case_form.js: the RFC 7396 merge patch that a submission sends as
// overrides, and the JSON pointers of the daemon's 422 answers (RFC 6901).
import { test } from "node:test";
import assert from "node:assert/strict";
import { mergePatch, pointerUnder } from "../../../web/js/case_form.js";

// RFC 7396 section 3: applying the patch to the base gives the target.
function applyPatch(base, patch) {
  if (patch === null || typeof patch !== "object" || Array.isArray(patch)) return patch;
  const out = base !== null && typeof base === "object" && !Array.isArray(base) ? { ...base } : {};
  for (const [key, value] of Object.entries(patch)) {
    if (value === null) delete out[key];
    else out[key] = applyPatch(out[key], value);
  }
  return out;
}

const preset = {
  time: { dt_s: 5e-5, end_s: 1.2 },
  species: [{ name: "sand", diameter_m: 0.0007, density_kg_m3: 2650 }],
  boundaries: { bottom: { kind: "velocity_inlet", inflow_velocity_m_s: 6.5, particles: "reflect" } },
  gravity_m_s2: [0, -9.81],
};

test("an unchanged case gives an empty patch", () => {
  assert.deepEqual(mergePatch(preset, structuredClone(preset)), {});
});

test("one changed number gives just that member", () => {
  const target = structuredClone(preset);
  target.time.end_s = -1;
  assert.deepEqual(mergePatch(preset, target), { time: { end_s: -1 } });
});

test("arrays are replaced whole, removed members become null, and the patch applies back", () => {
  const target = structuredClone(preset);
  target.species[0].diameter_m = 0.0005;
  target.boundaries.bottom = { kind: "wall", tangential_velocity_m_s: 0 };
  const patch = mergePatch(preset, target);
  assert.deepEqual(patch.species, target.species);
  assert.deepEqual(patch.boundaries.bottom,
                   { kind: "wall", tangential_velocity_m_s: 0, inflow_velocity_m_s: null, particles: null });
  assert.equal(patch.time, undefined);
  assert.deepEqual(applyPatch(preset, patch), target);
});

test("pointers of a preset submission are read relative to /overrides", () => {
  assert.equal(pointerUnder("/overrides", "/overrides/time/end_s"), "/time/end_s");
  assert.equal(pointerUnder("/overrides", "/overrides/species/0/diameter_m"), "/species/0/diameter_m");
  assert.equal(pointerUnder("/overrides", "/overrides"), "");
  assert.equal(pointerUnder("/overrides", "/overridesX/a"), null);
  assert.equal(pointerUnder("/overrides", "/preset"), null);
});
