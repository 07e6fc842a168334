// Colour scales and number formats of the viewer: a categorical palette for species, a
// perceptually uniform sequential map (viridis, from its published control points) for particle
// speeds, a diverging map for vertical velocities, and a blue-grey ramp for the gas underlay, kept apart from both so that particles
// always stand out on it.

// Okabe-Ito colours: distinguishable with the common colour-vision deficiencies.
export const speciesPalette = ["#e69f00", "#56b4e9", "#009e73", "#f0e442", "#0072b2", "#d55e00",
                               "#cc79a7", "#ffffff"];

const viridisStops = [
  [68, 1, 84], [72, 40, 120], [62, 74, 137], [49, 104, 142], [38, 130, 142],
  [31, 158, 137], [53, 183, 121], [109, 205, 89], [180, 222, 44], [253, 231, 37],
];

function interpolate(stops, t) {
  const x = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0)) * (stops.length - 1);
  const k = Math.min(stops.length - 2, Math.floor(x));
  const f = x - k;
  const a = stops[k], b = stops[k + 1];
  return [0, 1, 2].map((c) => Math.round(a[c] + f * (b[c] - a[c])));
}

// The viridis colour of t in [0, 1] as [r, g, b] (0..255); t outside is clamped for display.
export const viridis = (t) => interpolate(viridisStops, t);

// Vertical velocity, down to up: a diverging blue-grey-red map (after ColorBrewer's RdBu, whose
// two hues stay apart with the common colour-vision deficiencies), grey at rest.
const divergingStops = [[33, 102, 172], [103, 169, 207], [209, 229, 240], [200, 200, 200],
                        [253, 219, 199], [239, 138, 98], [178, 24, 43]];
export const diverging = (t) => interpolate(divergingStops, t);

// The gas underlay: from the canvas background (t = 0) to a light steel blue (t = 1).
const underlayStops = [[16, 19, 26], [44, 62, 88], [92, 118, 150], [160, 180, 204]];
export const underlayShade = (t) => interpolate(underlayStops, t);

// Velocity arrows over the underlay.
export const arrowColour = "rgba(255, 255, 255, 0.7)";

export const rgb = ([r, g, b]) => `rgb(${r},${g},${b})`;

// The colour level of a particle speed on a scale of `levels` from 0 to speedMax; faster ones
// saturate at the top level (the legend says "or more"), anything not a speed takes level 0.
export function speedLevel(speed, speedMax, levels) {
  const level = Math.floor((speed / speedMax) * levels);
  return Number.isFinite(level) ? Math.min(levels - 1, Math.max(0, level)) : 0;
}

// The colour level of a vertical velocity on a scale of `levels` from -speedMax (level 0) to
// +speedMax (the top level); beyond either end saturates, anything not a velocity is at rest.
export function verticalVelocityLevel(velocity, speedMax, levels) {
  const v = Number.isFinite(velocity) ? velocity : 0;
  return speedLevel(0.5 * (v + speedMax), speedMax, levels);
}

// The underlay position of a cell value: porosity runs from empty gas (1, dark) to the porosity
// floor (light), so that the suspension shows; a gas speed from 0 (dark) to the scale's top.
export function underlayPosition(value, low, high, reversed) {
  const along = high > low ? (value - low) / (high - low) : 0.5;
  return reversed ? 1 - along : along;
}

// A horizontal colour bar of a map (t from 0 at the left to 1 at the right), drawn into a canvas.
export function drawColourBar(canvas, map) {
  const context = canvas.getContext("2d");
  for (let x = 0; x < canvas.width; ++x) {
    context.fillStyle = rgb(map(x / (canvas.width - 1)));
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

// The fewest decimals that write every multiple of a tick spacing exactly (0.00025 needs 5;
// uPlot's default would round 0.0005 s to 0.001 s).
export function decimalsFor(increment) {
  for (let decimals = 0; decimals < 10; ++decimals) {
    const scaled = increment * 10 ** decimals;
    if (Math.abs(scaled - Math.round(scaled)) < 1e-6 * scaled) return decimals;
  }
  return 10;
}

// How fast simulated time goes, in words: "2.1 ms simulated per wall-clock second".
export function simulationRateText(simSecondsPerWallSecond) {
  if (!(simSecondsPerWallSecond > 0)) return "";
  const [amount, unit] = simSecondsPerWallSecond >= 1 ? [simSecondsPerWallSecond, "s"]
                                                      : [1000 * simSecondsPerWallSecond, "ms"];
  return `${formatNumber(amount)} ${unit} simulated per wall-clock second`;
}
