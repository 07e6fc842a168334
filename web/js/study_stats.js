// What the study page computes and writes, without the DOM (tested with Node): the mean curves
// with one standard error over a member's runs, from their series answers, and the study's
// state, counts, progress and statistics as text.

import { formatNumber } from "./colour.js";

// The mean and standard error of a sample: s / sqrt(n) with the n - 1 sample standard
// deviation, as summary.json has them (sim/study/study_summary.cpp); one value has no spread,
// and its error is 0 there too.
export function meanAndStandardError(values) {
  const n = values.length;
  if (n === 0) return { mean: NaN, standardError: NaN };
  const mean = values.reduce((sum, v) => sum + v, 0) / n;
  if (n === 1) return { mean, standardError: 0 };
  const squares = values.reduce((sum, v) => sum + (v - mean) * (v - mean), 0);
  return { mean, standardError: Math.sqrt(squares / (n - 1) / n) };
}

// The values of one column of a series answer ({"columns": [{name, unit, values}]}), or null.
export function seriesColumn(answer, name) {
  return answer?.columns?.find((c) => c.name === name)?.values ?? null;
}

// A column's mean over runs, point by point, with its standard error: {time_s, mean,
// standard_error, runs}. The runs are cut to the shortest (as results.h5 does), the times are
// the first run's. With `share`, each run's values are divided by its own first value first
// (initial_particles_in_riser becomes the share of the initial bed still in the riser); a run
// without the column, or without a first value above 0 to divide by, is left out. A point where
// some run has no number (null in JSON) has no mean: the curve shows a gap there.
export function meanCurve(answers, column, { share = false } = {}) {
  const runs = [];
  for (const answer of answers) {
    const time = seriesColumn(answer, "time_s");
    let values = seriesColumn(answer, column);
    if (!time || !values) continue;
    if (share) {
      const first = values[0];
      if (!(first > 0)) continue;
      values = values.map((v) => (Number.isFinite(v) ? v / first : null));
    }
    runs.push({ time, values });
  }
  const curve = { time_s: [], mean: [], standard_error: [], runs: runs.length };
  if (runs.length === 0) return curve;
  const length = Math.min(...runs.map((r) => Math.min(r.time.length, r.values.length)));
  for (let k = 0; k < length; ++k) {
    const point = runs.map((r) => r.values[k]);
    const complete = point.every((v) => Number.isFinite(v));
    const { mean, standardError } = complete ? meanAndStandardError(point) : {};
    curve.time_s.push(runs[0].time[k]);
    curve.mean.push(complete ? mean : null);
    curve.standard_error.push(complete ? standardError : null);
  }
  return curve;
}

// The two curves of the paper's Fig. 8 for one member, from its succeeded runs' series.
export const fig8Columns = ["particles_in_riser", "initial_particles_in_riser"];
export function fig8Curves(answers) {
  return {
    particles: meanCurve(answers, "particles_in_riser"),
    share: meanCurve(answers, "initial_particles_in_riser", { share: true }),
  };
}

// A curve as uPlot columns: [time, mean - error, mean + error, mean] (the band's edges first,
// so that the mean line is drawn over the band).
export function bandColumns(curve) {
  const edge = (sign) => curve.mean.map((m, k) => (m === null ? null : m + sign * curve.standard_error[k]));
  return [curve.time_s, edge(-1), edge(1), curve.mean];
}

// --- text ---------------------------------------------------------------------------------------

// The states of a study's runs in the order a reader wants them: what has ended, what goes on.
const countOrder = ["succeeded", "failed", "cancelled", "running", "paused", "queued", "deleted"];

// "3 succeeded · 2 running · 1 queued": the counts by state that are not 0.
export function countsText(counts = {}) {
  const states = [...countOrder, ...Object.keys(counts).filter((s) => !countOrder.includes(s))];
  const parts = states.filter((s) => counts[s] > 0).map((s) => `${counts[s]} ${s}`);
  return parts.length ? parts.join(" · ") : "no runs";
}

// "34 % · 4099 of 12000 steps".
export function studyProgressText(progress = {}) {
  const fraction = Math.max(0, Math.min(1, progress.fraction ?? 0));
  return `${(100 * fraction).toFixed(0)} % · ${progress.steps ?? 0} of ${progress.total_steps ?? 0} steps`;
}

// A duration for an ETA: "42 s", "7 min 12 s", "3 h 20 min"; "" when there is none.
export function durationText(seconds) {
  if (seconds === null || seconds === undefined || !Number.isFinite(seconds) || seconds < 0) return "";
  const s = Math.round(seconds);
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${s % 60} s`;
  return `${Math.floor(s / 3600)} h ${Math.floor((s % 3600) / 60)} min`;
}

// The time left of a study while it runs ("7 min 12 s"), else "".
export function etaText(study) {
  if (study?.terminal || study?.state !== "running") return "";
  return durationText(study.progress?.eta_s);
}

// "2026-12-18T18:10:51Z" as "2026-12-18 18:10:51 UTC" (the daemon writes UTC).
export function createdText(iso) {
  const found = /^(\d{4}-\d\d-\d\d)T(\d\d:\d\d:\d\d)(?:\.\d+)?Z$/.exec(iso ?? "");
  return found ? `${found[1]} ${found[2]} UTC` : (iso ?? "");
}

// A unit as it is shown: the dimensionless "1" is not.
export const unitText = (unit) => (unit && unit !== "1" ? unit : "");

const superscripts = { "-": "⁻", 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷",
                       8: "⁸", 9: "⁹" };
const superscript = (n) => String(n).split("").map((c) => superscripts[c]).join("");

// A mean with its standard error, to the error's two leading digits: "49.64 ± 0.63"; a very
// large or small mean shares a power of ten with its error: "(2.27 ± 0.13) × 10⁻⁴". An error
// of 0 (a single seed, or seeds that agree) leaves the mean in its short form.
export function meanErrorText(mean, standardError) {
  if (!Number.isFinite(mean)) return "–";
  if (!(standardError > 0)) return `${formatNumber(mean)} ± 0`;
  const magnitude = Math.abs(mean);
  const power = magnitude >= 1e5 || (magnitude > 0 && magnitude < 1e-3)
    ? Math.floor(Math.log10(magnitude)) : 0;
  const scale = 10 ** power;
  const error = standardError / scale;
  const decimals = Math.max(0, 1 - Math.floor(Math.log10(error)));
  const text = `${(mean / scale).toFixed(decimals)} ± ${error.toFixed(decimals)}`;
  return power === 0 ? text : `(${text}) × 10${superscript(power)}`;
}

// A statistic's name for a column heading: "solids outflow rate (kg/s)".
export function statisticLabel(name, unit) {
  const shown = unitText(unit);
  return name.replaceAll("_", " ") + (shown ? ` (${shown})` : "");
}

// The summary (GET /studies/{id}/summary) as a table of member x statistic: the statistics in
// the order they first appear, and for each member a cell per statistic ({text, seeds}, or
// null where the member has none yet: no run has succeeded).
export function summaryTable(summary) {
  const columns = [];
  for (const member of summary?.members ?? []) {
    for (const s of member.statistics ?? []) {
      if (!columns.some((c) => c.name === s.name)) columns.push({ name: s.name, unit: s.unit });
    }
  }
  const rows = (summary?.members ?? []).map((member) => ({
    member: member.name,
    runsSucceeded: member.runs_succeeded ?? 0,
    cells: columns.map(({ name }) => {
      const s = (member.statistics ?? []).find((x) => x.name === name);
      return s ? { text: meanErrorText(s.mean, s.standard_error), seeds: s.seeds } : null;
    }),
  }));
  return { columns: columns.map((c) => ({ ...c, label: statisticLabel(c.name, c.unit) })), rows };
}
