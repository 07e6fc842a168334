// Colour scales of the viewer: a categorical palette for species and a perceptually uniform
// sequential map (viridis, from its published control points) for speeds and gas fields.

// Okabe-Ito colours: distinguishable with the common colour-vision deficiencies.
export const speciesPalette = ["#e69f00", "#56b4e9", "#009e73", "#f0e442", "#0072b2", "#d55e00",
                               "#cc79a7", "#ffffff"];

const viridisStops = [
  [68, 1, 84], [72, 40, 120], [62, 74, 137], [49, 104, 142], [38, 130, 142],
  [31, 158, 137], [53, 183, 121], [109, 205, 89], [180, 222, 44], [253, 231, 37],
];

// The viridis colour of t in [0, 1] as [r, g, b] (0..255); t outside is clamped for display.
export function viridis(t) {
  const x = Math.min(1, Math.max(0, t)) * (viridisStops.length - 1);
  const k = Math.min(viridisStops.length - 2, Math.floor(x));
  const f = x - k;
  const a = viridisStops[k], b = viridisStops[k + 1];
  return [0, 1, 2].map((c) => Math.round(a[c] + f * (b[c] - a[c])));
}

export const rgb = ([r, g, b]) => `rgb(${r},${g},${b})`;

// A table of `levels` CSS colours along viridis, for drawing particles in colour buckets.
export function viridisTable(levels) {
  return Array.from({ length: levels }, (_, k) => rgb(viridis(k / (levels - 1))));
}

// A horizontal colour bar from the left value to the right one, drawn into a canvas; reversed
// runs the map from its light end.
export function drawColourBar(canvas, reversed = false) {
  const context = canvas.getContext("2d");
  for (let x = 0; x < canvas.width; ++x) {
    const t = x / (canvas.width - 1);
    context.fillStyle = rgb(viridis(reversed ? 1 - t : t));
    context.fillRect(x, 0, 1, canvas.height);
  }
}

// A number in a short readable form for legends and read-outs.
export function formatNumber(value, digits = 3) {
  if (value === null || value === undefined || !Number.isFinite(value)) return "–";
  if (value === 0) return "0";
  const magnitude = Math.abs(value);
  if (magnitude >= 1e5 || magnitude < 1e-3) return value.toExponential(digits - 1);
  return Number(value.toPrecision(digits)).toString();
}
