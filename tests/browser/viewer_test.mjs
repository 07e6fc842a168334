// The browser viewer end to end: a real riserd serving the assembled viewer, driven in Debian's
// Chromium by playwright-core (label browser). Each check asserts what a user would see.
//   node viewer_test.mjs RISERD VIEWER_ROOT NODE_MODULES ARTIFACT_DIR
// Screenshots are written to ARTIFACT_DIR (viewer_submit_error.png, viewer_live.png,
// viewer_final.png, viewer_speed_arrows.png, viewer_failed.png, viewer_steady.png,
// viewer_runs.png, study.png, studies.png).

import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import assert from "node:assert/strict";
import { launchChromium, startDaemon as start, stopDaemon } from "./browser_support.mjs";

const [riserdPath, viewerRoot, nodeModules, artifactDir] = process.argv.slice(2);
if (!artifactDir) {
  console.error("usage: node viewer_test.mjs RISERD VIEWER_ROOT NODE_MODULES ARTIFACT_DIR");
  process.exit(2);
}
mkdirSync(artifactDir, { recursive: true });
const dataDir = mkdtempSync(path.join(tmpdir(), "riser-viewer-test-"));

// --- the daemon -------------------------------------------------------------------------------

const startDaemon = (port) => start(riserdPath, { port, dataDir, viewerRoot });

let daemon = await startDaemon(0);
const base = () => `http://127.0.0.1:${daemon.port}`;

async function api(method, route, body) {
  const response = await fetch(base() + "/api/v1" + route, {
    method, headers: body ? { "Content-Type": "application/json" } : {},
    body: body ? JSON.stringify(body) : undefined,
  });
  const text = await response.text();
  return { status: response.status, body: text ? JSON.parse(text) : null };
}

// --- the browser ------------------------------------------------------------------------------

const browser = await launchChromium(nodeModules);
const page = await browser.newPage({ viewport: { width: 1500, height: 950 } });
const pageErrors = [];
page.on("pageerror", (error) => pageErrors.push(error.message));
page.on("console", (message) => {
  if (message.type() === "error") pageErrors.push(message.text());
});

const results = [];
async function check(name, body) {
  const started = Date.now();
  try {
    await body();
    results.push([name, true]);
    console.log(`ok   ${name} (${((Date.now() - started) / 1000).toFixed(1)} s)`);
  } catch (error) {
    results.push([name, false]);
    console.log(`FAIL ${name}: ${error.stack ?? error}`);
    await page.screenshot({ path: path.join(artifactDir, `failed_${name.replace(/\W+/g, "_")}.png`) });
  }
}

// Pixel statistics of the riser canvas: how many pixels have a particle's species colour, and
// how they spread over the height (fractions in the lower and upper halves).
async function canvasStatistics() {
  return page.evaluate(() => {
    const canvas = document.querySelector("canvas.riser");
    const { width, height } = canvas;
    const data = canvas.getContext("2d").getImageData(0, 0, width, height).data;
    // Species 0 is drawn in #e69f00; the underlay is a dimmed viridis, never that orange.
    let particle = 0, lower = 0;
    for (let y = 0; y < height; ++y) {
      for (let x = 0; x < width; ++x) {
        const k = 4 * (y * width + x);
        const r = data[k], g = data[k + 1], b = data[k + 2];
        if (r > 150 && g > 90 && g < 200 && b < 90 && r - b > 120) {
          ++particle;
          if (y >= height / 2) ++lower;
        }
      }
    }
    return { width, height, particle, lowerFraction: particle ? lower / particle : 0,
             frames: Number(canvas.dataset.frames ?? 0) };
  });
}

const fieldError = (pointer) =>
  page.locator(`.field[data-pointer="${pointer}"] .field-error`);
const input = (pointer) => page.locator(`[name="${pointer}"]`);

let liveRun = null;

await check("a bad parameter shows its error next to its field", async () => {
  await page.goto(`${base()}/#/submit`);
  await input("/time/end_s").waitFor();
  await input("/time/end_s").fill("-1");
  await page.getByRole("button", { name: "Submit run" }).click();
  await fieldError("/time/end_s").filter({ hasText: "out of range" }).waitFor({ timeout: 10000 });
  const detail = await fieldError("/time/end_s").textContent();
  assert.match(detail, /allowed: \(0, /, "the error states the allowed range");
  assert.equal(await page.locator(".field.invalid").count(), 1, "only that field is marked");
  assert.match(page.url(), /#\/submit$/, "nothing was submitted");
  assert.equal((await api("GET", "/runs")).body.runs.length, 0);
  await page.screenshot({ path: path.join(artifactDir, "viewer_submit_error.png") });
});

await check("switching a boundary's kind shows that kind's fields", async () => {
  await page.goto(`${base()}/#/submit`);
  await input("/boundaries/bottom/inflow_velocity_m_s").waitFor();
  await page.locator('select[name="/boundaries/bottom/kind"]').selectOption("wall");
  await input("/boundaries/bottom/tangential_velocity_m_s").waitFor();
  assert.equal(await input("/boundaries/bottom/inflow_velocity_m_s").count(), 0);
});

await check("a run that does not exist says so and stops trying", async () => {
  await page.goto(`${base()}/#/runs/run-999999`);
  await page.locator(".run-message").filter({ hasText: "No run run-999999." }).waitFor({ timeout: 10000 });
  await page.waitForFunction(() => document.querySelector("[data-testid=connection]").dataset.state === "closed",
                             null, { timeout: 10000 });
});

await check("the reference case submits and its particles are drawn live", async () => {
  await page.goto(`${base()}/#/submit`);
  await input("/time/end_s").waitFor();
  await page.locator('select[name="preset"]').selectOption("inelastic");
  // The form is the preset's once Submit is enabled again (it is disabled while one loads).
  await page.waitForFunction(() => !document.querySelector("[data-testid=submit-form] button[type=submit]").disabled);
  // Long enough (PISO: about 15 s here) to be running still through the daemon's restart below.
  await input("/time/end_s").fill("0.6");
  await page.getByRole("button", { name: "Submit run" }).click();
  await page.waitForURL(/#\/runs\/run-\d+$/, { timeout: 10000 });
  liveRun = page.url().match(/#\/runs\/(run-\d+)$/)[1];
  const submitted = (await api("GET", `/runs/${liveRun}`)).body;
  assert.equal(submitted.case.time.end_s, 0.6, "the override reached the daemon");
  assert.equal(submitted.case.collisions.particle_particle.restitution, 0.9, "the preset's e");
  await page.waitForFunction(() => Number(document.querySelector("canvas.riser")?.dataset.frames) >= 5,
                             null, { timeout: 60000 });
  const stats = await canvasStatistics();
  // The initial bed is 748 sand particles of 0.7 mm in the lowest 3 cm of 37.8 cm: drawn to
  // scale they cover at least a pixel each, overlapping where the bed is dense.
  assert.ok(stats.particle >= 300, `particle pixels: ${stats.particle}`);
  assert.ok(stats.lowerFraction > 0.6, `lower-half share of particles: ${stats.lowerFraction}`);
  const readout = await page.getByTestId("readout").textContent();
  assert.match(readout, /t = \d\.\d{4} s · step \d+ · \d+ particles/);
});

await check("the plots update while the run goes on", async () => {
  const points = () => page.getByTestId("plots").getAttribute("data-points").then(Number);
  await page.waitForFunction(() => Number(document.querySelector("[data-testid=plots]").dataset.points) > 0,
                             null, { timeout: 30000 });
  const first = await points();
  await page.waitForFunction((n) => Number(document.querySelector("[data-testid=plots]").dataset.points) > n,
                             first, { timeout: 30000 });
  assert.ok((await points()) > first);
  // Seven plots: counts, cluster measure, solids circulation, gas inflow and feed, vertical
  // distribution, two histograms.
  assert.equal(await page.locator(".plots .uplot").count(), 7);
  // The vertical distribution counts every particle of the frame's diagnostic record once: its
  // total is the particle count of the frame it came with, within the particles fed or lost
  // since that record (at most 1 ms earlier: 5.5 fed per ms at the preset's 5500 per s). The
  // profiles are redrawn every 250 ms, the read-out every frame, so the count is the one kept
  // with the profiles.
  await page.waitForFunction(() => document.querySelector(".plot[data-frame-particles][data-total]"),
                             null, { timeout: 30000 });
  const { total, particles } = await page.evaluate(() => ({
    total: Number(document.querySelector(".plot[data-frame-particles]").dataset.total),
    particles: Number(document.querySelector("[data-frame-particles]").dataset.frameParticles),
  }));
  assert.ok(Math.abs(total - particles) <= 0.02 * particles, `distribution ${total}, frame ${particles}`);
  // The two histograms are of the frame's particles, binned to the range of their values: every
  // particle once, and enough bins of a round width to show the spread (the diagnostic series'
  // fixed 0.5 m/s bins put nearly all of the reference riser's particles into two).
  await page.waitForFunction(() => document.querySelectorAll(".plot[data-bin-width]").length === 2,
                             null, { timeout: 30000 });
  const histograms = await page.evaluate(() => [...document.querySelectorAll(".plot[data-bin-width]")]
    .map((p) => ({ total: Number(p.dataset.total), bins: Number(p.dataset.bins),
                   width: Number(p.dataset.binWidth) })));
  for (const h of histograms) {
    assert.ok(h.total >= 700, `a histogram counts the frame's particles: ${h.total}`);
    assert.ok(h.bins >= 10 && h.bins <= 32, `bins: ${h.bins}`);
    assert.ok(h.width > 0 && h.width < 0.5, `bin width ${h.width}`);
  }
  const titles = await page.locator(".plots .u-title").allTextContents();
  assert.deepEqual(titles, ["Particles in the riser, fed and left", "Cluster measure",
                            "Solids circulation", "Gas inflow and feed",
                            "Vertical distribution of each species", "Vertical particle velocity",
                            "Particle kinetic energy"]);
  await page.screenshot({ path: path.join(artifactDir, "viewer_live.png") });
});

await check("the control panel steers the live run and the change is marked on the plots", async () => {
  await page.screenshot({ path: path.join(artifactDir, "viewer_before_steering.png") });
  const inflow = page.locator('[data-testid=steering] input[data-pointer="/boundaries/bottom/inflow_velocity_m_s"]');
  await inflow.waitFor({ timeout: 30000 });
  assert.equal(await inflow.inputValue(), "6.5");
  await inflow.fill("8");
  await page.getByTestId("steering").getByRole("button", { name: "Apply" }).click();
  await page.waitForFunction(() => document.querySelector("[data-testid=steer-status]").dataset.step,
                             null, { timeout: 30000 });
  const step = Number(await page.getByTestId("steer-status").getAttribute("data-step"));
  const run = (await api("GET", `/runs/${liveRun}`)).body;
  assert.equal(run.steering_etag, '"steer-1"');
  assert.equal(run.case.schedule.changes[0].step, step, "the change the panel sent, at its step");
  assert.deepEqual(run.case.schedule.changes[0].patch, { boundaries: { bottom: { inflow_velocity_m_s: 8 } } });
  // Every time plot marks the change, and the gas inflow in the series rises to 8 m/s x 7 cm.
  await page.waitForFunction(() => [...document.querySelectorAll(".plot[data-marks]")]
                                     .filter((p) => p.dataset.marks === "1").length === 4,
                             null, { timeout: 30000 });
  const series = async () => (await api("GET", `/runs/${liveRun}/series?columns=gas_inlet_flux`)).body.columns[1].values;
  const deadline = Date.now() + 30000;
  while (Math.abs((await series()).at(-1) - 0.56) > 1e-9 && Date.now() < deadline) await new Promise((r) => setTimeout(r, 200));
  assert.ok(Math.abs((await series()).at(-1) - 0.56) < 1e-9, "the inlet flux is 8 m/s x 0.07 m");
  await page.screenshot({ path: path.join(artifactDir, "viewer_after_steering.png") });
});

await check("the viewer reconnects after the daemon restarts", async () => {
  const framesBefore = (await canvasStatistics()).frames;
  const port = daemon.port;
  assert.equal(await stopDaemon(daemon), 0, "riserd exits 0 on SIGTERM");
  await page.waitForFunction(() => document.querySelector("[data-testid=connection]").dataset.state === "retrying",
                             null, { timeout: 15000 });
  daemon = await startDaemon(port);
  await page.waitForFunction(() => document.querySelector("[data-testid=connection]").dataset.state === "open",
                             null, { timeout: 30000 });
  await page.waitForFunction((n) => Number(document.querySelector("canvas.riser").dataset.frames) > n + 3,
                             framesBefore, { timeout: 60000 });
});

await check("the run ends and its final frame stays on the canvas", async () => {
  // Past the restart the run need not last: its end is steered to 20 ms from now.
  const now = (await api("GET", `/runs/${liveRun}`)).body;
  if (now.state === "running") {
    const end = Number((now.progress.time_s + 0.02).toFixed(4));
    const answer = await api("PATCH", `/runs/${liveRun}`, { time: { end_s: end } });
    assert.ok(answer.status === 200 || answer.status === 409, `PATCH of the end: ${answer.status}`);
  }
  await page.getByTestId("state").filter({ hasText: "succeeded" }).waitFor({ timeout: 240000 });
  await page.locator(".run-message").filter({ hasText: "final frame" }).waitFor({ timeout: 10000 });
  const run = (await api("GET", `/runs/${liveRun}`)).body;
  assert.equal(run.state, "succeeded");
  await page.waitForFunction((steps) => document.querySelector("[data-testid=readout]").textContent
                                          .includes(`step ${steps}`),
                             run.progress.total_steps, { timeout: 10000 });
  const stats = await canvasStatistics();
  assert.ok(stats.particle >= 300, `particle pixels: ${stats.particle}`);
  assert.equal(await page.locator("a.results").count(), 1, "a link to results.h5");
  // Across the restart, every record of the series reached the plots once.
  const series = (await api("GET", `/runs/${liveRun}/series?columns=particles_in_riser`)).body;
  await page.waitForFunction((n) => Number(document.querySelector("[data-testid=plots]").dataset.points) === n,
                             series.columns[0].values.length, { timeout: 10000 });
  await page.screenshot({ path: path.join(artifactDir, "viewer_final.png") });
});

await check("colour by speed, velocity arrows and zoom redraw the canvas", async () => {
  const before = await canvasStatistics();
  await page.locator('select[name="colour"]').selectOption("speed");
  await page.locator('select[name="underlay"]').selectOption("arrows");
  await page.locator('select[name="zoom"]').selectOption("4");
  const after = await canvasStatistics();
  // Four times as tall (within the one line the read-out above it may gain or lose).
  const ratio = after.height / before.height;
  assert.ok(ratio > 3.7 && ratio < 4.3, `zoomed ${after.height} px from ${before.height} px`);
  // Coloured by speed (viridis), no particle keeps the species orange.
  assert.ok(after.particle < 0.01 * before.particle, `orange pixels left: ${after.particle}`);
  assert.match(await page.getByTestId("legend").textContent(), /particle speed: 0 .*5 m\/s/);
  assert.match(await page.getByTestId("legend").textContent(), /arrows: gas velocity, longest \d/);
  await page.screenshot({ path: path.join(artifactDir, "viewer_speed_arrows.png") });
  // Coloured by vertical velocity: again no species orange, and the legend's scale runs from
  // down to up.
  await page.locator('select[name="colour"]').selectOption("vertical_velocity");
  await page.locator('select[name="zoom"]').selectOption("1");
  const vertical = await canvasStatistics();
  assert.ok(vertical.particle < 0.01 * before.particle, `orange pixels left: ${vertical.particle}`);
  assert.match(await page.getByTestId("legend").textContent(), /vertical velocity: -5 .*5 m\/s, down to up/);
  await page.screenshot({ path: path.join(artifactDir, "viewer_vertical_velocity.png") });
  await page.locator('select[name="colour"]').selectOption("species");
  // Filling the width, the riser (7 cm x 37.8 cm) is drawn at its share of the window's width
  // (45% of 1500 px) and 5.4 times as tall: a 0.7 mm particle is some 6 pixels across.
  await page.locator('select[name="zoom"]').selectOption("width");
  const wide = await page.evaluate(() => {
    const canvas = document.querySelector("canvas.riser");
    return { width: canvas.clientWidth, height: canvas.clientHeight };
  });
  assert.ok(Math.abs(wide.width - 675) <= 2, `the riser is ${wide.width} px wide`);
  assert.ok(Math.abs(wide.height / wide.width - 0.378 / 0.07) < 0.02, `${wide.height} px tall`);
  await page.locator('.canvas-box').evaluate((box) => { box.scrollTop = box.scrollHeight; });
  await page.locator(".canvas-box").screenshot({ path: path.join(artifactDir, "viewer_fill_width.png") });
  await page.locator('select[name="zoom"]').selectOption("1");
});

await check("a failed run shows why", async () => {
  const failing = await api("POST", "/runs", {
    preset: "inelastic",
    overrides: { time: { end_s: 0.002 }, gas: { solver: { algorithm: "simple", max_simple_iterations: 2 } } },
  });
  assert.equal(failing.status, 201);
  await page.goto(`${base()}/#/runs/${failing.body.id}`);
  // The solver's reason, as the daemon gives it.
  await page.locator(".run-message").filter({ hasText: /The run failed: gas solver: SIMPLE did not converge/ })
    .waitFor({ timeout: 60000 });
  assert.match(await page.getByTestId("state").textContent(), /failed/);
  await page.screenshot({ path: path.join(artifactDir, "viewer_failed.png") });
});

// A closed loop of 588 particles (0.4 kg per metre of depth) for 0.2 s, its time means from
// 0.05 s: about 2 s of work. Too short to be stationary, which the panel must say.
await check("an ended closed loop shows its steady state, profiles and wall layers", async () => {
  const loop = await api("POST", "/runs", {
    preset: "closed_loop",
    overrides: {
      time: { end_s: 0.2 },
      output: { snapshot_interval_s: 0.1 },
      diagnostics: { time_mean_from_s: 0.05, time_mean_block_s: 0.01 },
      initial_particles: { random_beds: [{ mass_kg_per_m: 0.4, velocity_disturbance_m_s: 0.05,
        region: { x_min_m: 0, x_max_m: 0.07, y_min_m: 0, y_max_m: 0.05 } }] },
    },
  });
  assert.equal(loop.status, 201);
  assert.ok(loop.body.links.results_summary.endsWith("/results.json"));
  await page.goto(`${base()}/#/runs/${loop.body.id}`);
  const status = page.getByTestId("steady-status");
  await status.waitFor({ timeout: 60000 });
  const text = await status.textContent();
  assert.match(text, /^Not stationary: the start-up transient does not end within the run/);
  assert.match(text, /Time means over 0\.05 to 0\.2 s \(15 blocks, from diagnostics\.time_mean_from_s\)/);
  const summary = (await api("GET", `/runs/${loop.body.id}/results.json`)).body;
  const rows = summary.datasets["/profiles/axial/height_m"].values.length;
  // Every cell row of the axial profile, and the five heights of the lateral ones.
  assert.equal(Number(await page.getByTestId("profile-pressure").getAttribute("data-points")), rows);
  const heights = await page.getByTestId("profile-flux").locator(".u-legend .u-series:not(.band-edge)")
    .allTextContents();
  assert.equal(heights.filter((label) => /m \(wall layers \d+(\.\d+)? and \d+(\.\d+)? mm\)/.test(label)).length,
               5, heights.join(" | "));
  assert.deepEqual(await page.locator("[data-testid=steady] .u-title").allTextContents(), [
    "Axial profile: time-mean pressure", "Axial profile: solids fraction",
    "Lateral profiles: net vertical solids flux", "Lateral profiles: vertical solids velocity"]);
  // Not stationary: no steady means are reported, so there is no table of them.
  assert.equal(await page.getByTestId("steady-means").count(), 0);
  await page.screenshot({ path: path.join(artifactDir, "viewer_steady.png"), fullPage: true });
});

await check("the run list shows states, progress and controls", async () => {
  const queued = await api("POST", "/runs", { preset: "inelastic", overrides: { time: { end_s: 1 } } });
  await page.goto(`${base()}/#/runs`);
  const row = page.locator(`tr[data-run="${queued.body.id}"]`);
  await row.waitFor({ timeout: 10000 });
  await row.locator('button[data-action="pause"]:not([disabled])').click();
  await row.getByTestId("state").filter({ hasText: "paused" }).waitFor({ timeout: 15000 });
  await row.locator('button[data-action="cancel"]:not([disabled])').click();
  await row.getByTestId("state").filter({ hasText: "cancelled" }).waitFor({ timeout: 15000 });
  assert.equal((await api("GET", `/runs/${queued.body.id}`)).body.state, "cancelled");
  const done = page.locator(`tr[data-run="${liveRun}"]`);
  assert.match(await done.getByTestId("state").textContent(), /succeeded/);
  assert.match(await done.locator(".progress-text").textContent(), /^100 %/);
  assert.equal(await page.locator("tr[data-run] .state.state-failed").count(), 1);
  await page.screenshot({ path: path.join(artifactDir, "viewer_runs.png") });
  // Delete asks first; accepted, the run and its files are gone.
  page.once("dialog", (dialog) => dialog.accept());
  await row.locator('button[data-action="delete"]').click();
  await row.waitFor({ state: "detached", timeout: 15000 });
  assert.equal((await api("GET", `/runs/${queued.body.id}`)).status, 404);
});

// A fast study: 60 particles draining out of the bottom for 0.1 s, two restitutions x three
// seeds (about a second of work each).
const drainStudy = (name, endS) => ({
  name,
  base: {
    preset: "resting_bed",
    overrides: {
      boundaries: { bottom: { kind: "outlet" } },
      initial_particles: { random_beds: [{ count: 60, region: { x_min_m: 0, x_max_m: 0.07,
                                                                 y_min_m: 0.02, y_max_m: 0.07 } }] },
      time: { end_s: endS },
      diagnostics: { interval_s: 0.01 },
    },
  },
  axes: [{ pointer: "/collisions/particle_particle/restitution", values: [0.5, 0.9] }],
  seeds: 3,
});

await check("a study shows its members, runs, summary and mean curves", async () => {
  const submitted = await api("POST", "/studies", drainStudy("drain", 0.1));
  assert.equal(submitted.status, 201);
  const study = submitted.body;
  await page.goto(`${base()}/#/studies`);
  const row = page.locator(`tr[data-study="${study.id}"]`);
  await row.waitFor({ timeout: 10000 });
  assert.match(await row.textContent(), /drain/);
  await row.locator(`a[href="#/studies/${study.id}"]`).click();
  await page.waitForURL(new RegExp(`#/studies/${study.id}$`), { timeout: 10000 });
  await page.getByTestId("study-state").filter({ hasText: "succeeded" }).waitFor({ timeout: 120000 });
  assert.match(await page.getByTestId("counts").textContent(), /^6 succeeded$/);
  // Every member, with a mean ± error in every statistic the daemon's summary has for it.
  const summary = (await api("GET", `/studies/${study.id}/summary`)).body;
  // The table follows the study's state within one poll.
  await page.waitForFunction((n) => document.querySelectorAll("[data-testid=summary] tbody tr").length === n,
                             summary.members.length, { timeout: 10000 });
  for (const member of summary.members) {
    const cells = page.locator(`[data-testid=summary] tr[data-member="${member.name}"] .mean-error`);
    await page.waitForFunction(([name, n]) => document.querySelectorAll(
      `[data-testid=summary] tr[data-member="${name}"] .mean-error`).length === n,
      [member.name, member.statistics.length], { timeout: 10000 });
    for (const text of await cells.allTextContents()) assert.match(text, /^\(?-?\d[\d.]* ± \d[\d.]*/);
    const particles = member.statistics.find((s) => s.name === "particles_in_riser");
    const shown = await page.locator(`[data-testid=summary] tr[data-member="${member.name}"] ` +
                                     'td[data-statistic="particles_in_riser"] .mean-error').textContent();
    assert.ok(Math.abs(parseFloat(shown) - particles.mean) <= 0.01 * particles.mean,
              `${member.name}: shown ${shown}, mean ${particles.mean}`);
  }
  // Each member's runs, with their states; the two Fig. 8 plots from all six runs' series,
  // every record of which (0 to 0.1 s every 0.01 s) is a point.
  assert.equal(await page.locator("[data-testid=members] li[data-run] .state-succeeded").count(), 6);
  await page.waitForFunction(() => document.querySelector("[data-testid=study-plots]").dataset.runs === "6",
                             null, { timeout: 10000 });
  assert.equal(await page.locator("[data-testid=study-plots] .uplot canvas").count(), 2);
  const firstRun = study.members[0].runs[0].run;
  const records = (await api("GET", `/runs/${firstRun}/series?columns=particles_in_riser`))
    .body.columns[0].values.length;
  assert.deepEqual(await page.locator("[data-testid=study-plots] .plot").evaluateAll(
    (plots) => plots.map((p) => Number(p.dataset.points))), [records, records]);
  assert.deepEqual(await page.locator("[data-testid=study-plots] .u-title").allTextContents(),
                   ["Particles in the riser", "Share of the initial bed in the riser"]);
  assert.equal(await page.locator(`a[href="/api/v1/studies/${study.id}/results.h5"]`).count(), 1);
  assert.equal(await page.locator(`a[href="/api/v1/studies/${study.id}/summary?format=csv"]`).count(), 1);
  await page.screenshot({ path: path.join(artifactDir, "study.png"), fullPage: true });
  // A member's run opens the run page, which leads back to the study.
  await page.locator(`[data-testid=members] li[data-run="${firstRun}"] a`).click();
  await page.waitForURL(new RegExp(`#/runs/${firstRun}$`), { timeout: 10000 });
  // The URL changes before the run page replaces the study's (whose runs also show a state).
  await page.getByTestId("run-study").filter({ hasText: study.id }).waitFor({ timeout: 10000 });
  await page.getByTestId("state").filter({ hasText: "succeeded" }).waitFor({ timeout: 10000 });
});

await check("the study list cancels a study, then deletes it", async () => {
  // Long enough (some 30 s of work per run) to be going on still when Cancel is clicked.
  const submitted = await api("POST", "/studies", drainStudy("long", 20));
  assert.equal(submitted.status, 201);
  const id = submitted.body.id;
  await page.goto(`${base()}/#/studies`);
  const row = page.locator(`tr[data-study="${id}"]`);
  await row.waitFor({ timeout: 10000 });
  assert.equal(await row.locator('button[data-action="delete"]').count(), 0, "no Delete before the end");
  await row.locator('button[data-action="cancel"]:not([disabled])').click();
  await row.getByTestId("state").filter({ hasText: "cancelled" }).waitFor({ timeout: 30000 });
  assert.match(await row.getByTestId("counts").textContent(), /6 cancelled/);
  await page.screenshot({ path: path.join(artifactDir, "studies.png") });
  page.once("dialog", (dialog) => dialog.accept());
  await row.locator('button[data-action="delete"]').click();
  await row.waitFor({ state: "detached", timeout: 15000 });
  assert.equal((await api("GET", `/studies/${id}`)).status, 404);
});

await check("the page raised no script errors", async () => {
  // Failed requests the page handles itself (the 422, the daemon being down) are logged by
  // Chromium as resource errors; script errors are what must not happen.
  const scriptErrors = pageErrors.filter((e) => !/Failed to load resource|WebSocket connection/.test(e));
  assert.deepEqual(scriptErrors, []);
});

await browser.close();
await stopDaemon(daemon);
rmSync(dataDir, { recursive: true, force: true });
const failed = results.filter(([, ok]) => !ok).length;
console.log(`${results.length - failed} of ${results.length} checks passed; screenshots in ${artifactDir}`);
process.exit(failed === 0 ? 0 : 1);
