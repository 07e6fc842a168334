// Every study the daemon knows, refreshed while the page is open: state, progress, runs by
// state, the ETA while it runs, and Cancel or Delete.

import * as api from "./api.js";
import { createdText, etaText } from "./study_stats.js";
import { Poller, element, stateBadge, studyControls, studyProgress } from "./ui.js";

const refreshMs = 2000;

export class StudyList {
  constructor(root) {
    this.root = root;
    this.table = element("table", { class: "runs studies", "data-testid": "studies" });
    this.message = element("div", { class: "run-message", role: "status" });
    root.replaceChildren(element("div", { class: "list-header" }, element("h2", {}, "Studies")),
                         this.message, this.table);
    this.poller = new Poller(() => this.refresh(), refreshMs);
    this.poller.now();
  }

  async refresh() {
    try {
      this.show((await api.listStudies()).studies);
      this.message.textContent = "";
    } catch (error) {
      this.message.textContent = `The daemon does not answer (${error.message}); retrying.`;
    }
  }

  show(studies) {
    const head = element("tr", {}, ["study", "name", "state", "progress", "ETA", "runs", "created", ""]
      .map((h) => element("th", {}, h)));
    // Newest first, as the run list.
    const rows = studies.slice().reverse().map((study) => element("tr", { "data-study": study.id }, [
      element("td", {}, element("a", { href: `#/studies/${study.id}` }, study.id)),
      element("td", {}, study.name ?? ""),
      element("td", {}, stateBadge(study.state)),
      element("td", {}, studyProgress(study)),
      element("td", { class: "eta" }, etaText(study)),
      element("td", {}, String(study.run_count)),
      element("td", { class: "created" }, createdText(study.created)),
      element("td", {}, studyControls(study, () => this.poller.now())),
    ]));
    this.table.replaceChildren(element("thead", {}, head), element("tbody", {}, rows));
    if (studies.length === 0) {
      this.table.append(element("caption", {},
        "No studies yet: submit one with POST /api/v1/studies (docs/api.md, \"Studies\")."));
    }
  }

  close() {
    this.poller.stop();
  }
}
