// web/js/colour.js: the colour levels and scales the canvas uses, and the number formats of
// the read-out and the plot axes.
import { test } from "node:test";
import assert from "node:assert/strict";
import { decimalsFor, diverging, formatNumber, simulationRateText, speedLevel, underlayPosition,
         verticalVelocityLevel, viridis } from "../../../web/js/colour.js";

test("speeds map to levels 0..levels-1, saturating above the scale and at 0 for non-speeds", () => {
  assert.equal(speedLevel(0, 5, 64), 0);
  assert.equal(speedLevel(2.5, 5, 64), 32);
  assert.equal(speedLevel(4.99, 5, 64), 63);
  assert.equal(speedLevel(7, 5, 64), 63);
  assert.equal(speedLevel(-1, 5, 64), 0);
  assert.equal(speedLevel(NaN, 5, 64), 0);
});

test("vertical velocities map from -scale (level 0) through rest (the middle) to +scale", () => {
  assert.equal(verticalVelocityLevel(-5, 5, 64), 0);
  assert.equal(verticalVelocityLevel(0, 5, 64), 32);
  assert.equal(verticalVelocityLevel(4.99, 5, 64), 63);
  assert.equal(verticalVelocityLevel(-9, 5, 64), 0, "faster down saturates");
  assert.equal(verticalVelocityLevel(9, 5, 64), 63, "faster up saturates");
  assert.equal(verticalVelocityLevel(NaN, 5, 64), 32, "not a velocity: at rest");
  const [down, rest, up] = [diverging(0), diverging(0.5), diverging(1)];
  assert.ok(down[2] > down[0] && up[0] > up[2], "blue down, red up");
  assert.ok(Math.max(...rest) - Math.min(...rest) < 10, "grey at rest");
});

test("porosity runs from empty gas (dark) to the floor (light), gas speed the other way", () => {
  assert.equal(underlayPosition(1, 0.35, 1, true), 0);
  assert.equal(underlayPosition(0.35, 0.35, 1, true), 1);
  assert.equal(underlayPosition(3, 0, 6, false), 0.5);
  assert.equal(underlayPosition(3, 3, 3, false), 0.5, "an empty range takes the middle");
});

test("viridis has its published end points and clamps outside [0, 1]", () => {
  assert.deepEqual(viridis(0), [68, 1, 84]);
  assert.deepEqual(viridis(1), [253, 231, 37]);
  assert.deepEqual(viridis(-3), viridis(0));
  assert.deepEqual(viridis(NaN), viridis(0));
});

test("tick spacings get exactly the decimals their multiples need", () => {
  assert.equal(decimalsFor(1), 0);
  assert.equal(decimalsFor(2.5), 1);
  assert.equal(decimalsFor(0.0005), 4);
  assert.equal(decimalsFor(0.00025), 5);
  assert.equal(decimalsFor(20), 0);
});

test("numbers and the simulation rate read plainly", () => {
  assert.equal(formatNumber(0.00195), "0.00195");
  assert.equal(formatNumber(1234567), "1.23e+6");
  assert.equal(formatNumber(NaN), "–");
  assert.equal(simulationRateText(0.00195), "1.95 ms simulated per wall-clock second");
  assert.equal(simulationRateText(2), "2 s simulated per wall-clock second");
  assert.equal(simulationRateText(0), "");
});
