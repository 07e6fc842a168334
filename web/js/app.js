// The viewer's entry point: a hash router over three views.
//   #/runs          every run, with progress and controls (the default)
//   #/submit        a new run from a preset
//   #/runs/{id}     one run, live

import { RunList } from "./run_list.js";
import { RunView } from "./run_view.js";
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
  document.querySelectorAll("nav a").forEach((a) => {
    a.classList.toggle("current", a.getAttribute("href") === hash);
  });
  if (runMatch) view = new RunView(main, decodeURIComponent(runMatch[1]));
  else if (hash === "#/submit") view = new SubmitView(main, navigate);
  else view = new RunList(main);
}

window.addEventListener("hashchange", route);
route();
