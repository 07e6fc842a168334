#include "sim/diagnostics/diagnostics.hpp"

#include <algorithm>
#include <cmath>

#include "sim/case/case_validation.hpp"
#include "sim/case/series_interval.hpp"
#include "sim/diagnostics/cluster_measure.hpp"
#include "sim/models/feed/feed_rate.hpp"

namespace riser {
namespace {

std::vector<double> bin_centres(double low, double high, std::int64_t bins) {
  std::vector<double> centres(static_cast<std::size_t>(bins));
  const double width = (high - low) / static_cast<double>(bins);
  for (std::size_t k = 0; k < centres.size(); ++k)
    centres[k] = low + (static_cast<double>(k) + 0.5) * width;
  return centres;
}

// Adds one to the bin of `value` in [low, high); returns false when it is outside.
bool count_in(std::vector<double>& bins, double low, double high, double value) {
  if (!(value >= low && value < high)) return false;
  const auto k =
      static_cast<std::size_t>((value - low) / (high - low) * static_cast<double>(bins.size()));
  bins[std::min(k, bins.size() - 1)] += 1.0;
  return true;
}

double mean_or_zero(double sum, double count) {
  return count > 0.0 ? sum / count : 0.0;
}

// Gs (kg/(m^2 s)): the mass through an opening of this length over an interval, each particle's
// mass over its own slab depth, its diameter (the feed's depth convention, docs/case-file.md).
double solids_circulation_rate(double mass_per_depth_kg_m, double interval_s, double opening_m) {
  return mass_per_depth_kg_m / (interval_s * opening_m);
}

}  // namespace

DiagnosticsRecorder::DiagnosticsRecorder(const Simulation& sim) {
  const Case& c = sim.spec();
  settings_ = c.diagnostics;
  height_m_ = c.domain.height_m;
  width_m_ = c.domain.width_m;
  record_every_ = std::max<std::int64_t>(1, std::llround(series_interval_s(c) / sim.dt()));
  initial_count_ = static_cast<std::int64_t>(sim.particles().size());
  SeriesTable& t = table_;
  in_riser_ = t.add_column("particles_in_riser", "1", "particles in the domain");
  initial_in_riser_ = t.add_column("initial_particles_in_riser", "1",
                                   "particles of the initial bed still in the domain");
  const std::vector<double> heights = bin_centres(0.0, height_m_, settings_.height_bins);
  closed_loop_ = c.solids_return.has_value();
  for (const Species& s : c.species) {
    species_mass_kg_.push_back(sphere_mass(s.diameter_m, s.density_kg_m3));
    species_diameter_m_.push_back(s.diameter_m);
    species_.push_back(
        {t.add_column("particles_" + s.name, "1", "particles of " + s.name + " in the domain"),
         t.add_column("fed_" + s.name, "1", "particles of " + s.name + " fed since the start"),
         t.add_column("left_" + s.name, "1",
                      "particles of " + s.name + " that left since the start"),
         t.add_column("left_initial_" + s.name, "1",
                      "particles of " + s.name + " from the initial bed that left"),
         t.add_column("mean_vertical_velocity_" + s.name, "m/s",
                      "mean vertical velocity of " + s.name + " particles"),
         t.add_matrix("height_distribution_" + s.name, "1",
                      "particles of " + s.name + " per height bin", "height", "m", heights)});
    if (closed_loop_) {
      species_.back().returned =
          t.add_column("returned_" + s.name, "1",
                       "particles of " + s.name + " that came back through the return opening");
    }
  }
  dropped_ = t.add_column("feed_dropped", "1", "fed particles dropped for want of room");
  if (c.feed)
    feed_rate_ = t.add_column("feed_rate", "1/s",
                              "particles per second the feed is set to (steerable: a change "
                              "shows here at the step it is taken)");
  solids_mass_ =
      t.add_column("solids_mass", "kg", "mass of the particles in the domain (full spheres)");
  outflow_rate_ = t.add_column("solids_outflow_rate", "kg/s",
                               "mass leaving the domain per second over the last interval");
  kinetic_energy_ = t.add_column("particle_kinetic_energy", "J",
                                 "translational and rotational kinetic energy of the particles");
  pair_collisions_ =
      t.add_column("pair_collisions", "1", "particle-particle collisions in the last interval");
  wall_collisions_ =
      t.add_column("wall_collisions", "1", "particle-wall collisions in the last interval");
  remedies_ = c.collisions.collapse_remedy.kind != CollapseRemedyKind::none;
  if (remedies_) {
    remedy_collisions_ = t.add_column(
        "remedy_collisions", "1",
        "collisions in the last interval that collisions.collapse_remedy made elastic in the "
        "normal direction");
  }
  sleeps_ = c.collisions.sleep.has_value();
  if (sleeps_) {
    sleeping_ = t.add_column("sleeping_particles", "1",
                             "particles asleep on their supports (collisions.sleep)");
    sleep_collisions_ =
        t.add_column("sleep_collisions", "1",
                     "collisions in the last interval that collisions.sleep changed: with a "
                     "sleeper, or ending with a particle stopped");
  }
  count_error_ = t.add_column("particle_count_error", "1",
                              "particles in the domain minus (initial + fed + returned - left); "
                              "0 when particle number balances");
  for (const Side side : kAllSides) {
    if (!removes_as_outlet(c.boundaries[side])) continue;
    outlet_sides_[static_cast<std::size_t>(side)] = 1;
    outlet_length_m_ += side_length(c.domain, side);
  }
  if (outlet_length_m_ > 0.0) {
    circulation_rate_ = t.add_column(
        "solids_circulation_rate", "kg/(m^2 s)",
        "Gs: solids mass through the outlets per second and per outlet area over the last "
        "interval, each particle's mass over its own slab depth, its diameter (the slab "
        "convention of the feed)");
  }
  if (closed_loop_) {
    return_delay_ = t.add_column("return_delay", "s",
                                 "delay of the return leg for the particles that leave now "
                                 "(steerable)");
    in_return_leg_ = t.add_column("particles_in_return_leg", "1",
                                  "particles in the return leg, the backlog among them");
    returned_ = t.add_column("returned", "1",
                             "particles that came back through the return opening since the "
                             "start");
    return_backlog_ = t.add_column("return_backlog", "1",
                                   "returning particles due but waiting for room in the opening");
    return_dropped_ = t.add_column("return_dropped", "1",
                                   "returning particles dropped for want of room since the start");
    return_rate_ = t.add_column("solids_return_rate", "kg/s",
                                "mass returned per second over the last interval");
    inventory_ =
        t.add_column("solids_inventory", "1", "particles in the riser and in the return leg");
    inventory_error_ = t.add_column(
        "inventory_error", "1",
        "particles in the riser + in the return leg + removed on purpose (left through a side "
        "that does not return, dropped on return) - (initial + fed); 0 when the loop conserves "
        "its inventory");
  }
  cluster_count_ = t.add_column("cluster_count", "1",
                                "4-connected groups of cluster cells (solids area fraction >= "
                                "diagnostics.cluster_solids_fraction)");
  cluster_fraction_ = t.add_column("cluster_particle_fraction", "1",
                                   "fraction of the particles whose cell is a cluster cell");
  cluster_velocity_ = t.add_column("cluster_mean_vertical_velocity", "m/s",
                                   "mean vertical velocity of particles in cluster cells");
  dispersed_velocity_ = t.add_column("dispersed_mean_vertical_velocity", "m/s",
                                     "mean vertical velocity of particles outside clusters");
  const double range = settings_.velocity_range_m_s;
  velocity_histogram_ = t.add_matrix("vertical_velocity_histogram", "1",
                                     "particles per vertical-velocity bin", "vertical_velocity",
                                     "m/s", bin_centres(-range, range, settings_.histogram_bins));
  energy_histogram_ = t.add_matrix("kinetic_energy_histogram", "1",
                                   "particles per bin of translational kinetic energy per mass",
                                   "kinetic_energy_per_mass", "J/kg",
                                   bin_centres(0.0, 0.5 * range * range, settings_.histogram_bins));
  velocity_outside_ = t.add_column("vertical_velocity_out_of_range", "1",
                                   "particles outside the vertical-velocity histogram");
  energy_outside_ = t.add_column("kinetic_energy_out_of_range", "1",
                                 "particles outside the kinetic-energy histogram");
  if (sim.has_gas()) {
    pressure_drop_ = t.add_column("pressure_drop", "Pa",
                                  "mean gas pressure of the bottom cell row minus the top row");
    inlet_flux_ = t.add_column("gas_inlet_flux", "m^2/s",
                               "gas volume flux in through the velocity inlets per metre of "
                               "depth: the superficial inflow velocity times the inlet width "
                               "(steerable)");
    slip_velocity_ = t.add_column("mean_slip_velocity", "m/s",
                                  "mean over the particles of the vertical gas velocity each "
                                  "saw in the last step (the undisturbed one with "
                                  "coupling.undisturbed_gas_velocity) minus its vertical "
                                  "velocity now");
    pressure_corrections_ =
        t.add_column("pressure_corrections", "1",
                     "most pressure corrections solved in a step of the last interval: outer "
                     "iterations of SIMPLE or SIMPLEC, correctors of PISO");
    continuity_residual_ = t.add_column("gas_continuity_residual", "1",
                                        "largest continuity imbalance of a cell after a step "
                                        "(over U_ref dx) in the last interval");
    momentum_imbalance_ = t.add_column("drag_momentum_imbalance", "1",
                                       "largest |drag impulse on particles + force impulse on "
                                       "gas| / sum |drag impulse| of a step in the last interval");
    floored_cells_ = t.add_column("porosity_floored_cells", "1",
                                  "most cells raised to coupling.porosity_floor in a step of "
                                  "the last interval");
    undisturbed_ = c.coupling.undisturbed_gas_velocity;
    if (undisturbed_) {
      self_disturbance_ = t.add_column(
          "mean_self_disturbance", "m/s",
          "mean over the particles of |undisturbed - seen gas velocity| in the last step "
          "(coupling.undisturbed_gas_velocity)");
      self_disturbance_limited_ =
          t.add_column("self_disturbance_limited", "1",
                       "particles in the last step whose undisturbed-velocity estimate was held "
                       "at its limit (the slip seen doubled)");
    }
  }
  time_means_ = TimeMeanFields(sim, time_mean_block_s(c));
  record(sim);
}

bool DiagnosticsRecorder::is_outlet(Side side) const {
  return outlet_sides_[static_cast<std::size_t>(side)] != 0;
}

void DiagnosticsRecorder::observe(const Simulation& sim, const StepReport& report) {
  totals_.stage_times += report.times;
  ++totals_.steps;
  totals_.pair_collisions += report.sequence.pair_collisions;
  totals_.wall_collisions += report.sequence.wall_collisions;
  interval_.pair_collisions += report.sequence.pair_collisions;
  interval_.wall_collisions += report.sequence.wall_collisions;
  totals_.sleep_collisions += report.sequence.sleep_collisions;
  interval_.sleep_collisions += report.sequence.sleep_collisions;
  totals_.remedy_collisions += report.sequence.remedy_collisions;
  interval_.remedy_collisions += report.sequence.remedy_collisions;
  last_backlog_ = report.returned.backlog;
  for (const Departure& d : report.sequence.departures) {
    const double mass = species_mass_kg_[d.species];
    interval_.mass_left_kg += mass;
    if (!is_outlet(d.side)) continue;
    interval_.outlet_mass_per_depth_kg_m += mass / species_diameter_m_[d.species];
    if (d.origin != ParticleOrigin::initial) {
      residence_.exit_s.push_back(d.time_s);
      residence_.residence_s.push_back(d.time_s - d.entered_s);
    }
  }
  for (std::size_t s = 0; s < report.returned.returned_by_species.size(); ++s) {
    interval_.mass_returned_kg +=
        species_mass_kg_[s] * static_cast<double>(report.returned.returned_by_species[s]);
  }
  if (report.gas) {
    const GasStepReport& gas = *report.gas;
    interval_.most_pressure_corrections =
        std::max(interval_.most_pressure_corrections, gas.pressure_corrections);
    interval_.continuity_residual =
        std::max(interval_.continuity_residual, gas.continuity_residual);
    interval_.momentum_imbalance =
        std::max(interval_.momentum_imbalance, report.exchange.relative_imbalance);
    interval_.floored_cells = std::max(interval_.floored_cells, report.porosity.floored_cells);
    totals_.most_outer_iterations = std::max(totals_.most_outer_iterations, gas.outer_iterations);
    totals_.outer_iterations_sum += gas.outer_iterations;
    totals_.most_pressure_corrections =
        std::max(totals_.most_pressure_corrections, gas.pressure_corrections);
    totals_.pressure_corrections_sum += gas.pressure_corrections;
    totals_.worst_continuity_residual =
        std::max(totals_.worst_continuity_residual, gas.continuity_residual);
    totals_.worst_piso_momentum_residual =
        std::max(totals_.worst_piso_momentum_residual, gas.momentum_residual);
    totals_.worst_momentum_imbalance =
        std::max(totals_.worst_momentum_imbalance, report.exchange.relative_imbalance);
  }
  if (sim.steps() % record_every_ == 0 || sim.finished()) record(sim);
}

void DiagnosticsRecorder::record(const Simulation& sim) {
  SeriesTable& t = table_;
  t.begin_record(sim.time());
  const ParticleStore& p = sim.particles();
  const ParticleTally& tally = sim.tally();
  const std::size_t n = p.size();
  const std::size_t species_count = species_.size();
  std::vector<double> count(species_count, 0.0);
  std::vector<double> vertical_velocity_sum(species_count, 0.0);
  std::vector<std::vector<double>> heights(
      species_count, std::vector<double>(static_cast<std::size_t>(settings_.height_bins), 0.0));
  const double range = settings_.velocity_range_m_s;
  std::vector<double> velocity_bins(static_cast<std::size_t>(settings_.histogram_bins), 0.0);
  std::vector<double> energy_bins(velocity_bins.size(), 0.0);
  double velocity_outside = 0.0;
  double energy_outside = 0.0;
  double initial = 0.0;
  double mass = 0.0;
  double energy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t s = p.species[i];
    const Vec2 v = p.velocity[i];
    const double m = p.mass_of(i);
    count[s] += 1.0;
    vertical_velocity_sum[s] += v.y;
    count_in(heights[s], 0.0, height_m_, p.position[i].y);
    if (!count_in(velocity_bins, -range, range, v.y)) velocity_outside += 1.0;
    const double specific_energy = 0.5 * dot(v, v);
    if (!count_in(energy_bins, 0.0, 0.5 * range * range, specific_energy)) energy_outside += 1.0;
    if (p.origin[i] == ParticleOrigin::initial) initial += 1.0;
    mass += m;
    // Solid spheres: I = 2/5 m R^2.
    energy += m * specific_energy + 0.2 * m * p.radius[i] * p.radius[i] * p.spin[i] * p.spin[i];
  }
  std::int64_t fed_total = 0;
  std::int64_t left_total = 0;
  std::int64_t returned_total = 0;
  for (std::size_t s = 0; s < species_count; ++s) {
    const SpeciesColumns& columns = species_[s];
    std::int64_t left = 0;
    for (const std::int64_t by_origin : tally.left[s])
      left += by_origin;
    t.set(columns.in_riser, count[s]);
    t.set(columns.fed, static_cast<double>(tally.fed[s]));
    t.set(columns.left, static_cast<double>(left));
    t.set(columns.left_initial,
          static_cast<double>(tally.left[s][static_cast<std::size_t>(ParticleOrigin::initial)]));
    t.set(columns.mean_vertical_velocity, mean_or_zero(vertical_velocity_sum[s], count[s]));
    t.set_row(columns.height_distribution, heights[s]);
    if (closed_loop_) t.set(columns.returned, static_cast<double>(tally.returned[s]));
    fed_total += tally.fed[s];
    left_total += left;
    returned_total += tally.returned[s];
  }
  t.set(in_riser_, static_cast<double>(n));
  t.set(initial_in_riser_, initial);
  t.set(dropped_, static_cast<double>(tally.dropped));
  t.set(solids_mass_, mass);
  const double interval_s = t.records() > 1 ? t.time().back() - t.time()[t.records() - 2] : 0.0;
  t.set(outflow_rate_, interval_s > 0.0 ? interval_.mass_left_kg / interval_s : 0.0);
  t.set(kinetic_energy_, energy);
  t.set(pair_collisions_, static_cast<double>(interval_.pair_collisions));
  t.set(wall_collisions_, static_cast<double>(interval_.wall_collisions));
  if (remedies_) t.set(remedy_collisions_, static_cast<double>(interval_.remedy_collisions));
  if (sleeps_) {
    t.set(sleeping_, static_cast<double>(std::count(sim.particles().asleep.begin(),
                                                    sim.particles().asleep.end(), 1)));
    t.set(sleep_collisions_, static_cast<double>(interval_.sleep_collisions));
  }
  t.set(count_error_,
        static_cast<double>(static_cast<std::int64_t>(n) -
                            (initial_count_ + fed_total + returned_total - left_total)));
  if (outlet_length_m_ > 0.0) {
    t.set(circulation_rate_, interval_s > 0.0
                                 ? solids_circulation_rate(interval_.outlet_mass_per_depth_kg_m,
                                                           interval_s, outlet_length_m_)
                                 : 0.0);
  }
  if (sim.spec().feed) t.set(feed_rate_, sim.feed().particles_per_s());
  if (closed_loop_) {
    t.set(return_delay_, sim.spec().solids_return->delay_s);
    const std::int64_t in_leg = sim.return_leg().size();
    t.set(in_return_leg_, static_cast<double>(in_leg));
    t.set(returned_, static_cast<double>(returned_total));
    t.set(return_backlog_, static_cast<double>(last_backlog_));
    t.set(return_dropped_, static_cast<double>(tally.return_dropped));
    t.set(return_rate_, interval_s > 0.0 ? interval_.mass_returned_kg / interval_s : 0.0);
    t.set(inventory_, static_cast<double>(static_cast<std::int64_t>(n) + in_leg));
    t.set(inventory_error_,
          static_cast<double>(static_cast<std::int64_t>(n) + in_leg + tally.left_the_loop +
                              tally.return_dropped - (initial_count_ + fed_total)));
  }
  t.set_row(velocity_histogram_, velocity_bins);
  t.set_row(energy_histogram_, energy_bins);
  t.set(velocity_outside_, velocity_outside);
  t.set(energy_outside_, energy_outside);
  time_means_.sample(sim);
  if (sim.has_gas()) {
    record_gas(sim);
  } else {
    t.set(cluster_count_, 0.0);
  }
  interval_ = {};
}

void DiagnosticsRecorder::record_gas(const Simulation& sim) {
  SeriesTable& t = table_;
  const GasSolver& gas = sim.gas();
  const StaggeredGrid& grid = gas.grid();
  const ParticleStore& p = sim.particles();
  const ClusterCells clusters = label_clusters(sim.solids_area_fraction().values(), grid.nx(),
                                               grid.ny(), settings_.cluster_solids_fraction);
  double in_cluster = 0.0;
  double cluster_velocity = 0.0;
  double dispersed_velocity = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const CellIdx cell = cell_of(grid, p.position[i]);
    if (clusters.label[static_cast<std::size_t>(cell.value)] >= 0) {
      in_cluster += 1.0;
      cluster_velocity += p.velocity[i].y;
    } else {
      dispersed_velocity += p.velocity[i].y;
    }
  }
  const auto n = static_cast<double>(p.size());
  t.set(cluster_count_, clusters.count);
  t.set(cluster_fraction_, mean_or_zero(in_cluster, n));
  t.set(cluster_velocity_, mean_or_zero(cluster_velocity, in_cluster));
  t.set(dispersed_velocity_, mean_or_zero(dispersed_velocity, n - in_cluster));
  double bottom = 0.0;
  double top = 0.0;
  for (std::int32_t i = 0; i < grid.nx(); ++i) {
    bottom += gas.state().p[grid.cell(i, 0)];
    top += gas.state().p[grid.cell(i, grid.ny() - 1)];
  }
  t.set(pressure_drop_, (bottom - top) / grid.nx());
  t.set(inlet_flux_, gas.inlet_inflow());
  const DragLedger& ledger = sim.drag_ledger();
  double slip = 0.0;
  for (std::size_t k = 0; k < ledger.size(); ++k) {
    if (ledger.survivor[k] >= 0)
      slip += ledger.gas_velocity[k].y - p.velocity[static_cast<std::size_t>(ledger.survivor[k])].y;
  }
  t.set(slip_velocity_, mean_or_zero(slip, static_cast<double>(ledger.size())));
  if (undisturbed_) {
    t.set(self_disturbance_,
          mean_or_zero(ledger.self_disturbance_sum_m_s, static_cast<double>(ledger.size())));
    t.set(self_disturbance_limited_, static_cast<double>(ledger.self_disturbance_limited));
  }
  t.set(pressure_corrections_, interval_.most_pressure_corrections);
  t.set(continuity_residual_, interval_.continuity_residual);
  t.set(momentum_imbalance_, interval_.momentum_imbalance);
  t.set(floored_cells_, static_cast<double>(interval_.floored_cells));
}

template <typename Archive, typename Recorder>
void DiagnosticsRecorder::transfer(Archive& archive, Recorder& recorder) {
  auto& table = recorder.table_;
  archive.values(table.time_);
  for (auto& column : table.columns_)
    archive.values(column.values);
  for (auto& matrix : table.matrices_)
    archive.values(matrix.values);
  archive.value(recorder.interval_);
  archive.value(recorder.totals_);
  archive.value(recorder.last_backlog_);
  archive.values(recorder.residence_.exit_s);
  archive.values(recorder.residence_.residence_s);
  TimeMeanFields::transfer(archive, recorder.time_means_);
}

void DiagnosticsRecorder::save(BinaryWriter& out) const {
  transfer(out, *this);
}

void DiagnosticsRecorder::restore(BinaryReader& in) {
  transfer(in, *this);
}

}  // namespace riser
