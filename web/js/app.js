// The viewer's entry point: a hash router over five views.
//   #/runs          every run, with progress and controls (the default)
//   #/submit        a new run from a preset
//   #/runs/{id}     one run, live
//   #/studies       every study, with progress and controls
//   #/studies/{id}  one study: its members, runs, summary and mean curves

import { RunList } from "./run_list.js";
import { RunView } from "./run_view.js";
import { StudyList } from "./study_list.js";
import { StudyView } from "./study_view.js";
import { SubmitView } from "./submit_view.js";

const main = document.querySelector("main");
let view = null;

function navigate(hash) {
  if (location.hash === hash) route();
  else location.hash = hash;
}

function route() {
  view?.close();
  const hash = location.hash || "#/runs";
  const runMatch = hash.match(/^#\/runs\/([^/]+)$/);
  const studyMatch = hash.match(/^#\/studies\/([^/]+)$/);
  // A link is current on its own view and on the views below it (#/studies on one study).
  document.querySelectorAll("nav a").forEach((a) => {
    const href = a.getAttribute("href");
    a.classList.toggle("current", hash === href || hash.startsWith(href + "/"));
  });
  if (runMatch) view = new RunView(main, decodeURIComponent(runMatch[1]));
  else if (studyMatch) view = new StudyView(main, decodeURIComponent(studyMatch[1]), navigate);
  else if (hash === "#/studies") view = new StudyList(main);
  else if (hash === "#/submit") view = new SubmitView(main, navigate);
  else view = new RunList(main);
}

window.addEventListener("hashchange", route);
route();
