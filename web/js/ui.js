// Small DOM helpers shared by the views.

import * as api from "./api.js";
import { formatNumber } from "./colour.js";
import { countsText, studyProgressText } from "./study_stats.js";

// element("a", {href: "#"}, ["text", child]): attributes set as given; `false` and null
// attributes are left out, so boolean attributes read naturally.
export function element(tag, attributes = {}, children = []) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === false || value === null || value === undefined) continue;
    node.setAttribute(name, value === true ? "" : value);
  }
  node.append(...(Array.isArray(children) ? children : [children]));
  return node;
}

export function stateBadge(state) {
  return element("span", { class: `state state-${state}`, "data-testid": "state" }, state);
}

// The progress of a run as a bar with its fraction, simulated time and speed.
export function progressBar(run) {
  const p = run.progress ?? {};
  const fraction = Math.max(0, Math.min(1, p.fraction ?? 0));
  return element("div", { class: "progress", title: `${(100 * fraction).toFixed(1)} %` }, [
    element("div", { class: `progress-fill state-${run.state}`, style: `width:${100 * fraction}%` }),
    element("span", { class: "progress-text" },
            `${(100 * fraction).toFixed(0)} % · ${formatNumber(p.time_s ?? 0)} of ${formatNumber(p.end_s)} s`),
  ]);
}

// Pause, resume and cancel as the run's state allows them, and the results once written;
// with `deletable`, Delete for a run that has ended (after a confirmation: it removes the
// run's files). after() runs when a request has been answered, to refresh the view.
export function runControls(run, after, { deletable = false } = {}) {
  const controls = element("div", { class: "controls" });
  const act = (action, label, enabled) => {
    const button = element("button", { type: "button", "data-action": action, disabled: !enabled },
                           label);
    button.addEventListener("click", async () => {
      button.disabled = true;
      try {
        await api.controlRun(run.id, action);
      } catch (error) {
        alert(`${label} ${run.id}: ${error.message}`);
      }
      after();
    });
    return button;
  };
  const s = run.state;
  controls.append(
    act("pause", "Pause", s === "queued" || s === "running"),
    act("resume", "Resume", s === "paused"),
    act("cancel", "Cancel", s === "queued" || s === "running" || s === "paused"),
  );
  if (s === "succeeded" || s === "failed") {
    controls.append(element("a", { href: api.resultsUrl(run.id), class: "results", download: "" },
                            "results.h5"));
  }
  if (deletable && api.terminalStates.has(s)) {
    const remove = element("button", { type: "button", "data-action": "delete" }, "Delete");
    remove.addEventListener("click", async () => {
      if (!confirm(`Delete ${run.id} and all its files?`)) return;
      remove.disabled = true;
      try {
        await api.deleteRun(run.id);
      } catch (error) {
        alert(`Delete ${run.id}: ${error.message}`);
      }
      after();
    });
    controls.append(remove);
  }
  return controls;
}

// The progress of a study: a bar of the steps done over all its runs, and its runs by state.
export function studyProgress(study) {
  const fraction = Math.max(0, Math.min(1, study.progress?.fraction ?? 0));
  return element("div", { class: "study-progress" }, [
    element("div", { class: "progress", title: `${(100 * fraction).toFixed(1)} %` }, [
      element("div", { class: `progress-fill state-${study.state}`, style: `width:${100 * fraction}%` }),
      element("span", { class: "progress-text" }, studyProgressText(study.progress)),
    ]),
    element("div", { class: "counts", "data-testid": "counts" }, countsText(study.counts)),
  ]);
}

// Cancel while a study has runs that have not ended; Delete once all have (after a
// confirmation: it removes every run of the study and their files). after(deleted) runs when a
// request has been answered.
export function studyControls(study, after) {
  const controls = element("div", { class: "controls" });
  const cancel = element("button", { type: "button", "data-action": "cancel", disabled: study.terminal },
                         "Cancel");
  cancel.addEventListener("click", async () => {
    cancel.disabled = true;
    try {
      await api.cancelStudy(study.id);
    } catch (error) {
      alert(`Cancel ${study.id}: ${error.message}`);
    }
    after(false);
  });
  controls.append(cancel);
  if (study.terminal) {
    const remove = element("button", { type: "button", "data-action": "delete" }, "Delete");
    remove.addEventListener("click", async () => {
      if (!confirm(`Delete ${study.id} with its ${study.run_count} runs and all their files?`)) return;
      remove.disabled = true;
      let deleted = false;
      try {
        await api.deleteStudy(study.id);
        deleted = true;
      } catch (error) {
        alert(`Delete ${study.id}: ${error.message}`);
      }
      after(deleted);
    });
    controls.append(remove);
  }
  return controls;
}

// A task repeated every intervalMs, one run at a time: now() while a run is out asks for one
// more when it returns, instead of starting a second loop. The task returns false to stop.
export class Poller {
  constructor(task, intervalMs) {
    this.task = task;
    this.intervalMs = intervalMs;
  }

  now() {
    if (this.running) {
      this.again = true;
      return;
    }
    clearTimeout(this.timer);
    this.run();
  }

  async run() {
    if (this.stopped) return;
    this.running = true;
    let goOn = true;
    try {
      goOn = (await this.task()) !== false;
    } finally {
      this.running = false;
    }
    if (this.stopped || !goOn) return;
    if (this.again) {
      this.again = false;
      return this.run();
    }
    this.timer = setTimeout(() => this.run(), this.intervalMs);
  }

  stop() {
    this.stopped = true;
    clearTimeout(this.timer);
  }
}
