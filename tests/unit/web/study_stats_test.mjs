// The study page's arithmetic and text (web/js/study_stats.js), against values worked out by
// hand: the mean and standard error (s / sqrt(n), n - 1 in s) of three runs at each point, cut
// to the shortest run, and the share of each run's initial bed.
import { test } from "node:test";
import assert from "node:assert/strict";
import {
  bandColumns, countsText, createdText, durationText, etaText, fig8Curves, meanAndStandardError,
  meanCurve, meanErrorText, statisticLabel, studyProgressText, summaryTable,
} from "../../../web/js/study_stats.js";

// A series answer as GET /runs/{id}/series?columns=... gives it.
const answer = (time, particles, initial) => ({
  columns: [
    { name: "time_s", unit: "s", values: time },
    { name: "particles_in_riser", unit: "1", values: particles },
    { name: "initial_particles_in_riser", unit: "1", values: initial },
  ],
});

// Three seeds of one member; the second ends first (3 records), so every curve has 3 points.
// The initial beds differ (60, 40, 50) so that the share is taken per run.
const runs = [
  answer([0, 0.01, 0.02, 0.03], [60, 58, 50, 40], [60, 45, 30, 24]),
  answer([0, 0.01, 0.02], [60, 56, 44], [40, 36, 20]),
  answer([0, 0.01, 0.02, 0.03, 0.04], [60, 60, 53, 41, 30], [50, 50, 20, 10, 5]),
];

const close = (actual, expected, what) => {
  assert.equal(actual.length, expected.length, `${what}: length`);
  actual.forEach((a, k) => assert.ok(Math.abs(a - expected[k]) < 1e-12,
                                     `${what}[${k}]: ${a}, expected ${expected[k]}`));
};

test("the mean and standard error of a sample use the n - 1 deviation", () => {
  // 58, 56, 60: mean 58, squares 0 + 4 + 4 = 8, s² = 8 / 2 = 4, error 2 / sqrt(3).
  const { mean, standardError } = meanAndStandardError([58, 56, 60]);
  assert.equal(mean, 58);
  assert.ok(Math.abs(standardError - 2 / Math.sqrt(3)) < 1e-12);
  assert.deepEqual(meanAndStandardError([7]), { mean: 7, standardError: 0 }, "one seed: no spread");
});

test("particles in the riser: point by point over three runs, cut to the shortest", () => {
  const curve = meanCurve(runs, "particles_in_riser");
  assert.equal(curve.runs, 3);
  close(curve.time_s, [0, 0.01, 0.02], "time");
  // t = 0.02: 50, 44, 53 -> mean 49, squares 1 + 25 + 16 = 42, s² = 21, error sqrt(21 / 3) = sqrt(7).
  close(curve.mean, [60, 58, 49], "mean");
  close(curve.standard_error, [0, 2 / Math.sqrt(3), Math.sqrt(7)], "standard error");
});

test("the share of the initial bed divides each run by its own first value", () => {
  const curve = meanCurve(runs, "initial_particles_in_riser", { share: true });
  // Shares: [1, 0.75, 0.5], [1, 0.9, 0.5], [1, 1, 0.4].
  // t = 0.01: mean 2.65 / 3; squares (0.4 / 3)² + (0.05 / 3)² + (0.35 / 3)² = 0.285 / 9,
  //           s² = 0.285 / 18, error sqrt(0.285 / 54).
  // t = 0.02: mean 1.4 / 3; squares 2 (0.1 / 3)² + (0.2 / 3)² = 0.06 / 9, s² = 0.06 / 18,
  //           error sqrt(0.06 / 54) = 1 / 30.
  close(curve.mean, [1, 2.65 / 3, 1.4 / 3], "mean share");
  close(curve.standard_error, [0, Math.sqrt(0.285 / 54), 1 / 30], "standard error of the share");
  const both = fig8Curves(runs);
  assert.deepEqual(both.share, curve);
  assert.deepEqual(both.particles, meanCurve(runs, "particles_in_riser"));
});

test("a run without the column, or with no bed to divide by, is left out; a null is a gap", () => {
  const empty = answer([0, 0.01], [0, 0], [0, 0]);
  assert.equal(meanCurve([...runs, empty], "initial_particles_in_riser", { share: true }).runs, 3);
  assert.equal(meanCurve([{ columns: [{ name: "time_s", values: [0] }] }], "particles_in_riser").runs, 0);
  assert.deepEqual(meanCurve([], "particles_in_riser"),
                   { time_s: [], mean: [], standard_error: [], runs: 0 });
  const gap = meanCurve([answer([0, 1], [5, null], [5, 4]), answer([0, 1], [7, 3], [5, 4])],
                        "particles_in_riser");
  assert.deepEqual(gap.mean, [6, null]);
  assert.deepEqual(gap.standard_error, [1, null]);
});

test("band columns are the edges, then the mean", () => {
  const [time, lower, upper, mean] = bandColumns({ time_s: [0, 1, 2], mean: [10, null, 4],
                                                   standard_error: [1, null, 0.5] });
  assert.deepEqual(time, [0, 1, 2]);
  assert.deepEqual(lower, [9, null, 3.5]);
  assert.deepEqual(upper, [11, null, 4.5]);
  assert.deepEqual(mean, [10, null, 4]);
});

test("a mean and its error are written to the error's two leading digits", () => {
  assert.equal(meanErrorText(49.638888888888886, 0.6279252530809614), "49.64 ± 0.63");
  assert.equal(meanErrorText(0.5499999999999999, 0.03469443332443556), "0.550 ± 0.035");
  assert.equal(meanErrorText(0.00022738644004936863, 1.2611211571728886e-05), "(2.27 ± 0.13) × 10⁻⁴");
  assert.equal(meanErrorText(123456, 789), "(1.2346 ± 0.0079) × 10⁵");
  assert.equal(meanErrorText(60, 0), "60 ± 0");
  assert.equal(meanErrorText(NaN, 1), "–");
  assert.equal(statisticLabel("solids_outflow_rate", "kg/s"), "solids outflow rate (kg/s)");
  assert.equal(statisticLabel("particles_in_riser", "1"), "particles in riser");
});

test("the summary becomes member x statistic, a member without results left blank", () => {
  const table = summaryTable({
    members: [
      { name: "e = 0.5", runs_succeeded: 3, statistics: [
        { name: "particles_in_riser", unit: "1", mean: 49.64, standard_error: 0.63, seeds: 3 },
        { name: "solids_mass", unit: "kg", mean: 2.36e-5, standard_error: 3e-7, seeds: 3 }] },
      { name: "e = 0.9", runs_succeeded: 0, statistics: [] },
    ],
  });
  assert.deepEqual(table.columns.map((c) => c.label), ["particles in riser", "solids mass (kg)"]);
  assert.deepEqual(table.rows[0], { member: "e = 0.5", runsSucceeded: 3, cells: [
    { text: "49.64 ± 0.63", seeds: 3 }, { text: "(2.360 ± 0.030) × 10⁻⁵", seeds: 3 }] });
  assert.deepEqual(table.rows[1], { member: "e = 0.9", runsSucceeded: 0, cells: [null, null] });
  assert.deepEqual(summaryTable(null), { columns: [], rows: [] });
});

test("state, counts, progress, ETA and creation time as text", () => {
  assert.equal(countsText({ queued: 3, running: 2, paused: 0, succeeded: 1, failed: 0, cancelled: 0,
                            deleted: 0 }), "1 succeeded · 2 running · 3 queued");
  assert.equal(countsText({ succeeded: 0 }), "no runs");
  assert.equal(studyProgressText({ fraction: 0.34158, steps: 4099, total_steps: 12000 }),
               "34 % · 4099 of 12000 steps");
  assert.equal(durationText(7.19), "7 s");
  assert.equal(durationText(432), "7 min 12 s");
  assert.equal(durationText(12000), "3 h 20 min");
  assert.equal(durationText(null), "");
  assert.equal(etaText({ state: "running", terminal: false, progress: { eta_s: 75 } }), "1 min 15 s");
  assert.equal(etaText({ state: "running", terminal: false, progress: { eta_s: null } }), "");
  assert.equal(etaText({ state: "succeeded", terminal: true, progress: { eta_s: 5 } }), "");
  assert.equal(createdText("2026-12-18T18:10:51Z"), "2026-12-18 18:10:51 UTC");
});
