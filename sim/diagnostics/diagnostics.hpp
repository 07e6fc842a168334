#pragma once

// The diagnostic time series of a run (issue: what the paper shows, plus the balances that say
// whether to trust it): particle counts in the riser, fed and left (by species, and for the
// initial particles apart); the vertical distribution of each species; vertical-velocity and
// kinetic-energy histograms (paper Fig. 7); the cluster measure (cluster_measure.hpp) with the
// mean vertical particle velocity inside and outside clusters (Fig. 13); the gas pressure drop
// along the riser; and the mass and momentum balance errors. Recorded every
// diagnostics.interval_s (rounded to whole steps) and at t = 0; per-step extremes (solver
// iterations, residuals, imbalance) are the largest since the previous record.

#include <array>
#include <cstdint>
#include <vector>

#include "sim/core/binary_archive.hpp"
#include "sim/diagnostics/series.hpp"
#include "sim/diagnostics/time_mean.hpp"
#include "sim/simulation.hpp"

namespace riser {

// Totals over the run, for the summary.
struct RunTotals {
  StageTimes stage_times;
  std::int64_t steps = 0;
  std::int64_t pair_collisions = 0;
  std::int64_t wall_collisions = 0;
  std::int64_t sleep_collisions = 0;
  std::int64_t remedy_collisions = 0;
  int most_outer_iterations = 0;
  double outer_iterations_sum = 0.0;
  int most_pressure_corrections = 0;
  double pressure_corrections_sum = 0.0;
  double worst_continuity_residual = 0.0;
  double worst_momentum_imbalance = 0.0;
  double worst_piso_momentum_residual = 0.0;
};

class DiagnosticsRecorder {
 public:
  // Sets up the columns for the case and records the initial state.
  explicit DiagnosticsRecorder(const Simulation& sim);

  void observe(const Simulation& sim, const StepReport& report);
  // The wall time the step's observers took (this recorder among them), measured by the driver.
  void add_observers_time(double seconds) { totals_.stage_times.observers_s += seconds; }

  const SeriesTable& series() const { return table_; }
  // Every particle that left through an outlet after entering through an opening (fed or
  // returned), in the order it left: when, and how long it had been in the riser. Particles of
  // the initial bed have no entry and are left out.
  struct Residences {
    std::vector<double> exit_s;
    std::vector<double> residence_s;
  };
  const Residences& residences() const { return residence_; }
  const TimeMeanFields& time_means() const { return time_means_; }
  const RunTotals& totals() const { return totals_; }

  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

 private:
  struct Interval {
    std::int64_t pair_collisions = 0;
    std::int64_t wall_collisions = 0;
    std::int64_t sleep_collisions = 0;
    std::int64_t remedy_collisions = 0;
    double mass_left_kg = 0.0;
    double outlet_mass_per_depth_kg_m = 0.0;  // through the outlets, sum of m / d
    double mass_returned_kg = 0.0;
    int most_pressure_corrections = 0;
    double continuity_residual = 0.0;
    double momentum_imbalance = 0.0;
    std::int64_t floored_cells = 0;
  };
  struct SpeciesColumns {
    std::size_t in_riser, fed, left, left_initial, mean_vertical_velocity, height_distribution;
    std::size_t returned = 0;  // closed loops only
  };

  template <typename Archive, typename Recorder>
  static void transfer(Archive& archive, Recorder& recorder);
  void record(const Simulation& sim);
  void record_gas(const Simulation& sim);
  bool is_outlet(Side side) const;

  SeriesTable table_;
  std::vector<SpeciesColumns> species_;
  std::vector<double> species_mass_kg_;
  std::vector<double> species_diameter_m_;
  // Column and matrix numbers in table_.
  std::size_t in_riser_ = 0, initial_in_riser_ = 0, dropped_ = 0, solids_mass_ = 0;
  std::size_t outflow_rate_ = 0, kinetic_energy_ = 0, pair_collisions_ = 0, wall_collisions_ = 0;
  std::size_t count_error_ = 0, cluster_count_ = 0, cluster_fraction_ = 0, cluster_velocity_ = 0;
  std::size_t dispersed_velocity_ = 0, velocity_histogram_ = 0, energy_histogram_ = 0;
  std::size_t velocity_outside_ = 0, energy_outside_ = 0, pressure_drop_ = 0, slip_velocity_ = 0;
  std::size_t pressure_corrections_ = 0, continuity_residual_ = 0, momentum_imbalance_ = 0;
  std::size_t floored_cells_ = 0;
  double outlet_length_m_ = 0.0;  // of the sides that remove particles as outlets
  std::array<std::uint8_t, 4> outlet_sides_{};
  std::size_t circulation_rate_ = 0;  // when outlet_length_m_ > 0
  bool closed_loop_ = false;          // solids_return: the columns below exist
  std::size_t in_return_leg_ = 0, returned_ = 0, return_backlog_ = 0, return_dropped_ = 0;
  std::size_t feed_rate_ = 0, return_delay_ = 0, inlet_flux_ = 0;
  std::size_t return_rate_ = 0, inventory_ = 0, inventory_error_ = 0;
  std::int64_t last_backlog_ = 0;
  Residences residence_;
  TimeMeanFields time_means_;
  bool remedies_ = false;  // a collapse remedy: the column below exists
  std::size_t remedy_collisions_ = 0;
  bool sleeps_ = false;  // collisions.sleep: the two columns below exist
  std::size_t sleeping_ = 0, sleep_collisions_ = 0;
  bool undisturbed_ = false;  // coupling.undisturbed_gas_velocity: the two columns below exist
  std::size_t self_disturbance_ = 0, self_disturbance_limited_ = 0;
  std::int64_t record_every_ = 1;
  std::int64_t initial_count_ = 0;
  double height_m_ = 0.0;
  double width_m_ = 0.0;
  Diagnostics settings_{};
  Interval interval_{};
  RunTotals totals_{};
};

}  // namespace riser
