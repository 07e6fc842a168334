// The live riser: the tall domain drawn to scale with its particles at their true diameters,
// over a gas-field underlay. The frame is rasterised straight into one pixel buffer (cells by a
// column and row lookup, particles by a disc stamp per species) and put on the canvas at once:
// a path of 20 000 arcs or squares costs Canvas 2D ten times more (bench/bench_viewer.mjs).

import { arrowColour, diverging, speciesPalette, speedLevel, underlayPosition, underlayShade,
         verticalVelocityLevel, viridis } from "./colour.js";

const speedLevels = 64;
const background = underlayShade(0);

// A colour as the canvas's pixel word (RGBA bytes in memory order, little-endian).
const pixelWord = ([r, g, b]) => ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0;
const hexColour = (hex) => [1, 3, 5].map((k) => parseInt(hex.slice(k, k + 2), 16));
const speciesWords = speciesPalette.map((hex) => pixelWord(hexColour(hex)));
const speedWords = Array.from({ length: speedLevels }, (_, k) => pixelWord(viridis(k / (speedLevels - 1))));
const verticalWords = Array.from({ length: speedLevels },
                                 (_, k) => pixelWord(diverging(k / (speedLevels - 1))));

// The pixel offsets of a disc of radius r pixels: every pixel whose centre lies inside, and at
// least the one pixel under the centre.
function discStamp(r) {
  const offsets = [];
  const reach = Math.ceil(r);
  for (let dy = -reach; dy <= reach; ++dy) {
    for (let dx = -reach; dx <= reach; ++dx) {
      if (dx * dx + dy * dy <= r * r) offsets.push([dx, dy]);
    }
  }
  return offsets.length ? offsets : [[0, 0]];
}

export class RiserCanvas {
  // hello: the stream's hello (domain, grid, species).
  constructor(canvas, hello) {
    this.canvas = canvas;
    this.context = canvas.getContext("2d", { alpha: false });
    this.width_m = hello.domain.width_m;
    this.height_m = hello.domain.height_m;
    this.diameters = hello.species.map((s) => s.diameter_m);
    // porosityFloor: the case's coupling.porosity_floor, the densest the underlay shows.
    this.options = { colour: "species", underlay: "porosity", speedMax: 5, porosityFloor: 0.35 };
    this.gasSpeedTop = 0;  // the fastest gas seen so far: one scale for the whole run
    this.frame = null;
  }

  // The underlays a frame can show: its gas fields decide.
  static underlaysOf(frame) {
    const available = ["none"];
    if (frame.porosity) available.push("porosity");
    if (frame.gas_velocity) available.push("gas_speed", "arrows");
    return available;
  }

  setOptions(options) {
    Object.assign(this.options, options);
    if (this.frame) this.draw(this.frame);
  }

  // Fits the canvas inside widthPx x heightPx CSS pixels, keeping the domain's aspect ratio.
  resize(widthPx, heightPx) {
    const ratio = window.devicePixelRatio || 1;
    const aspect = this.width_m / this.height_m;
    if (heightPx * aspect > widthPx) heightPx = Math.max(1, Math.round(widthPx / aspect));
    const cssWidth = Math.max(1, Math.round(heightPx * aspect));
    this.canvas.style.width = `${cssWidth}px`;
    this.canvas.style.height = `${heightPx}px`;
    this.canvas.width = Math.round(cssWidth * ratio);
    this.canvas.height = Math.round(heightPx * ratio);
    this.image = new ImageData(this.canvas.width, this.canvas.height);
    this.pixels = new Uint32Array(this.image.data.buffer);
    this.scale = this.canvas.height / this.height_m;  // device pixels per metre
    // The stamps are offsets in the buffer, for the row length of this size.
    this.discs = this.diameters.map((d) => discStamp(0.5 * d * this.scale));
    this.stamps = this.discs.map((disc) =>
      Int32Array.from(disc, ([dx, dy]) => dy * this.canvas.width + dx));
    this.reach = this.diameters.map((d) => Math.ceil(0.5 * d * this.scale));
    this.cellLookup = null;
    if (this.frame) this.draw(this.frame);
  }

  draw(frame) {
    this.frame = frame;
    this.pixels.fill(pixelWord(background));
    this.fillUnderlay(frame);
    if (frame.position) this.stampParticles(frame);
    this.context.putImageData(this.image, 0, 0);
    if (this.options.underlay === "arrows" && frame.nx && frame.gas_velocity) this.drawArrows(frame);
  }

  fillUnderlay(frame) {
    const { underlay } = this.options;
    this.underlayRange = null;
    if ((underlay !== "porosity" && underlay !== "gas_speed") || !frame.nx || !frame.ny) return;
    const values = underlay === "porosity" ? frame.porosity : gasSpeeds(frame);
    if (!values) return;
    const { nx, ny } = frame;
    // Fixed scales, so that frames compare: porosity from the case's floor to empty; gas speed
    // from 0 to the fastest seen in the run so far.
    let low = 0, high = 1;
    if (underlay === "porosity") {
      low = this.options.porosityFloor;
    } else {
      for (const v of values) this.gasSpeedTop = Math.max(this.gasSpeedTop, v);
      high = this.gasSpeedTop;
    }
    this.underlayRange = [low, high];
    const reversed = underlay === "porosity";
    const cellWords = new Uint32Array(nx * ny);
    for (let k = 0; k < nx * ny; ++k)
      cellWords[k] = pixelWord(underlayShade(underlayPosition(values[k], low, high, reversed)));
    const { width, height } = this.canvas;
    const lookup = this.lookupFor(nx, ny);
    for (let y = 0; y < height; ++y) {
      const rowStart = lookup.rowCell[y] * nx;
      const line = y * width;
      for (let x = 0; x < width; ++x) this.pixels[line + x] = cellWords[rowStart + lookup.columnCell[x]];
    }
  }

  // The cell column of each pixel column and the cell row of each pixel row (rows run up).
  lookupFor(nx, ny) {
    const { width, height } = this.canvas;
    if (this.cellLookup?.nx === nx && this.cellLookup?.ny === ny) return this.cellLookup;
    const columnCell = Int32Array.from({ length: width }, (_, x) => Math.min(nx - 1, Math.floor((x + 0.5) * nx / width)));
    const rowCell = Int32Array.from({ length: height },
                                    (_, y) => Math.min(ny - 1, Math.floor((height - y - 0.5) * ny / height)));
    this.cellLookup = { nx, ny, columnCell, rowCell };
    return this.cellLookup;
  }

  stampParticles(frame) {
    const { width, height } = this.canvas;
    const { pixels, scale, stamps, discs, reach } = this;
    const position = frame.position;
    const species = frame.species;
    const bySpeed = this.options.colour === "speed" && frame.speed;
    const byVertical = this.options.colour === "vertical_velocity" && frame.vertical_velocity;
    const { speedMax } = this.options;
    for (let p = 0; p < frame.particles; ++p) {
      const s = species ? species[p] : 0;
      const word = bySpeed ? speedWords[speedLevel(frame.speed[p], speedMax, speedLevels)]
                 : byVertical
                   ? verticalWords[verticalVelocityLevel(frame.vertical_velocity[p], speedMax, speedLevels)]
                   : speciesWords[s % speciesWords.length];
      const cx = Math.floor(position[2 * p] * scale);
      const cy = Math.floor(height - position[2 * p + 1] * scale);
      const kind = s < stamps.length ? s : 0;
      const r = reach[kind];
      if (cx >= r && cx < width - r && cy >= r && cy < height - r) {
        const stamp = stamps[kind];
        const centre = cy * width + cx;
        for (let k = 0; k < stamp.length; ++k) pixels[centre + stamp[k]] = word;
      } else {
        // Near an edge: only the pixels inside the canvas, without wrapping to the next row.
        for (const [dx, dy] of discs[kind]) {
          const x = cx + dx, y = cy + dy;
          if (x >= 0 && x < width && y >= 0 && y < height) pixels[y * width + x] = word;
        }
      }
    }
  }

  drawArrows(frame) {
    const { nx, ny, gas_velocity: u } = frame;
    const { context, canvas } = this;
    const cellW = canvas.width / nx, cellH = canvas.height / ny;
    let fastest = 0;
    for (let k = 0; k < nx * ny; ++k) fastest = Math.max(fastest, Math.hypot(u[2 * k], u[2 * k + 1]));
    this.underlayRange = [0, fastest];
    if (fastest === 0) return;
    const longest = 0.9 * Math.min(cellW, cellH);
    context.strokeStyle = arrowColour;
    context.lineWidth = Math.max(1, canvas.width / 400);
    context.beginPath();
    for (let j = 0; j < ny; ++j) {
      for (let i = 0; i < nx; ++i) {
        const k = j * nx + i;
        const dx = (u[2 * k] / fastest) * longest, dy = -(u[2 * k + 1] / fastest) * longest;
        const x = (i + 0.5) * cellW - dx / 2, y = (ny - j - 0.5) * cellH - dy / 2;
        context.moveTo(x, y);
        context.lineTo(x + dx, y + dy);
        // The head: two short strokes back from the tip.
        const angle = Math.atan2(dy, dx), head = 0.3 * Math.hypot(dx, dy);
        context.moveTo(x + dx, y + dy);
        context.lineTo(x + dx - head * Math.cos(angle - 0.5), y + dy - head * Math.sin(angle - 0.5));
        context.moveTo(x + dx, y + dy);
        context.lineTo(x + dx - head * Math.cos(angle + 0.5), y + dy - head * Math.sin(angle + 0.5));
      }
    }
    context.stroke();
  }
}

// |u| per cell from the interleaved gas velocity.
function gasSpeeds(frame) {
  const u = frame.gas_velocity;
  if (!u) return null;
  const speeds = new Float32Array(u.length / 2);
  for (let k = 0; k < speeds.length; ++k) speeds[k] = Math.hypot(u[2 * k], u[2 * k + 1]);
  return speeds;
}
