// The live plots, drawn by uPlot: series over simulated time, and profiles (a vertical
// distribution or a histogram) over their bin centres, replaced with each new record.

import uPlot from "../vendor/uplot/uPlot.esm.js";
import { speciesPalette } from "./colour.js";

const lineColours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                     "#e377c2", "#17becf"];
export const plotColour = (k) => lineColours[k % lineColours.length];
export const speciesColour = (k) => speciesPalette[k % speciesPalette.length];

// Tick labels with as many digits as the tick spacing needs (uPlot's default rounds 0.0005 to
// 0.001 on a time axis in seconds).
function tickValues(_plot, ticks, _axisIndex, _space, increment) {
  const decimals = Math.max(0, -Math.floor(Math.log10(increment) + 1e-9));
  return ticks.map((t) => (t === null ? "" : Math.abs(t) >= 1e5 ? t.toExponential(1) : t.toFixed(Math.min(decimals, 8))));
}

function sizeOf(container, height) {
  return { width: Math.max(200, container.clientWidth), height };
}

// Keeps a uPlot as wide as its container.
function fitWidth(plot, container, height) {
  new ResizeObserver(() => plot.setSize(sizeOf(container, height))).observe(container);
}

// Lines over simulated time. lines: [{label, unit, colour, scale?}]; scales other than "y"
// are drawn on a second axis at the right.
export class TimePlot {
  constructor(container, { title, lines, yLabel, y2Label = null, height = 190 }) {
    this.lines = lines;
    this.data = [[], ...lines.map(() => [])];
    const axes = [{ label: "simulated time (s)", values: tickValues },
                  { label: yLabel, scale: "y", values: tickValues }];
    if (y2Label) {
      axes.push({ label: y2Label, scale: "y2", side: 1, grid: { show: false }, values: tickValues });
    }
    this.plot = new uPlot({
      title,
      ...sizeOf(container, height),
      // One record has no extent of its own; uPlot's default would span 0 to 100 s.
      scales: { x: { time: false, range: (_plot, low, high) => (low === high ? [low, low + 1e-3] : [low, high]) } },
      series: [{ label: "t (s)" },
               ...lines.map((line) => ({ label: line.label, stroke: line.colour, width: 1.5,
                                         scale: line.scale ?? "y" }))],
      axes,
      legend: { live: true },
    }, this.data, container);
    fitWidth(this.plot, container, height);
  }

  // Appends records: columns is the series endpoint's {name: {values}}; each line reads
  // the column of its `column` name (or sums those of `sum`).
  append(columns) {
    const times = columns.time_s?.values ?? [];
    if (times.length === 0) return;
    this.data[0].push(...times);
    this.lines.forEach((line, k) => {
      const names = line.sum ?? [line.column];
      for (let r = 0; r < times.length; ++r) {
        let value = 0;
        for (const name of names) value += columns[name]?.values[r] ?? NaN;
        this.data[k + 1].push(Number.isFinite(value) ? value : null);
      }
    });
    this.plot.setData(this.data);
  }

  points() {
    return this.data[0].length;
  }
}

// Profiles over a fixed axis, e.g. particles per height bin of each species.
export class ProfilePlot {
  constructor(container, { title, axis, xLabel, yLabel, lines, bars = false, height = 190 }) {
    this.lines = lines;
    this.data = [Array.from(axis), ...lines.map(() => axis.map(() => null))];
    const paths = bars ? uPlot.paths.bars({ size: [0.9, Infinity] }) : undefined;
    this.plot = new uPlot({
      title,
      ...sizeOf(container, height),
      scales: { x: { time: false } },
      series: [{ label: xLabel },
               ...lines.map((line) => ({ label: line.label, stroke: line.colour, width: 1.5,
                                         fill: bars ? line.colour + "88" : undefined,
                                         paths, points: { show: false } }))],
      axes: [{ label: xLabel, values: tickValues }, { label: yLabel, values: tickValues }],
    }, this.data, container);
    fitWidth(this.plot, container, height);
    this.updates = 0;
  }

  // rows: one array per line, as long as the axis.
  set(rows) {
    rows.forEach((row, k) => {
      if (row) this.data[k + 1] = Array.from(row);
    });
    this.plot.setData(this.data);
    ++this.updates;
  }
}
