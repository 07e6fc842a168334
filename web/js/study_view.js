// One study: its state, progress and runs by state; each member with its runs; the summary
// (member x statistic, mean ± one standard error over the seeds); and the paper's Fig. 8 as
// mean curves with a band of one standard error per member, computed here from the series of
// each run that has succeeded. Refreshed every 2 s until every run has ended.

import * as api from "./api.js";
import { BandPlot, plotColour } from "./plots.js";
import { bandColumns, etaText, fig8Columns, fig8Curves, summaryTable } from "./study_stats.js";
import { Poller, element, stateBadge, studyControls, studyProgress } from "./ui.js";
import { formatNumber } from "./colour.js";

const pollMs = 2000;

export class StudyView {
  constructor(root, id, navigate) {
    this.root = root;
    this.id = id;
    this.navigate = navigate;
    // The series answer of each succeeded run, fetched once (an ended run's series never
    // changes); null for a run deleted on its own.
    this.seriesOf = new Map();
    this.build();
    this.poller = new Poller(() => this.poll(), pollMs);
    this.poller.now();
  }

  build() {
    this.header = element("div", { class: "run-header" }, element("h2", {}, this.id));
    this.message = element("div", { class: "run-message", role: "status" });
    this.status = element("div", { class: "study-status" });
    this.members = element("table", { class: "runs study-members", "data-testid": "members" });
    this.summary = element("table", { class: "runs study-summary", "data-testid": "summary" });
    this.plots = element("section", { class: "plots study-plots", "data-testid": "study-plots" });
    this.plotNote = element("p", { class: "note" });
    this.root.replaceChildren(
      this.header, this.message, this.status,
      element("h3", {}, "Members and their runs"), this.members,
      element("h3", {}, "Summary"),
      element("p", { class: "note" },
              "Each statistic over its member's window: the mean over the seeds that have " +
              "succeeded so far ± one standard error (s / √n)."),
      element("div", { class: "table-box" }, this.summary),
      element("h3", {}, "Particles in the riser and the share of the initial bed (Fig. 8)"),
      this.plotNote, this.plots);
  }

  // One poll: the study, its summary, then the series of runs that have newly succeeded.
  // False once nothing more can change: every run had ended before these were fetched.
  async poll() {
    try {
      const study = await api.getStudy(this.id);
      this.showStudy(study);
      this.showSummary(await api.getStudySummary(this.id));
      const complete = await this.fetchSeries(study);
      this.showPlots(study);
      if (this.message.dataset.kind === "unreachable") this.setMessage("", "");
      return !(study.terminal && complete);
    } catch (error) {
      if (error instanceof api.ApiError && error.status === 404) {
        this.setMessage(this.study ? `${this.id} was deleted.` : `No study ${this.id}.`, "error");
        return false;
      }
      this.setMessage(error instanceof api.ApiError ? error.message
                                                    : "The daemon does not answer; retrying.",
                      "unreachable");
      return true;
    }
  }

  showStudy(study) {
    this.study = study;
    // The header is rebuilt only when what it shows changes, so that a focused button keeps focus.
    const headerKey = `${study.state} ${study.terminal} ${study.counts?.succeeded > 0}`;
    if (headerKey !== this.headerKey) {
      this.headerKey = headerKey;
      const badge = stateBadge(study.state);
      badge.setAttribute("data-testid", "study-state");
      const download = (href, text) => element("a", { href, class: "results", download: "" }, text);
      const downloads = study.counts?.succeeded > 0 ? [
        download(api.studyResultsUrl(study.id), "results.h5"),
        download(api.studySummaryCsvUrl(study.id), "summary.csv"),
      ] : [];
      this.header.replaceChildren(
        element("h2", {}, [study.id, " ", element("span", { class: "study-name" }, study.name), " ", badge]),
        studyControls(study, (deleted) => (deleted ? this.navigate("#/studies") : this.poller.now())),
        ...downloads);
    }
    const eta = etaText(study);
    this.status.replaceChildren(
      studyProgress(study),
      element("span", { class: "eta", "data-testid": "eta" }, eta ? `ETA ${eta}` : ""),
      element("span", { class: "muted" },
              `${study.run_count} runs, ${study.seeds} seed${study.seeds === 1 ? "" : "s"} each`));
    if (study.state === "failed") this.setMessage("Some runs failed; their reasons are below.", "error");
    else if (study.state === "cancelled") this.setMessage("The study was cancelled.", "info");
    else if (this.message.dataset.kind !== "unreachable") this.setMessage("", "");
    this.showMembers(study.members ?? []);
  }

  showMembers(members) {
    const key = JSON.stringify(members);
    if (key === this.membersKey) return;
    this.membersKey = key;
    const head = element("tr", {}, ["member", "window (s)", "runs"].map((h) => element("th", {}, h)));
    const rows = members.map((member) => element("tr", { "data-member": member.name }, [
      element("td", {}, member.name),
      element("td", { class: "number" },
              `${formatNumber(member.window_s[0])} to ${formatNumber(member.window_s[1])}`),
      element("td", {}, element("ul", { class: "study-runs" }, member.runs.map((run) =>
        element("li", { "data-run": run.run }, [
          `seed ${run.seed} `, element("a", { href: `#/runs/${run.run}` }, run.run), " ",
          stateBadge(run.state),
          run.reason ? element("div", { class: "reason" }, run.reason) : "",
        ])))),
    ]));
    this.members.replaceChildren(element("thead", {}, head), element("tbody", {}, rows));
  }

  showSummary(summary) {
    const key = JSON.stringify(summary);
    if (key === this.summaryKey) return;
    this.summaryKey = key;
    const table = summaryTable(summary);
    const head = element("tr", {}, [
      element("th", {}, "member"), element("th", {}, "runs succeeded"),
      ...table.columns.map((c) => element("th", { "data-statistic": c.name }, c.label))]);
    const rows = table.rows.map((row) => element("tr", { "data-member": row.member }, [
      element("td", {}, row.member),
      element("td", { class: "number" }, String(row.runsSucceeded)),
      ...row.cells.map((cell, k) => element("td", { class: "number statistic",
                                                    "data-statistic": table.columns[k].name }, cell ? [
        element("span", { class: "mean-error" }, cell.text),
        element("span", { class: "seeds" }, `${cell.seeds} seed${cell.seeds === 1 ? "" : "s"}`),
      ] : "–")),
    ]));
    this.summary.replaceChildren(element("thead", {}, head), element("tbody", {}, rows));
    if (table.columns.length === 0) {
      this.summary.append(element("caption", {}, "No run has succeeded yet."));
    }
  }

  // Fetches the series of succeeded runs not fetched yet; true when every one is in.
  async fetchSeries(study) {
    const wanted = (study.members ?? []).flatMap((m) => m.runs)
      .filter((r) => r.state === "succeeded" && !this.seriesOf.has(r.run));
    let complete = true;
    await Promise.all(wanted.map(async (r) => {
      try {
        this.seriesOf.set(r.run, await api.getSeriesColumns(r.run, fig8Columns));
        this.seriesChanged = true;
      } catch (error) {
        if (error instanceof api.ApiError && error.status === 404) this.seriesOf.set(r.run, null);
        else complete = false;
      }
    }));
    return complete;
  }

  showPlots(study) {
    const members = study.members ?? [];
    if (!this.particlePlot && members.length > 0) {
      const legend = members.map((m, k) => ({ label: m.name, colour: plotColour(k) }));
      const box = () => {
        const div = element("div", { class: "plot" });
        this.plots.append(div);
        return div;
      };
      this.particlePlot = new BandPlot(box(), {
        title: "Particles in the riser", yLabel: "particles", yWhole: true, members: legend });
      this.sharePlot = new BandPlot(box(), {
        title: "Share of the initial bed in the riser", yLabel: "share of the initial bed",
        yRange: [0, 1], members: legend });
      this.seriesChanged = true;
    }
    if (!this.particlePlot || !this.seriesChanged) return;
    this.seriesChanged = false;
    const curves = members.map((m) => fig8Curves(m.runs.map((r) => this.seriesOf.get(r.run))
      .filter((answer) => answer)));
    this.particlePlot.set(curves.map((c) => bandColumns(c.particles)));
    this.sharePlot.set(curves.map((c) => bandColumns(c.share)));
    const used = curves.map((c) => c.particles.runs);
    this.plots.dataset.runs = String(used.reduce((a, b) => a + b, 0));
    this.plotNote.textContent =
      "Mean over each member's succeeded runs (" +
      members.map((m, k) => `${m.name}: ${used[k]}`).join(", ") +
      "), in a band of one standard error either side; each member is cut to its shortest run, " +
      "and the share divides each run by its own initial bed.";
  }

  setMessage(text, kind) {
    this.message.textContent = text;
    this.message.dataset.kind = kind;
  }

  close() {
    this.poller.stop();
    this.particlePlot?.close();
    this.sharePlot?.close();
  }
}
