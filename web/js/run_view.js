// One run, live: its state and controls, the riser canvas, and the plots the paper shows
// (particles in the riser, fed and left; the cluster measure and the solids circulation over
// time; the vertical distribution of each species; the vertical-velocity and kinetic-energy
// histograms of the frame's particles, binned to the range of their values).

import * as api from "./api.js";
import { diverging, drawColourBar, formatNumber, simulationRateText, underlayShade,
         viridis } from "./colour.js";
import { matrixRows } from "./frame.js";
import { HistogramPlot, ProfilePlot, TimePlot, plotColour, speciesColour } from "./plots.js";
import { SteeringPanel } from "./steering_panel.js";
import { RiserCanvas } from "./riser_canvas.js";
import { RunStream } from "./stream.js";
import { SteadyView } from "./steady_view.js";
import { Poller, element, runControls, stateBadge } from "./ui.js";

const pollMs = 1000;
const frameRateHz = 20;
// Profiles need not be redrawn at the frame rate: a diagnostic record comes every ms of
// simulated time, and the eye reads a histogram at a few updates per second.
const profileIntervalMs = 250;
// The riser takes at most this share of the window's width (a wide domain would crowd out the plots).
const canvasWidthShare = 0.45;
const profileTitles = ["Vertical distribution of each species", "Vertical particle velocity",
                       "Particle kinetic energy"];
const underlayNames = [["porosity", "porosity"], ["gas_speed", "gas speed"],
                       ["arrows", "velocity arrows"], ["none", "none"]];

export class RunView {
  constructor(root, id) {
    this.root = root;
    this.id = id;
    this.seriesSince = null;
    this.lastProfileMs = 0;
    this.pendingFrame = null;
    this.observers = [];
    this.plotList = [];
    this.build();
    this.onWindowResize = () => this.fitCanvas();
    window.addEventListener("resize", this.onWindowResize);
    // Quantised frames are half the bytes, and a position within 15 micrometres over a 2 m riser
    // is below a pixel.
    this.stream = new RunStream(id, {
      hello: (m) => this.onHello(m),
      scalars: (m) => this.onMatrices(m.matrices),
      frame: (f) => this.onFrame(f),
      status: (m) => this.showRun(m.run),
      ended: (m) => this.onEnded(m),
      connection: (state, detail) => this.showConnection(state, detail),
    }, { rate_hz: frameRateHz, quantise: true });
    this.poller = new Poller(() => this.poll(), pollMs);
    this.poller.now();
  }

  build() {
    this.root.replaceChildren();
    this.header = element("div", { class: "run-header" });
    this.message = element("div", { class: "run-message", role: "status" });
    this.connection = element("span", { class: "connection", "data-testid": "connection" });
    this.header.append(element("h2", {}, this.id), this.connection);
    const riserPanel = element("section", { class: "riser-panel" });
    this.readout = element("div", { class: "readout", "data-testid": "readout" });
    this.canvas = element("canvas", { class: "riser", "data-testid": "riser-canvas" });
    this.canvasBox = element("div", { class: "canvas-box" }, [this.canvas]);
    this.legend = element("div", { class: "legend", "data-testid": "legend" });
    this.steeringBox = element("div", { class: "steering-box" });
    // The control panel below the riser, so that the riser keeps the window's height.
    riserPanel.append(this.viewControls(), this.readout, this.canvasBox, this.legend,
                      this.steeringBox);
    this.plots = element("section", { class: "plots", "data-testid": "plots" });
    this.root.append(this.header, this.message,
                     element("div", { class: "run-body" }, [riserPanel, this.plots]));
  }

  viewControls() {
    const choose = (label, name, options, value) => {
      const select = element("select", { name, "aria-label": label },
        options.map(([v, text]) => element("option", { value: v, selected: v === value }, text)));
      select.addEventListener("change", () => this.applyViewOptions());
      return element("label", {}, [label + " ", select]);
    };
    this.speedMax = element("input", { name: "speed_max", type: "text", inputmode: "decimal",
                                       value: "5", size: "4", "aria-label": "speed scale maximum" });
    this.speedMax.addEventListener("change", () => this.applyViewOptions());
    this.speedError = element("span", { class: "field-error", role: "alert" });
    const underlay = choose("gas", "underlay", underlayNames, "porosity");
    this.underlaySelect = underlay.querySelector("select");
    this.viewForm = element("form", { class: "view-controls" }, [
      choose("colour", "colour", [["species", "species"], ["speed", "speed"],
                                  ["vertical_velocity", "vertical velocity"]], "species"),
      underlay,
      element("label", {}, ["speed scale 0 to ", this.speedMax, " m/s"]),
      this.speedError,
      choose("zoom", "zoom", [["1", "whole riser"], ["2", "2×"], ["4", "4×"],
                              ["width", "fill the width"]], "1"),
    ]);
    this.viewForm.addEventListener("submit", (e) => e.preventDefault());
    return this.viewForm;
  }

  applyViewOptions() {
    const form = new FormData(this.viewForm);
    const zoom = form.get("zoom");
    if (this.riser && zoom !== this.zoom) {
      this.zoom = zoom;
      this.fitCanvas();
      // Zoomed in, the box scrolls; start at the bottom, where the bed is.
      this.canvasBox.scrollTop = this.canvasBox.scrollHeight;
    }
    const speedMax = Number(form.get("speed_max"));
    const speedOk = speedMax > 0 && Number.isFinite(speedMax);
    this.speedMax.classList.toggle("invalid", !speedOk);
    this.speedError.textContent = speedOk ? "" : "the speed scale needs a number above 0 (m/s)";
    this.riser?.setOptions({
      colour: form.get("colour"),
      underlay: form.get("underlay"),
      ...(speedOk ? { speedMax } : {}),
    });
    this.drawLegend();
  }

  onHello(hello) {
    this.hello = hello;
    this.showRun({ id: hello.run, state: hello.state });
    if (!this.riser) {
      this.riser = new RiserCanvas(this.canvas, hello);
      this.applyCase();
      this.fitCanvas();
      this.applyViewOptions();
      this.buildTimePlots(hello);
    }
    this.onMatrices(hello.matrices);
  }

  // What the view takes from the resolved case (the poll brings it).
  applyCase() {
    const floor = this.run?.case?.coupling?.porosity_floor;
    if (this.riser && Number.isFinite(floor)) this.riser.setOptions({ porosityFloor: floor });
  }

  // The whole riser fits the window's height (and its share of the width); a zoom makes it
  // taller inside a scrolling box, and "width" as wide as its share of the window, where a tall
  // riser's particles are several pixels across and its clusters show.
  fitCanvas() {
    if (!this.riser) return;
    const top = this.canvasBox.getBoundingClientRect().top + window.scrollY;
    const height = Math.max(240, window.innerHeight - top - 80);
    this.canvasBox.style.maxHeight = `${Math.round(height) + 2}px`;
    const width = Math.max(120, canvasWidthShare * window.innerWidth);
    if (this.zoom === "width") {
      const aspect = this.riser.width_m / this.riser.height_m;
      this.riser.resize(Math.round(width), Math.round(width / aspect));
      return;
    }
    const zoom = Number(this.zoom ?? 1);
    this.riser.resize(Math.round(width * zoom), Math.round(height * zoom));
  }

  buildTimePlots(hello) {
    if (hello.species.length === 0) {
      this.plots.append(element("p", { class: "placeholder" },
                                "A case without particles: the riser shows the gas alone."));
      return;
    }
    const names = hello.species.map((s) => s.name);
    const box = () => {
      const div = element("div", { class: "plot" });
      this.plots.append(div);
      return div;
    };
    this.countPlot = this.keep(new TimePlot(box(), {
      title: "Particles in the riser, fed and left",
      yLabel: "particles",
      yWhole: true,
      lines: [
        { label: "in the riser", column: "particles_in_riser", colour: plotColour(0) },
        { label: "fed", sum: names.map((n) => `fed_${n}`), colour: plotColour(1) },
        { label: "left", sum: names.map((n) => `left_${n}`), colour: plotColour(2) },
      ],
    }));
    this.clusterPlot = this.keep(new TimePlot(box(), {
      title: "Cluster measure",
      yLabel: "fraction in clusters",
      yRange: [0, 1],
      y2Label: "clusters",
      y2Whole: true,
      lines: [
        { label: "particles in clusters", column: "cluster_particle_fraction", colour: plotColour(3) },
        { label: "clusters", column: "cluster_count", colour: plotColour(4), scale: "y2" },
      ],
    }));
    // The solids circulation: Gs through the outlet, and a closed loop's return leg (a line an
    // open riser's series do not have stays empty).
    this.circulationPlot = this.keep(new TimePlot(box(), {
      title: "Solids circulation",
      yLabel: "Gs (kg/(m^2 s))",
      y2Label: "return leg",
      y2Whole: true,
      lines: [
        { label: "Gs through the outlet", column: "solids_circulation_rate", colour: plotColour(5) },
        { label: "in the return leg", column: "particles_in_return_leg", colour: plotColour(6),
          scale: "y2" },
      ],
    }));
    // What was steered: the gas let in and the feed's rate, with the changes marked.
    this.steeredPlot = this.keep(new TimePlot(box(), {
      title: "Gas inflow and feed",
      yLabel: "gas inflow (m^2/s)",
      y2Label: "feed (1/s)",
      lines: [
        { label: "gas through the inlets", column: "gas_inlet_flux", colour: plotColour(7) },
        { label: "feed rate", column: "feed_rate", colour: plotColour(1), scale: "y2" },
      ],
    }));
    this.profileBoxes = [box()];
    this.profileBoxes[0].append(element("p", { class: "placeholder" },
                                        `${profileTitles[0]}: shown from the run's first diagnostic record on.`));
    // The histograms are of the frame's own particles, so that their bins follow the data.
    this.velocityPlot = this.keep(new HistogramPlot(box(), {
      title: profileTitles[1], xLabel: "vertical velocity (m/s)", colour: plotColour(0) }));
    this.energyPlot = this.keep(new HistogramPlot(box(), {
      title: profileTitles[2], xLabel: "kinetic energy per mass (J/kg)", colour: plotColour(0) }));
  }

  keep(plot) {
    this.plotList.push(plot);
    return plot;
  }

  // The matrix series arrive with the first diagnostic record; their plots are made then.
  onMatrices(matrices) {
    if (!matrices?.length || this.matrices || !this.profileBoxes) return;
    this.matrices = matrices;
    for (const div of this.profileBoxes) div.replaceChildren();
    const byName = Object.fromEntries(matrices.map((m) => [m.name, m]));
    const axisLabel = (matrix) => `${matrix.axis.name.replaceAll("_", " ")} (${matrix.axis.unit})`;
    const species = this.hello.species;
    const heights = byName[`height_distribution_${species[0].name}`];
    if (heights) {
      this.heightPlot = this.keep(new ProfilePlot(this.profileBoxes[0], {
        title: profileTitles[0],
        axis: heights.axis.values, xLabel: axisLabel(heights), yLabel: "particles per bin",
        lines: species.map((s, k) => ({ label: s.name, colour: speciesColour(k),
                                        matrix: `height_distribution_${s.name}` })),
      }));
    }
  }

  onFrame(frame) {
    // Only the newest frame is drawn, once per display refresh.
    if (!this.pendingFrame) requestAnimationFrame(() => this.drawPending());
    this.pendingFrame = frame;
  }

  drawPending() {
    const frame = this.pendingFrame;
    this.pendingFrame = null;
    if (!frame || !this.riser || this.closed) return;
    if (!this.lastFrame) this.offerUnderlays(frame);
    this.riser.draw(frame);
    this.lastFrame = frame;
    this.frames = (this.frames ?? 0) + 1;
    this.canvas.dataset.frames = String(this.frames);
    this.showReadout();
    this.drawLegend();
    const now = performance.now();
    if (now - this.lastProfileMs < profileIntervalMs) return;
    this.lastProfileMs = now;
    if (this.heightPlot && frame.matrices) {
      const rows = matrixRows(frame, this.matrices);
      // The particle count of the frame whose record the profiles show, beside their totals.
      this.profileBoxes[0].dataset.frameParticles = String(frame.particles);
      this.heightPlot.set(this.heightPlot.lines.map((line) => rows[line.matrix]));
    }
    if (frame.vertical_velocity) this.velocityPlot?.set(frame.vertical_velocity);
    if (frame.speed) this.energyPlot?.set(frame.speed.map((s) => 0.5 * s * s));
  }

  // The gas fields this run sends decide the underlays; the others are disabled.
  offerUnderlays(frame) {
    const available = RiserCanvas.underlaysOf(frame);
    for (const option of this.underlaySelect.options) option.disabled = !available.includes(option.value);
    if (!available.includes(this.underlaySelect.value)) {
      this.underlaySelect.value = ["porosity", "gas_speed", "none"].find((u) => available.includes(u));
      this.applyViewOptions();
    }
  }

  showReadout() {
    const f = this.lastFrame;
    const r = this.run ?? {};
    const p = r.progress;
    const parts = [];
    if (f) parts.push(`t = ${f.time_s.toFixed(4)} s`, `step ${f.step}`, `${f.particles} particles`);
    if (r.state === "running" && p?.steps_per_s) {
      parts.push(`${formatNumber(p.steps_per_s)} steps/s`, simulationRateText(p.sim_s_per_wall_s));
      if (p.eta_s !== null && p.eta_s !== undefined) parts.push(`ETA ${formatNumber(p.eta_s)} s`);
    }
    this.readout.textContent = parts.join(" · ");
  }

  drawLegend() {
    if (!this.riser || !this.hello) return;
    const { colour, underlay, speedMax } = this.riser.options;
    const range = this.riser.underlayRange;
    const key = JSON.stringify([colour, underlay, speedMax, range?.map((v) => formatNumber(v))]);
    if (key === this.legendKey) return;
    this.legendKey = key;
    const items = [];
    if (colour === "species") {
      this.hello.species.forEach((s, k) => items.push(element("span", { class: "swatch-item" }, [
        element("span", { class: "swatch", style: `background:${speciesColour(k)}` }),
        `${s.name} (${formatNumber(s.diameter_m * 1000)} mm, ${formatNumber(s.density_kg_m3)} kg/m³)`,
      ])));
    } else if (colour === "vertical_velocity") {
      items.push(colourBar("vertical velocity", -speedMax, speedMax, "m/s, down to up", diverging));
    } else {
      items.push(colourBar("particle speed", 0, speedMax, "m/s or more", viridis));
    }
    if (underlay === "porosity" && range) {
      items.push(colourBar("porosity", range[0], range[1], "", (t) => underlayShade(1 - t)));
    }
    if (underlay === "gas_speed" && range) {
      items.push(colourBar("gas speed", range[0], range[1], "m/s (fastest so far)", underlayShade));
    }
    if (underlay === "arrows" && range) {
      items.push(element("span", {}, `arrows: gas velocity, longest ${formatNumber(range[1])} m/s`));
    }
    this.legend.replaceChildren(...items);
  }

  // One poll: the run, then its new series records. False when there is nothing more to fetch.
  async poll() {
    try {
      const run = await api.getRun(this.id);
      const hadCase = Boolean(this.run?.case);
      this.showRun(run);
      if (!hadCase) this.applyCase();
      await this.showSteering();
      await this.pollSeries();
      await this.loadSteadyState();
      if (this.message.dataset.kind === "unreachable") this.setMessage("", "");
    } catch (error) {
      if (error instanceof api.ApiError && error.status === 404) {
        this.stream.close();
        this.setMessage(this.run ? `${this.id} was deleted.` : `No run ${this.id}.`, "error");
        return false;
      }
      if (!(error instanceof api.ApiError)) {
        this.setMessage("The daemon does not answer; retrying.", "unreachable");
      }
    }
    return !(this.run && api.terminalStates.has(this.run.state) && this.seriesDone &&
             this.steadyLoaded);
  }

  // The control panel once the run's case is in, and the changes steered so far marked on the
  // time plots.
  async showSteering() {
    const run = this.run;
    if (!run?.case) return;
    if (!this.steering && !api.terminalStates.has(run.state)) {
      this.schema ??= await api.getSchema();
      this.steering = new SteeringPanel(this.steeringBox, this.schema, run, () => this.poller.now());
    }
    this.steering?.update(run);
    const dt = run.case.time?.dt_s ?? 0;
    const times = (run.case.schedule?.changes ?? []).map((c) => c.time_s ?? c.step * dt);
    for (const plot of [this.countPlot, this.clusterPlot, this.circulationPlot, this.steeredPlot]) {
      plot?.setMarks(times);
    }
  }

  // Once the run has ended and its last series records are in: its steady state, from
  // results.json (a cancelled run has none).
  async loadSteadyState() {
    if (this.steadyLoaded || !this.seriesDone || !api.terminalStates.has(this.run?.state)) return;
    let summary;
    try {
      summary = await api.getResultsSummary(this.id);
    } catch (error) {
      if (error instanceof api.ApiError && error.status === 404) {
        this.steadyLoaded = true;
        return;
      }
      throw error;
    }
    this.steadyLoaded = true;
    if (!summary?.groups?.["/steady"] || this.closed) return;
    const section = element("section", { class: "steady", "data-testid": "steady" });
    this.plots.append(section);
    this.steadyView = new SteadyView(section, summary, (plot) => this.keep(plot));
  }

  async pollSeries() {
    if (!this.countPlot) {
      // A case without particles has no time plots: nothing to fetch once it has ended.
      if (this.hello?.species.length === 0) this.seriesDone = api.terminalStates.has(this.run?.state);
      return;
    }
    if (this.run?.state === "queued") return;
    // Complete once a fetch sent after the run ended has come back.
    const endedBeforeFetch = api.terminalStates.has(this.run?.state);
    let columns;
    try {
      columns = await api.getSeries(this.id, this.seriesSince);
    } catch (error) {
      if (error instanceof api.ApiError && error.status === 404) return;  // not started yet
      throw error;
    }
    const times = columns.time_s.values;
    if (times.length > 0) {
      this.seriesSince = times[times.length - 1];
      this.countPlot.append(columns);
      this.clusterPlot.append(columns);
      this.circulationPlot.append(columns);
      this.steeredPlot.append(columns);
      this.plots.dataset.points = String(this.countPlot.points());
    }
    this.seriesDone = endedBeforeFetch;
  }

  showRun(run) {
    // Answers can cross: a poll sent before the run ended may arrive after the stream said so.
    // An ended run never runs again, so its terminal state stands.
    if (api.terminalStates.has(this.run?.state) && !api.terminalStates.has(run.state)) return;
    this.run = { ...this.run, ...run };
    const r = this.run;
    // The header is rebuilt only when what it shows changes, so that a focused button keeps focus.
    const headerKey = `${r.id} ${r.state} ${r.study ?? ""}`;
    if (headerKey !== this.headerKey) {
      this.headerKey = headerKey;
      this.header.replaceChildren(
        element("h2", {}, [r.id, " ", stateBadge(r.state)]),
        runControls(r, () => this.poller.now()),
        // A study's run leads back to its study (the poll brings the id; the stream does not).
        r.study ? element("a", { href: `#/studies/${r.study}`, "data-testid": "run-study" },
                          `of ${r.study}`) : "",
        this.connection,
      );
    }
    // The hello has no reason; the status, the end message and the poll bring it.
    if (r.state === "failed") this.setMessage(r.reason ? `The run failed: ${r.reason}` : "The run failed.", "error");
    else if (r.state === "cancelled") this.setMessage("The run was cancelled.", "info");
    else if (r.state === "queued") this.setMessage("Queued: waiting for a worker.", "info");
    else if (r.state === "paused") this.setMessage("Paused at its last step; Resume continues it exactly.", "info");
    else if (r.state === "running" && this.message.dataset.kind === "info") this.setMessage("", "");
    this.showReadout();
  }

  onEnded(message) {
    this.showRun({ state: message.state, reason: message.reason });
    if (message.state === "succeeded") this.setMessage("The run has ended; this is its final frame.", "info");
    // A run that ended before the daemon's last start streams its last snapshot, which has no
    // diagnostic record; so does one that failed before its first.
    if (!this.matrices && this.profileBoxes) {
      this.profileBoxes[0].replaceChildren(element("p", { class: "placeholder" },
        `${profileTitles[0]}: not in this run's stream (it ended before the daemon's last start, ` +
        "or before its first record); results.h5 holds every record."));
    }
  }

  showConnection(state, detail) {
    const text = { connecting: "connecting…", open: "live", retrying: detail ?? "reconnecting",
                   closed: "stream closed" }[state];
    this.connection.textContent = text;
    this.connection.dataset.state = state;
  }

  setMessage(text, kind) {
    this.message.textContent = text;
    this.message.dataset.kind = kind;
  }

  close() {
    this.closed = true;
    this.poller.stop();
    window.removeEventListener("resize", this.onWindowResize);
    for (const plot of this.plotList) plot.close();
    this.stream.close();
  }
}

function colourBar(label, low, high, unit, map) {
  const bar = element("canvas", { class: "colour-bar", width: "120", height: "10" });
  drawColourBar(bar, map);
  return element("span", { class: "bar-item" }, [
    `${label}: ${formatNumber(low)} `, bar, ` ${formatNumber(high)} ${unit}`]);
}
