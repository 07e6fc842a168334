// web/js/histogram.js: the viewer's histograms are binned to the range of their data in round
// bin widths, so that a spread of 0.3 m/s gets some thirty bins rather than the two of the
// diagnostic series' fixed 0.5 m/s bins, and every value is counted once.
import { test } from "node:test";
import assert from "node:assert/strict";
import { binToRange, roundBinWidth } from "../../../web/js/histogram.js";

test("bin widths are 1, 2, 2.5 or 5 times a power of ten, at least the span over the bins", () => {
  assert.equal(roundBinWidth(3, 30), 0.1);
  assert.equal(roundBinWidth(0.3, 30), 0.01);
  assert.equal(roundBinWidth(4.5, 30), 0.2);
  assert.equal(roundBinWidth(7, 30), 0.25);
  assert.equal(roundBinWidth(12, 30), 0.5);
  assert.equal(roundBinWidth(0, 30), 0);
  assert.equal(roundBinWidth(NaN, 30), 0);
});

test("a narrow spread far from zero is resolved, and every value counted once", () => {
  // Like the reference riser's particles: vertical velocities between 0.62 and 0.93 m/s.
  const values = Float32Array.from({ length: 1000 }, (_, k) => 0.62 + 0.31 * ((k * 0.618) % 1));
  const { centres, counts, width } = binToRange(values, 30);
  assert.equal(width, 0.02);
  assert.ok(counts.length >= 15 && counts.length <= 31, `${counts.length} bins`);
  assert.equal(counts.reduce((a, b) => a + b, 0), 1000);
  assert.ok(centres[0] - width / 2 <= 0.62 && centres.at(-1) + width / 2 > 0.93);
  for (let k = 1; k < centres.length; ++k) assert.ok(Math.abs(centres[k] - centres[k - 1] - width) < 1e-12);
});

test("equal values make one bin, values that are not finite are left out, none makes none", () => {
  const one = binToRange([2, 2, 2]);
  assert.equal(one.counts.length, 1);
  assert.deepEqual(one.counts, [3]);
  assert.ok(one.centres[0] - one.width / 2 <= 2 && one.centres[0] + one.width / 2 > 2);
  assert.deepEqual(binToRange([NaN, Infinity, 1, 3]).counts.reduce((a, b) => a + b, 0), 2);
  assert.deepEqual(binToRange([]), { centres: [], counts: [], width: 0 });
  const zero = binToRange([0, 0]);
  assert.equal(zero.counts[0], 2, "all at rest still makes a bin");
});

test("negative and positive values share round bin edges", () => {
  const { centres, counts, width } = binToRange([-1.3, -0.2, 0, 0.4, 1.7], 30);
  assert.equal(width, 0.1);
  assert.equal(counts.reduce((a, b) => a + b, 0), 5);
  assert.ok(Math.abs((centres[0] - width / 2) / width - Math.round((centres[0] - width / 2) / width)) < 1e-9,
            "the first edge is a multiple of the width");
});
