// The README's viewer picture: riserd runs the reference case (the preset inelastic) and Debian's
// Chromium takes a screenshot of its live page once the run has reached SIM_TIME seconds.
//   node scripts/readme_viewer_picture.mjs RISERD VIEWER_ROOT NODE_MODULES OUT.png [SIM_TIME]
// e.g. node scripts/readme_viewer_picture.mjs build/release/server/riserd build/release/viewer \
//          build/release/web/npm/node_modules docs/images/viewer.png 0.8

import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { launchChromium, startDaemon, stopDaemon } from "../tests/browser/browser_support.mjs";

const [riserdPath, viewerRoot, nodeModules, out, simTime = "0.8"] = process.argv.slice(2);
if (!out) {
  console.error("usage: node scripts/readme_viewer_picture.mjs RISERD VIEWER_ROOT NODE_MODULES OUT.png [SIM_TIME]");
  process.exit(2);
}
const dataDir = mkdtempSync(path.join(tmpdir(), "riser-readme-"));
const daemon = await startDaemon(riserdPath, { dataDir, viewerRoot, workers: 1 });
const base = `http://127.0.0.1:${daemon.port}`;
try {
  const submitted = await fetch(`${base}/api/v1/runs`, {
    method: "POST", headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ preset: "inelastic" }),
  });
  const { id } = await submitted.json();
  const browser = await launchChromium(nodeModules);
  const page = await browser.newPage({ viewport: { width: 1500, height: 950 } });
  await page.goto(`${base}/#/runs/${id}`);
  // Bounded: the reference case reaches 0.8 s in well under two minutes here.
  const deadline = Date.now() + 600_000;
  for (;;) {
    const run = await (await fetch(`${base}/api/v1/runs/${id}`)).json();
    if (run.progress.time_s >= Number(simTime) || run.state !== "running" && run.state !== "queued") break;
    if (Date.now() > deadline) throw new Error(`the run did not reach ${simTime} s in 10 minutes`);
    await new Promise((resolve) => setTimeout(resolve, 250));
  }
  await page.waitForTimeout(1500);  // a frame and the plots' next update
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
  await browser.close();
} finally {
  await stopDaemon(daemon);
  rmSync(dataDir, { recursive: true, force: true });
}
