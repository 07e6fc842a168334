// Decodes a binary stream frame (docs/api.md, "Binary layout"). Sections are typed-array views
// of the message where the element type allows, so a frame of 20 000 particles costs no copy.

const sectionNames = {
  1: "position", 2: "species", 3: "speed", 4: "porosity", 5: "gas_velocity", 6: "pressure",
  7: "scalars", 8: "matrices", 9: "vertical_velocity",
};
const headerBytes = 48;
const entryBytes = 24;

function sectionValues(buffer, element, offset, count, add, scale) {
  switch (element) {
    case 1: return new Float32Array(buffer, offset, count);
    case 3: return new Uint8Array(buffer, offset, count);
    case 4: return new Float64Array(buffer, offset, count);
    case 2: {
      const stored = new Uint16Array(buffer, offset, count);
      const values = new Float32Array(count);
      for (let k = 0; k < count; ++k) values[k] = add + scale * stored[k];
      return values;
    }
    default: throw new Error(`frame: unknown element type ${element}`);
  }
}

export function decodeFrame(buffer) {
  const view = new DataView(buffer);
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, 4));
  if (magic !== "RSF1") throw new Error("not a riser frame");
  const sections = view.getUint32(4, true);
  const frame = {
    sequence: Number(view.getBigUint64(8, true)),
    step: Number(view.getBigInt64(16, true)),
    time_s: view.getFloat64(24, true),
    particles: view.getUint32(32, true),
    nx: view.getUint32(36, true),
    ny: view.getUint32(40, true),
  };
  for (let k = 0; k < sections; ++k) {
    const entry = headerBytes + entryBytes * k;
    const name = sectionNames[view.getUint32(entry, true)];
    if (!name) continue;  // a section newer than this viewer
    frame[name] = sectionValues(buffer, view.getUint32(entry + 4, true),
                                view.getUint32(entry + 8, true), view.getUint32(entry + 12, true),
                                view.getFloat32(entry + 16, true), view.getFloat32(entry + 20, true));
  }
  return frame;
}

// The matrices section split by the hello's matrix descriptions: {name: Float64Array row}.
export function matrixRows(frame, matrices) {
  const rows = {};
  if (!frame.matrices) return rows;
  let at = 0;
  for (const matrix of matrices) {
    const length = matrix.axis.values.length;
    if (at + length > frame.matrices.length) break;
    rows[matrix.name] = frame.matrices.subarray(at, at + length);
    at += length;
  }
  return rows;
}

// The scalars section by name: {name: value}.
export function scalarValues(frame, scalars) {
  const values = {};
  if (!frame.scalars) return values;
  scalars.forEach((scalar, k) => {
    if (k < frame.scalars.length) values[scalar.name] = frame.scalars[k];
  });
  return values;
}
