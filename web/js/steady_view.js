// The steady state of a run that has ended, from its results.json (GET /api/v1/runs/{id}/
// results.json, written beside results.h5; docs/output.md): whether the run became stationary
// and where its start-up transient ended, each series' steady mean with its error bar, the mean
// residence time, and the profiles CFB experimenters measure (axial pressure and solids
// fraction, lateral net solids flux and velocity with the wall layers) with the residence time
// distribution. Error bars are two standard errors, from block averages.

import { formatNumber } from "./colour.js";
import { BandPlot, ProfilePlot, plotColour } from "./plots.js";
import { element } from "./ui.js";

const errorBar = "two standard errors";

// [x, mean - 2 se, mean + 2 se, mean] for a BandPlot, from a dataset and its standard error.
function bandTable(datasets, axisPath, path) {
  const axis = datasets[axisPath]?.values;
  const mean = datasets[path]?.values;
  const error = datasets[`${path}_standard_error`]?.values;
  if (!axis || !mean || !error) return null;
  const lower = mean.map((m, k) => (m === null || error[k] === null ? null : m - 2 * error[k]));
  const upper = mean.map((m, k) => (m === null || error[k] === null ? null : m + 2 * error[k]));
  return [axis, lower, upper, mean];
}

const withError = (mean, error, unit) =>
  `${formatNumber(mean)} ± ${error === null || error === undefined ? "–" : formatNumber(2 * error, 2)}` +
  `${unit && unit !== "1" ? ` ${unit}` : ""}`;

function statusLine(groups) {
  const steady = groups["/steady"];
  const timeMean = groups["/time_mean"];
  const parts = [];
  if (steady?.stationary === "yes") {
    parts.push(`Stationary from t = ${formatNumber(steady.transient_end_s)} s, the end of the ` +
               `start-up transient (${steady.truncation_rule}).`);
  } else if (steady) {
    parts.push(`Not stationary: ${steady.reason}.`);
  }
  if (timeMean?.written === "yes") {
    parts.push(`Time means over ${formatNumber(timeMean.from_s)} to ${formatNumber(timeMean.to_s)} s ` +
               `(${timeMean.blocks} blocks, from ${timeMean.start}).`);
  } else if (timeMean?.written === "no") {
    parts.push(`No time means: ${timeMean.reason}.`);
  }
  parts.push(`Error bars: ${errorBar} (${steady?.standard_error_rule ?? "block averaging"}).`);
  return element("p", { class: "steady-status", "data-testid": "steady-status" }, parts.join(" "));
}

function meansTable(groups) {
  const rows = [];
  for (const [path, group] of Object.entries(groups)) {
    if (!path.startsWith("/steady/") || group.mean === undefined) continue;
    rows.push(element("tr", {}, [
      element("td", {}, path.slice("/steady/".length).replaceAll("_", " ")),
      element("td", {}, withError(group.mean, group.standard_error, group.unit)),
      element("td", {}, formatNumber(group.effective_samples, 2)),
    ]));
  }
  const residence = groups["/residence"];
  if (residence?.mean !== undefined) {
    rows.push(element("tr", {}, [
      element("td", {}, "residence time"),
      element("td", {}, withError(residence.mean, residence.standard_error, "s")),
      element("td", {}, formatNumber(residence.effective_samples, 2)),
    ]));
  }
  if (rows.length === 0) return null;
  return element("table", { class: "steady-means", "data-testid": "steady-means" }, [
    element("thead", {}, [element("tr", {}, [element("th", {}, "series"),
                                              element("th", {}, `steady mean ± ${errorBar}`),
                                              element("th", {}, "independent samples")])]),
    element("tbody", {}, rows),
  ]);
}

// The lateral profiles' heights, labelled with their wall layers for the flux plot.
function lateralMembers(groups) {
  const members = [];
  for (let k = 0; groups[`/profiles/lateral_${k}`]; ++k) {
    const g = groups[`/profiles/lateral_${k}`];
    const layers = `wall layers ${formatNumber(1000 * g.wall_layer_left_m, 2)} and ` +
                   `${formatNumber(1000 * g.wall_layer_right_m, 2)} mm`;
    const height = `${formatNumber(g.height_m, 2)} m`;
    members.push({ k, height, label: `${height} (${layers})`, colour: plotColour(k) });
  }
  return members;
}

export class SteadyView {
  // container: the section it fills; keep(plot) registers each plot so that it is closed with
  // the run view.
  constructor(container, summary, keep) {
    const { groups, datasets } = summary;
    container.replaceChildren(element("h3", {}, "Steady state"), statusLine(groups));
    const table = meansTable(groups);
    if (table) container.append(table);
    const box = (testId) => {
      const div = element("div", { class: "plot", "data-testid": testId });
      container.append(div);
      return div;
    };
    const band = (testId, options, tables) => {
      const present = tables.filter(([, table]) => table);
      if (present.length === 0) return;
      const plot = keep(new BandPlot(box(testId), {
        ...options, spread: errorBar, height: 240,
        members: present.map(([member]) => member),
      }));
      plot.set(present.map(([, table]) => table));
    };
    band("profile-pressure", { title: "Axial profile: time-mean pressure", xLabel: "height (m)",
                                yLabel: "pressure (Pa)" },
         [[{ label: "pressure", colour: plotColour(0) },
           bandTable(datasets, "/profiles/axial/height_m", "/profiles/axial/pressure")]]);
    band("profile-solids-fraction",
         { title: "Axial profile: solids fraction", xLabel: "height (m)", yLabel: "solids fraction" },
         [[{ label: "1 − eps (eq 23)", colour: plotColour(1) },
           bandTable(datasets, "/profiles/axial/height_m", "/profiles/axial/solids_fraction")],
          [{ label: "area fraction of the particles", colour: plotColour(2) },
           bandTable(datasets, "/profiles/axial/height_m", "/profiles/axial/solids_area_fraction")],
          [{ label: "−(dp/dz) / (rho_p g)", colour: plotColour(3) },
           bandTable(datasets, "/profiles/axial/gradient_height_m",
                     "/profiles/axial/apparent_solids_fraction")]]);
    const heights = lateralMembers(groups);
    band("profile-flux", { title: "Lateral profiles: net vertical solids flux",
                           xLabel: "x (m)", yLabel: "flux (kg/(m^2 s))" },
         heights.map((m) => [m, bandTable(datasets, `/profiles/lateral_${m.k}/x_m`,
                                          `/profiles/lateral_${m.k}/vertical_flux`)]));
    band("profile-velocity", { title: "Lateral profiles: vertical solids velocity",
                               xLabel: "x (m)", yLabel: "velocity (m/s)" },
         heights.map((m) => [{ ...m, label: m.height },
                             bandTable(datasets, `/profiles/lateral_${m.k}/x_m`,
                                       `/profiles/lateral_${m.k}/vertical_velocity`)]));
    const axis = datasets["/residence/distribution_axis"]?.values;
    const density = datasets["/residence/distribution"]?.values;
    if (axis?.length && density?.length === axis.length) {
      const plot = keep(new ProfilePlot(box("residence-distribution"), {
        title: "Residence time distribution E(t), the response to a pulse of tracer",
        axis, xLabel: "residence time (s)", yLabel: "E(t) (1/s)", bars: true,
        lines: [{ label: "E(t)", colour: plotColour(4) }],
      }));
      plot.set([density]);
    }
  }
}
