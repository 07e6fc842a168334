// Every run the daemon knows, refreshed while the page is open: state, progress and controls.

import * as api from "./api.js";
import { Poller, element, progressBar, runControls, stateBadge } from "./ui.js";

const refreshMs = 2000;

export class RunList {
  constructor(root) {
    this.root = root;
    this.table = element("table", { class: "runs", "data-testid": "runs" });
    this.message = element("div", { class: "run-message", role: "status" });
    root.replaceChildren(
      element("div", { class: "list-header" }, [
        element("h2", {}, "Runs"), element("a", { href: "#/submit", class: "button" }, "New run")]),
      this.message, this.table);
    this.poller = new Poller(() => this.refresh(), refreshMs);
    this.poller.now();
  }

  async refresh() {
    try {
      this.show(await api.allRuns());
      this.message.textContent = "";
    } catch (error) {
      this.message.textContent = `The daemon does not answer (${error.message}); retrying.`;
    }
  }

  show(runs) {
    const head = element("tr", {}, ["run", "case", "state", "progress", "steps/s", ""].map(
      (h) => element("th", {}, h)));
    const rows = runs.slice().reverse().map((run) => {
      const p = run.progress ?? {};
      const speed = run.state === "running" && p.steps_per_s ? `${p.steps_per_s.toFixed(0)}` : "";
      return element("tr", { "data-run": run.id }, [
        element("td", {}, element("a", { href: `#/runs/${run.id}` }, run.id)),
        element("td", {}, [run.name ?? "", run.study ? " · " : "",
                           run.study ? element("a", { href: `#/studies/${run.study}` }, run.study) : ""]),
        element("td", {}, [stateBadge(run.state),
                           run.reason ? element("div", { class: "reason" }, run.reason) : ""]),
        element("td", {}, progressBar(run)),
        element("td", {}, speed),
        element("td", {}, runControls(run, () => this.poller.now(), { deletable: true })),
      ]);
    });
    this.table.replaceChildren(element("thead", {}, head), element("tbody", {}, rows));
    if (runs.length === 0) {
      this.table.append(element("caption", {}, "No runs yet: start one with New run."));
    }
  }

  close() {
    this.poller.stop();
  }
}
