// web/js/frame.js against the layout of docs/api.md ("Binary layout"), with a frame built here
// byte by byte: header, section table, 8-aligned sections, and a quantised u16 field.
import { test } from "node:test";
import assert from "node:assert/strict";
import { decodeFrame, matrixRows, scalarValues } from "../../../web/js/frame.js";

// Sections: [kind, element, values, add, scale]; element 1 f32, 2 u16, 3 u8, 4 f64.
function encode({ sequence, step, time, particles, nx, ny }, sections) {
  const sizes = { 1: 4, 2: 2, 3: 1, 4: 8 };
  let offset = 48 + 24 * sections.length;
  const placed = sections.map(([kind, element, values, add = 0, scale = 1]) => {
    const at = offset;
    offset += Math.ceil((values.length * sizes[element]) / 8) * 8;
    return { kind, element, values, add, scale, at };
  });
  const buffer = new ArrayBuffer(offset);
  const view = new DataView(buffer);
  [..."RSF1"].forEach((c, k) => view.setUint8(k, c.charCodeAt(0)));
  view.setUint32(4, sections.length, true);
  view.setBigUint64(8, BigInt(sequence), true);
  view.setBigInt64(16, BigInt(step), true);
  view.setFloat64(24, time, true);
  view.setUint32(32, particles, true);
  view.setUint32(36, nx, true);
  view.setUint32(40, ny, true);
  placed.forEach((s, k) => {
    const entry = 48 + 24 * k;
    view.setUint32(entry, s.kind, true);
    view.setUint32(entry + 4, s.element, true);
    view.setUint32(entry + 8, s.at, true);
    view.setUint32(entry + 12, s.values.length, true);
    view.setFloat32(entry + 16, s.add, true);
    view.setFloat32(entry + 20, s.scale, true);
    const write = { 1: (o, v) => view.setFloat32(o, v, true), 2: (o, v) => view.setUint16(o, v, true),
                    3: (o, v) => view.setUint8(o, v), 4: (o, v) => view.setFloat64(o, v, true) }[s.element];
    s.values.forEach((v, n) => write(s.at + n * sizes[s.element], v));
  });
  return buffer;
}

const header = { sequence: 7, step: 1200, time: 0.06, particles: 3, nx: 2, ny: 1 };

test("the header and every section decode to their values", () => {
  const frame = decodeFrame(encode(header, [
    [1, 1, [0.01, 0.02, 0.03, 0.5, 0.07, 0.25]],
    [2, 3, [0, 1, 1]],
    [3, 1, [0.5, 1.25, 3]],
    [4, 2, [0, 65535], 0.4, 0.6 / 65535],  // porosity 0.4 and 1.0, quantised
    [7, 4, [812, 0.25]],
    [8, 4, [1, 2, 3, 4, 5]],
  ]));
  assert.equal(frame.sequence, 7);
  assert.equal(frame.step, 1200);
  assert.equal(frame.time_s, 0.06);
  assert.deepEqual([frame.particles, frame.nx, frame.ny], [3, 2, 1]);
  assert.deepEqual(Array.from(frame.position), Array.from(new Float32Array([0.01, 0.02, 0.03, 0.5, 0.07, 0.25])));
  assert.deepEqual(Array.from(frame.species), [0, 1, 1]);
  assert.deepEqual(Array.from(frame.speed), [0.5, 1.25, 3]);
  // A u16 value is offset + scale * stored: within float32 rounding of 0.4 and 1.0.
  assert.ok(Math.abs(frame.porosity[0] - 0.4) < 1e-6 && Math.abs(frame.porosity[1] - 1) < 1e-6);
  assert.equal(frame.gas_velocity, undefined, "a section not sent stays absent");
  assert.deepEqual(scalarValues(frame, [{ name: "particles_in_riser" }, { name: "cluster_particle_fraction" }]),
                   { particles_in_riser: 812, cluster_particle_fraction: 0.25 });
  const rows = matrixRows(frame, [{ name: "a", axis: { values: [0, 1] } }, { name: "b", axis: { values: [0, 1, 2] } }]);
  assert.deepEqual(Array.from(rows.a), [1, 2]);
  assert.deepEqual(Array.from(rows.b), [3, 4, 5]);
});

test("a section kind newer than the viewer is skipped, a bad magic is refused", () => {
  const frame = decodeFrame(encode(header, [[99, 4, [1]], [3, 1, [1, 2, 3]]]));
  assert.deepEqual(Array.from(frame.speed), [1, 2, 3]);
  const bad = encode(header, []);
  new DataView(bad).setUint8(0, "X".charCodeAt(0));
  assert.throws(() => decodeFrame(bad), /not a riser frame/);
});

test("matrix rows stop where the section ends", () => {
  const frame = decodeFrame(encode(header, [[8, 4, [1, 2, 3]]]));
  const rows = matrixRows(frame, [{ name: "a", axis: { values: [0, 1] } }, { name: "b", axis: { values: [0, 1] } }]);
  assert.deepEqual(Object.keys(rows), ["a"]);
});
