// How long the viewer takes to draw one frame of the riser, in Debian's Chromium (headless,
// software rendering: no GPU here). Synthetic frames of N particles in the reference riser
// (0.07 m x 0.378 m, sand 0.7 mm and alumina 1.2 mm, 22 x 44 gas cells), drawn by the viewer's
// own RiserCanvas in each colour and underlay mode; the draw is flushed (a pixel read) so that
// the rasterisation is timed too. Prints the median and the 90th percentile of 60 draws; then
// the same on the live run page of a 20 000-particle run (below).
//   node bench/bench_viewer.mjs RISERD VIEWER_ROOT NODE_MODULES [PARTICLES...]
// e.g. node bench/bench_viewer.mjs build/release/server/riserd build/release/viewer \
//          build/release/web/npm/node_modules 2000 20000 100000

import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { launchChromium, startDaemon, stopDaemon } from "../tests/browser/browser_support.mjs";

const [riserdPath, viewerRoot, nodeModules, ...counts] = process.argv.slice(2);
if (!nodeModules) {
  console.error("usage: node bench/bench_viewer.mjs RISERD VIEWER_ROOT NODE_MODULES [PARTICLES...]");
  process.exit(2);
}
const particleCounts = counts.length ? counts.map(Number) : [2000, 20000, 100000];
const dataDir = mkdtempSync(path.join(tmpdir(), "riser-viewer-bench-"));
const daemon = await startDaemon(riserdPath, { dataDir, viewerRoot, workers: 1 });
const browser = await launchChromium(nodeModules);
const page = await browser.newPage({ viewport: { width: 1500, height: 950 } });
await page.goto(`http://127.0.0.1:${daemon.port}/`);

// [colour, underlay, canvas height in CSS px]: the whole riser in a 950 px window, and zoomed 4x.
const modes = [["species", "porosity", 880], ["speed", "porosity", 880], ["species", "arrows", 880],
               ["species", "none", 880], ["species", "porosity", 3520]];
console.log("particles  colour   underlay  median ms  p90 ms  (canvas CSS px; 60 draws)");
for (const n of particleCounts) {
  for (const [colour, underlay, height] of modes) {
    const result = await page.evaluate(async ({ n, colour, underlay, height }) => {
      const { RiserCanvas } = await import("/js/riser_canvas.js");
      const hello = { domain: { width_m: 0.07, height_m: 0.378 },
                      species: [{ diameter_m: 0.0007 }, { diameter_m: 0.0012 }] };
      const canvas = document.createElement("canvas");
      document.body.append(canvas);
      const riser = new RiserCanvas(canvas, hello);
      riser.resize(100000, height);  // as tall as asked; the width follows the domain
      riser.setOptions({ colour, underlay, speedMax: 5 });
      // A seeded generator, so every run draws the same particles.
      let state = 12345;
      const random = () => ((state = (1103515245 * state + 12345) % 2147483648) / 2147483648);
      const nx = 22, ny = 44;
      const frame = { particles: n, nx, ny, position: new Float32Array(2 * n),
                      species: new Uint8Array(n), speed: new Float32Array(n),
                      porosity: new Float32Array(nx * ny), gas_velocity: new Float32Array(2 * nx * ny) };
      for (let p = 0; p < n; ++p) {
        frame.position[2 * p] = 0.07 * random();
        frame.position[2 * p + 1] = 0.378 * random() ** 2;  // denser low down, as in a riser
        frame.species[p] = p % 2;
        frame.speed[p] = 6 * random();
      }
      for (let k = 0; k < nx * ny; ++k) {
        frame.porosity[k] = 0.4 + 0.6 * random();
        frame.gas_velocity[2 * k] = random() - 0.5;
        frame.gas_velocity[2 * k + 1] = 6.5 + random();
      }
      const flush = () => canvas.getContext("2d").getImageData(0, 0, 1, 1);
      for (let k = 0; k < 5; ++k) { riser.draw(frame); flush(); }
      const times = [];
      for (let k = 0; k < 60; ++k) {
        const start = performance.now();
        riser.draw(frame);
        flush();
        times.push(performance.now() - start);
      }
      canvas.remove();
      times.sort((a, b) => a - b);
      return { median: times[30], p90: times[54], size: `${canvas.style.width} x ${canvas.style.height}` };
    }, { n, colour, underlay, height });
    console.log(`${String(n).padStart(9)}  ${colour.padEnd(7)}  ${underlay.padEnd(8)}  ` +
                `${result.median.toFixed(2).padStart(9)}  ${result.p90.toFixed(2).padStart(6)}  (${result.size})`);
  }
}
// Live: the viewer's own run page on a real stream of 20 000 particles (no gas, no collisions,
// so that the simulation makes frames faster than the 20 Hz the page subscribes at). Over 10 s:
// frames drawn per second, display refreshes (requestAnimationFrame) per second, and the longest
// gap between two refreshes, which is what a stall would show as.
const liveCase = {
  preset: "inelastic",
  overrides: {
    gas: "none", feed: "none", coupling: { mode: "none" }, collisions: { enabled: false },
    boundaries: { bottom: { kind: "wall", inflow_velocity_m_s: null, particles: null },
                  top: { kind: "wall", particles: null } },
    initial_particles: { random_beds: [{ count: 20000, number_fractions: { sand: 1 },
      region: { x_min_m: 0, x_max_m: 0.07, y_min_m: 0.05, y_max_m: 0.378 },
      velocity_m_s: [0, 0], velocity_disturbance_m_s: 0.5 }] },
    time: { end_s: 2 }, output: { snapshot_interval_s: 2, checkpoint_interval_s: 2 },
  },
};
const submitted = await fetch(`http://127.0.0.1:${daemon.port}/api/v1/runs`, {
  method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(liveCase) });
const run = await submitted.json();
if (submitted.status !== 201) throw new Error(`live case refused: ${JSON.stringify(run)}`);
await page.goto(`http://127.0.0.1:${daemon.port}/#/runs/${run.id}`);
await page.waitForFunction(() => Number(document.querySelector("canvas.riser")?.dataset.frames) >= 5);
const live = await page.evaluate(() => new Promise((resolve) => {
  const canvas = document.querySelector("canvas.riser");
  const framesAtStart = Number(canvas.dataset.frames);
  const start = performance.now();
  let refreshes = 0, last = start, longestGap = 0;
  const tick = (now) => {
    longestGap = Math.max(longestGap, now - last);
    last = now;
    ++refreshes;
    if (now - start < 10000) return requestAnimationFrame(tick);
    const seconds = (now - start) / 1000;
    resolve({ framesPerSecond: (Number(canvas.dataset.frames) - framesAtStart) / seconds,
              refreshesPerSecond: refreshes / seconds, longestGap,
              particles: document.querySelector("[data-testid=readout]").textContent });
  };
  requestAnimationFrame(tick);
}));
console.log(`live, 20 000 particles at 20 Hz: ${live.framesPerSecond.toFixed(1)} frames drawn/s, ` +
            `${live.refreshesPerSecond.toFixed(1)} display refreshes/s, longest gap ` +
            `${live.longestGap.toFixed(1)} ms (${live.particles})`);
await fetch(`http://127.0.0.1:${daemon.port}/api/v1/runs/${run.id}/cancel`, { method: "POST" });

await browser.close();
await stopDaemon(daemon);
rmSync(dataDir, { recursive: true, force: true });
