// Histograms binned to the range of their data: about `bins` bins of a round width (1, 2, 2.5 or
// 5 times a power of ten) from a multiple of that width at or below the smallest value to past
// the largest, so that the bars resolve the spread whatever its scale (the diagnostic series'
// histograms keep one axis for the whole run, and a reference riser's vertical velocities then
// fall into two of their bins).

export function roundBinWidth(span, bins) {
  const raw = span / Math.max(1, bins);
  if (!(raw > 0) || !Number.isFinite(raw)) return 0;
  const power = 10 ** Math.floor(Math.log10(raw));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * power >= raw * (1 - 1e-12)) return m * power;
  return 10 * power;
}

// values: numbers (a typed array); those not finite are left out. Returns the bin centres, the
// count in each bin and the bin width; a single value, or many equal ones, make one bin.
export function binToRange(values, bins = 30) {
  let low = Infinity, high = -Infinity, finite = 0;
  for (const v of values) {
    if (!Number.isFinite(v)) continue;
    ++finite;
    if (v < low) low = v;
    if (v > high) high = v;
  }
  if (finite === 0) return { centres: [], counts: [], width: 0 };
  let width = roundBinWidth(high - low, bins);
  if (width === 0) width = roundBinWidth(Math.max(Math.abs(low), 1e-3), 10);
  const start = Math.floor(low / width) * width;
  const n = Math.max(1, Math.floor((high - start) / width) + 1);
  const counts = new Array(n).fill(0);
  for (const v of values) {
    if (!Number.isFinite(v)) continue;
    counts[Math.min(n - 1, Math.max(0, Math.floor((v - start) / width)))] += 1;
  }
  const centres = counts.map((_, k) => start + (k + 0.5) * width);
  return { centres, counts, width };
}
