// What the browser test and the viewer benchmark share: a riserd serving the assembled viewer,
// and Debian's Chromium driven by playwright-core (flags: no sandbox as root, no background
// networking, which this machine's closed network would refuse).

import { spawn } from "node:child_process";
import path from "node:path";
import { pathToFileURL } from "node:url";

// Starts riserd on 127.0.0.1:port (0: any free port); resolves to {process, port} once it listens.
export function startDaemon(riserdPath, { port = 0, dataDir, viewerRoot, workers = 2 }) {
  const daemon = spawn(riserdPath, ["--listen", `127.0.0.1:${port}`, "--data", dataDir,
                                    "--workers", String(workers), "--web", viewerRoot],
                       { stdio: ["ignore", "pipe", "inherit"] });
  // However the script ends, the daemon ends with it.
  process.on("exit", () => daemon.kill("SIGKILL"));
  return new Promise((resolve, reject) => {
    let output = "";
    daemon.stdout.on("data", (chunk) => {
      output += chunk;
      const found = output.match(/listening on http:\/\/127\.0\.0\.1:(\d+)/);
      if (found) resolve({ process: daemon, port: Number(found[1]) });
    });
    daemon.on("exit", (code) => reject(new Error(`riserd exited (${code}): ${output}`)));
  });
}

// SIGTERM, as an operator stops it; resolves to the exit code.
export function stopDaemon(daemon) {
  return new Promise((resolve) => {
    daemon.process.removeAllListeners("exit");
    daemon.process.on("exit", (code) => resolve(code));
    daemon.process.kill("SIGTERM");
  });
}

export async function launchChromium(nodeModules) {
  const { chromium } = await import(
    pathToFileURL(path.join(nodeModules, "playwright-core", "index.mjs")).href);
  return chromium.launch({
    executablePath: "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
}
