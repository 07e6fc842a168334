// web/js/steering_panel.js on the checked-in configs/case.schema.json and the reference preset:
// the control panel offers exactly the case's steerable numbers (docs/case-file.md, "Steering"),
// with the schema's ranges and units, leaves out a ramped member, and makes the merge patch that
// sets what was changed (a vector component as the whole vector).
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { mergePatchOf, steerableNumbers } from "../../../web/js/steering_panel.js";

const read = (path) => JSON.parse(readFileSync(new URL(path, import.meta.url), "utf8"));
const schema = read("../../../configs/case.schema.json");
const reference = read("../../../configs/paper/inelastic.json");

test("the fields are the steerable numbers the reference case has", () => {
  const fields = steerableNumbers(schema, reference);
  assert.deepEqual(fields.map((f) => f.pointer).sort(), [
    "/boundaries/bottom/inflow_velocity_m_s", "/feed/particles_per_s", "/feed/velocity_m_s/0",
    "/feed/velocity_m_s/1", "/output/checkpoint_interval_s", "/output/snapshot_interval_s",
    "/time/end_s",
  ].sort());
  const inflow = fields.find((f) => f.pointer === "/boundaries/bottom/inflow_velocity_m_s");
  assert.equal(inflow.value, 6.5);
  assert.equal(inflow.unit, "m/s");
  assert.equal(inflow.minimum, 0);
  assert.equal(inflow.maximum, 1000);
});

test("a ramped member has no field: its ramp drives it", () => {
  const ramped = { ...reference, schedule: { ramps: [{ member: "/boundaries/bottom/inflow_velocity_m_s" }] } };
  assert.ok(!steerableNumbers(schema, ramped).some((f) => f.pointer.startsWith("/boundaries")));
});

test("the merge patch sets each change, a vector component with its vector", () => {
  const patch = mergePatchOf([{ pointer: "/boundaries/bottom/inflow_velocity_m_s", value: 8 },
                              { pointer: "/feed/velocity_m_s/1", value: 0.8 }], reference);
  assert.deepEqual(patch, { boundaries: { bottom: { inflow_velocity_m_s: 8 } },
                            feed: { velocity_m_s: [0, 0.8] } });
});
