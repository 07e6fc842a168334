// The live plots, drawn by uPlot: series over simulated time, profiles (a vertical distribution)
// over their bin centres replaced with each new record, and histograms binned to their data.

import uPlot from "../vendor/uplot/uPlot.esm.js";
import { decimalsFor, speciesPalette } from "./colour.js";
import { binToRange } from "./histogram.js";

const lineColours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                     "#e377c2", "#17becf"];
export const plotColour = (k) => lineColours[k % lineColours.length];
export const speciesColour = (k) => speciesPalette[k % speciesPalette.length];

function tickValues(_plot, ticks, _axisIndex, _space, increment) {
  const decimals = decimalsFor(increment);
  return ticks.map((t) => (t === null ? "" : Math.abs(t) >= 1e5 ? t.toExponential(1) : t.toFixed(decimals)));
}

// Tick spacings for counts: whole numbers only (no 2.5 clusters).
const wholeIncrements = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000,
                         1e5, 2e5, 5e5, 1e6];

function sizeOf(container, height) {
  return { width: Math.max(200, container.clientWidth), height };
}

// A uPlot in a container, kept as wide as the container until close().
class FittedPlot {
  constructor(options, data, container, height) {
    this.plot = new uPlot({ ...options, ...sizeOf(container, height) }, data, container);
    this.resizer = new ResizeObserver(() => this.plot.setSize(sizeOf(container, height)));
    this.resizer.observe(container);
  }

  close() {
    this.resizer.disconnect();
    this.plot.destroy();
  }
}

function drawMarks(u, times) {
  const ctx = u.ctx;
  ctx.save();
  ctx.strokeStyle = "#444";
  ctx.setLineDash([4, 3]);
  ctx.lineWidth = 1;
  for (const t of times) {
    const x = Math.round(u.valToPos(t, "x", true));
    if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
    ctx.beginPath();
    ctx.moveTo(x, u.bbox.top);
    ctx.lineTo(x, u.bbox.top + u.bbox.height);
    ctx.stroke();
  }
  ctx.restore();
}

// Lines over simulated time. lines: [{label, colour, column | sum, scale?}]; a line on scale
// "y2" is drawn against a second axis at the right. yRange fixes the left axis (e.g. [0, 1] for
// a fraction, so that noise does not look like a trend); y2Whole keeps the right axis' ticks
// whole numbers.
export class TimePlot extends FittedPlot {
  constructor(container, { title, lines, yLabel, yRange = null, y2Label = null, yWhole = false,
                           y2Whole = false, height = 190 }) {
    const data = [[], ...lines.map(() => [])];
    // Time labels carry up to five decimals; wider spacing keeps them apart.
    const axes = [{ label: "simulated time (s)", values: tickValues, space: 70 },
                  { label: yLabel, scale: "y", values: tickValues,
                    ...(yWhole ? { incrs: wholeIncrements } : {}) }];
    if (y2Label) {
      axes.push({ label: y2Label, scale: "y2", side: 1, grid: { show: false }, values: tickValues,
                  ...(y2Whole ? { incrs: wholeIncrements } : {}) });
    }
    const scales = { x: { time: false } };
    if (yRange) scales.y = { range: () => yRange };
    if (y2Whole) scales.y2 = { range: (_plot, low, high) => [0, Math.max(1, Math.ceil(high))] };
    const marks = [];
    super({
      title, scales, axes,
      // The times the run was steered at, as dashed vertical lines.
      hooks: { draw: [(u) => drawMarks(u, marks)] },
      series: [{ label: "t (s)" },
               ...lines.map((line) => ({ label: line.label, stroke: line.colour, width: 1.5,
                                         scale: line.scale ?? "y" }))],
    }, data, container, height);
    this.lines = lines;
    this.data = data;
    this.marks = marks;
    this.container = container;
  }

  // The simulated times of the changes steered into the run.
  setMarks(times) {
    if (times.length === this.marks.length && times.every((t, k) => t === this.marks[k])) return;
    this.marks.splice(0, this.marks.length, ...times);
    this.container.dataset.marks = String(times.length);
    this.plot.redraw(false);
  }

  // Appends the records of a series answer ({name: {values}}, with time_s) that are later than
  // those it has: two answers that overlap add each record once.
  append(columns) {
    const times = columns.time_s?.values ?? [];
    const last = this.data[0].length ? this.data[0][this.data[0].length - 1] : -Infinity;
    let added = 0;
    for (let r = 0; r < times.length; ++r) {
      if (!(times[r] > last)) continue;
      this.data[0].push(times[r]);
      this.lines.forEach((line, k) => {
        let value = 0;
        for (const name of line.sum ?? [line.column]) value += columns[name]?.values[r] ?? NaN;
        this.data[k + 1].push(Number.isFinite(value) ? value : null);
      });
      ++added;
    }
    if (added === 0) return;
    this.plot.setData(this.data);
    // One record has no extent: uPlot would span 0 to 100 s.
    if (this.data[0].length === 1) this.plot.setScale("x", { min: this.data[0][0], max: this.data[0][0] + 1e-3 });
  }

  points() {
    return this.data[0].length;
  }
}

// Profiles over a fixed axis, e.g. particles per height bin of each species.
export class ProfilePlot extends FittedPlot {
  constructor(container, { title, axis, xLabel, yLabel, lines, bars = false, height = 190 }) {
    const data = [Array.from(axis), ...lines.map(() => axis.map(() => null))];
    const paths = bars ? uPlot.paths.bars({ size: [0.9, Infinity] }) : undefined;
    super({
      title,
      scales: { x: { time: false } },
      series: [{ label: xLabel },
               ...lines.map((line) => ({ label: line.label, stroke: line.colour, width: 1.5,
                                         fill: bars ? line.colour + "88" : undefined,
                                         paths, points: { show: false } }))],
      axes: [{ label: xLabel, values: tickValues }, { label: yLabel, values: tickValues }],
    }, data, container, height);
    this.container = container;
    this.lines = lines;
    this.data = data;
  }

  // rows: one array per line, as long as the axis. The container's data-total is the sum of the
  // first line (for a vertical distribution: the particles it counts).
  set(rows) {
    rows.forEach((row, k) => {
      if (row) this.data[k + 1] = Array.from(row);
    });
    this.plot.setData(this.data);
    this.container.dataset.total = String(this.data[1].reduce((sum, v) => sum + (v ?? 0), 0));
  }
}

// A histogram of one value per particle, binned to the range of the values it is given
// (histogram.js). The container's data-total is the number of values, data-bin-width the width
// of a bin.
export class HistogramPlot extends FittedPlot {
  constructor(container, { title, xLabel, colour, bins = 30, height = 190 }) {
    const data = [[], []];
    super({
      title,
      scales: { x: { time: false } },
      series: [{ label: xLabel },
               { label: "particles", stroke: colour, width: 1.5, fill: colour + "88",
                 paths: uPlot.paths.bars({ size: [0.9, Infinity] }), points: { show: false } }],
      axes: [{ label: xLabel, values: tickValues }, { label: "particles", values: tickValues,
                                                       incrs: wholeIncrements }],
    }, data, container, height);
    this.container = container;
    this.bins = bins;
  }

  set(values) {
    const { centres, counts, width } = binToRange(values, this.bins);
    this.plot.setData([centres, counts]);
    if (width > 0) this.plot.setScale("x", { min: centres[0] - width, max: centres.at(-1) + width });
    this.container.dataset.total = String(counts.reduce((sum, c) => sum + c, 0));
    this.container.dataset.binWidth = String(width);
    this.container.dataset.bins = String(counts.length);
  }
}

// Mean curves, each in a band (`spread`, by default one standard error) either side: a study's
// members over their seeds against simulated time, or a run's steady profiles against height or
// x (xLabel). members: [{label, colour}] with six-digit hex colours; set() takes one table per
// member, [x, lower, upper, mean] (study_stats.js bandColumns), on x axes that may differ (each
// member is cut to its shortest run).
export class BandPlot extends FittedPlot {
  constructor(container, { title, members, yLabel, xLabel = "simulated time (s)",
                           spread = "one standard error", yRange = null, yWhole = false,
                           height = 260 }) {
    const series = [{ label: xLabel }];
    const bands = [];
    members.forEach((member, k) => {
      // The edges are faint lines whose legend rows the stylesheet hides (class band-edge):
      // the legend names each member once, by its mean.
      const edge = { stroke: member.colour + "66", width: 0.5, points: { show: false },
                     class: "band-edge" };
      series.push({ ...edge, label: `${member.label} − ${spread}` },
                  { ...edge, label: `${member.label} + ${spread}` },
                  { label: member.label, stroke: member.colour, width: 2, points: { show: false } });
      const lower = 1 + 3 * k;
      bands.push({ series: [lower + 1, lower], fill: member.colour + "33" });
    });
    const scales = { x: { time: false } };
    if (yRange) scales.y = { range: () => yRange };
    super({
      title, scales, series, bands,
      axes: [{ label: xLabel, values: tickValues, space: 70 },
             { label: yLabel, values: tickValues, ...(yWhole ? { incrs: wholeIncrements } : {}) }],
    }, [[], ...series.slice(1).map(() => [])], container, height);
    this.container = container;
  }

  set(tables) {
    const data = uPlot.join(tables);
    this.plot.setData(data);
    const times = data[0];
    // One record has no extent: uPlot would span 0 to 100 s.
    if (times.length === 1) this.plot.setScale("x", { min: times[0], max: times[0] + 1e-3 });
    this.container.dataset.points = String(times.length);
  }
}
