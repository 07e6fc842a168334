#pragma once

// The riser of the paper, one time step at a time (docs/design.md section 1.3). This is the one
// driver of a step: the daemon, the CLI, the benchmarks and every test (particle-only scenes too)
// step through here.
//   1. forces       gas -> particles: drag and gravity over dt, and the slab depth of eq 21 on
//                   every face, which stages 1 and 3 share (particle_drag)
//   2. collisions   feed, free flight with the collision sequence, outflow (ParticleScene)
//   3. sources      particles -> gas: porosity (porosity_field) and momentum sources
//                   (momentum_exchange)
//   4. gas          one SIMPLE step of the gas (GasSolver), then each particle's drag with the
//                   new gas velocity (momentum_exchange), so that the exchange balances
// Observers (diagnostics, output, frames) come after the step and are driven by the caller, who
// times them into StageTimes::observers_s.
// Each stage is timed. A case pays only for what it has: without gas, stages 3 and 4 vanish and
// stage 1 is gravity; with coupling none the gas runs alone; one-way the particles feel the gas
// but the gas does not see them.

#include <optional>

#include "sim/case/case.hpp"
#include "sim/core/binary_archive.hpp"
#include "sim/gas/gas_solver.hpp"
#include "sim/models/coupling/face_weights.hpp"
#include "sim/particle_scene.hpp"
#include "sim/step/momentum_exchange.hpp"
#include "sim/step/particle_drag.hpp"
#include "sim/step/porosity_field.hpp"

namespace riser {

// Wall time of each stage of a step, in seconds.
struct StageTimes {
  double forces_s = 0.0;
  double collisions_s = 0.0;
  double sources_s = 0.0;
  double gas_s = 0.0;
  double observers_s = 0.0;  // diagnostics, output and frames, after the step (by its driver)

  StageTimes& operator+=(const StageTimes& other);
  double total_s() const { return forces_s + collisions_s + sources_s + gas_s + observers_s; }
};

struct StepReport {
  FeedReport feed;
  ReturnReport returned;
  SequenceReport sequence;
  std::optional<GasStepReport> gas;
  PorosityReport porosity;
  ExchangeReport exchange;
  StageTimes times;
};

class Simulation {
 public:
  // Places the initial particles and sets the gas up; throws SimulationError when the case
  // cannot start (a bed that cannot be placed). The stages share `threads` threads where they
  // can (sim/core/parallel_chunks.hpp); the results are the same for any count.
  explicit Simulation(const Case& c, int threads = 1);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // One time step; throws SimulationError when the run cannot go on (runaway collisions, gas
  // solver divergence), naming the step and the place.
  StepReport step();

  // True once the simulated time has reached time.end_s (to within half a step).
  bool finished() const;

  // Takes the steerable members of `next` from the next step on (case_steering.hpp): the gas
  // inflow of the inlets, the feed's rate and entry velocity (the particles due so far stay
  // due), the return leg's delay (for particles that leave from now on) and the end time.
  // `next` must differ from spec() in steerable members only (unsteerable_changes is empty).
  void steer(const Case& next);

  const Case& spec() const { return case_; }
  double time() const { return scene_.time(); }
  std::int64_t steps() const { return scene_.steps(); }
  double dt() const { return scene_.dt(); }
  std::int64_t total_steps() const;

  const ParticleStore& particles() const { return scene_.particles(); }
  const ParticleTally& tally() const { return scene_.tally(); }
  const ReturnLeg& return_leg() const { return scene_.return_leg(); }
  const SolidsFeed& feed() const { return scene_.feed(); }
  const ParticleModel& model() const { return scene_.model(); }
  bool has_gas() const { return gas_.has_value(); }
  const GasSolver& gas() const { return *gas_; }  // only when has_gas()
  // Porosity seen by the drag (and, two-way, by the gas) and the solids area fraction, per cell.
  const CellField& porosity() const { return porosity_; }
  const CellField& solids_area_fraction() const { return solids_area_fraction_; }
  // This step's drag ledger: the gas velocity each particle saw, for slip diagnostics.
  const DragLedger& drag_ledger() const { return ledger_; }
  // Force density on the gas at each cell centre (N/m^3 in the slab of eq 21), from the last
  // step's sources; zero without two-way coupling.
  std::vector<Vec2> momentum_source_at_cells() const;

  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

 private:
  bool gas_sees_particles() const;
  void update_porosity(StepReport& report);

  Case case_;
  int threads_ = 1;
  ParticleScene scene_;
  std::optional<GasSolver> gas_;
  std::optional<FaceInterpolation> faces_;
  DragSettings drag_;
  PorositySettings porosity_settings_;
  DragLedger ledger_;
  CellField porosity_;
  CellField drag_porosity_factor_;  // eps^(1-n) of porosity_, for the drag
  CellField solids_area_fraction_;
  FaceDepths depths_;
  DragWork drag_work_;
};

}  // namespace riser
