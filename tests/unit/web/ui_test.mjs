// The Poller of web/js/ui.js: one loop however often now() is called, so that a control click
// during a poll does not start a second loop (which would fetch every record twice).
import { test } from "node:test";
import assert from "node:assert/strict";
import { Poller } from "../../../web/js/ui.js";

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

test("now() during a run asks for exactly one more run, never two at once", async () => {
  let running = 0, most = 0, runs = 0;
  const poller = new Poller(async () => {
    ++runs;
    most = Math.max(most, ++running);
    await sleep(20);
    --running;
  }, 10000);
  poller.now();
  poller.now();
  poller.now();
  await sleep(80);
  poller.stop();
  assert.equal(most, 1, "one run at a time");
  assert.equal(runs, 2, "the first, and one more for the calls made during it");
});

test("a task that returns false, or stop(), ends the loop", async () => {
  let runs = 0;
  const finishing = new Poller(async () => ++runs < 3, 5);
  finishing.now();
  await sleep(80);
  assert.equal(runs, 3);
  let stoppedRuns = 0;
  const stopped = new Poller(async () => ++stoppedRuns, 5);
  stopped.now();
  stopped.stop();
  await sleep(40);
  assert.equal(stoppedRuns, 1);
});
