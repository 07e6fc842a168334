// The checks of the clock, the output and the deployment's limits: end time, steps, snapshot and
// checkpoint intervals, diagnostic records, particles over the run.

#include "sim/case/case_checks.hpp"

#include <algorithm>
#include <cmath>

#include "sim/case/series_interval.hpp"
#include "sim/case/species_split.hpp"
#include "sim/case/step_count.hpp"

namespace riser::case_checks {

using spec::format_number;
using spec::in_quotes;

void CaseChecks::check_interval(double interval, const std::string& pointer,
                                double default_interval) {
  const Time& time = c_.time;
  if (interval < time.dt_s && interval == default_interval) {
    const std::string member =
        pointer.substr(1, pointer.find('/', 1) - 1) + "." + pointer.substr(pointer.rfind('/') + 1);
    error("/time/dt_s", format_number(time.dt_s) + " s is longer than " + member + " (" +
                            format_number(interval) + " s, the default); allowed: " + member +
                            " >= time.dt_s, so give " + member + " too");
    return;
  }
  if (interval < time.dt_s) {
    error(pointer, "is shorter than the time step; allowed: >= time.dt_s (" +
                       format_number(time.dt_s) + " s)");
    return;
  }
  const double count = std::floor(time.end_s / interval);
  if (count > static_cast<double>(limits_.max_snapshots)) {
    error(pointer,
          "would write " + format_number(count) + " files over the run; allowed: at most " +
              std::to_string(limits_.max_snapshots) + " (interval >= " +
              format_number(time.end_s / static_cast<double>(limits_.max_snapshots)) + " s)");
  }
}

void CaseChecks::check_time_and_output() {
  const Time& time = c_.time;
  if (time.end_s > limits_.max_end_time_s) {
    error("/time/end_s", format_number(time.end_s) + " s exceeds the limit; allowed: <= " +
                             format_number(limits_.max_end_time_s) + " s");
  }
  if (time.dt_s > time.end_s) {
    error("/time/dt_s", "is longer than the run (end_s = " + format_number(time.end_s) + " s)");
    return;
  }
  const double steps = step_count_as_double(time);
  if (steps > static_cast<double>(limits_.max_steps)) {
    error("/time/dt_s", "the run would take " + format_number(steps) + " steps; allowed: at most " +
                            std::to_string(limits_.max_steps) + " (dt_s >= " +
                            format_number(time.end_s / static_cast<double>(limits_.max_steps)) +
                            " s)");
  }
  check_interval(c_.output.snapshot_interval_s, "/output/snapshot_interval_s",
                 Output{}.snapshot_interval_s);
  check_interval(c_.output.checkpoint_interval_s, "/output/checkpoint_interval_s",
                 Output{}.checkpoint_interval_s);
  const double series_interval = series_interval_s(c_);
  if (series_interval < time.dt_s) {
    error("/diagnostics/interval_s", "is shorter than the time step; allowed: >= time.dt_s (" +
                                         format_number(time.dt_s) + " s)");
  } else if (time.end_s / series_interval > kMaxSeriesRecords) {
    error("/diagnostics/interval_s",
          "would record " + format_number(std::floor(time.end_s / series_interval)) +
              " times; allowed: at most " + format_number(kMaxSeriesRecords) +
              " (interval >= " + format_number(time.end_s / kMaxSeriesRecords) + " s)");
  }
  const Diagnostics& d = c_.diagnostics;
  if (d.time_mean_block_s && *d.time_mean_block_s < series_interval) {
    error("/diagnostics/time_mean_block_s",
          "is shorter than the series interval; allowed: >= " + format_number(series_interval) +
              " s (diagnostics.interval_s)");
  } else if (d.time_mean_block_s && c_.gas) {
    // The blocks of time-mean sums stay in memory and in the checkpoint, at most
    // kMaxTimeMeanBlocks of them.
    const double cells = static_cast<double>(c_.gas->grid.nx * c_.gas->grid.ny);
    const double blocks = std::min(std::floor(time.end_s / *d.time_mean_block_s) + 1.0,
                                   static_cast<double>(kMaxTimeMeanBlocks));
    const double values = blocks * cells;
    if (values > kMaxTimeMeanBlockCells) {
      error("/diagnostics/time_mean_block_s",
            "would keep " + format_number(values) +
                " block-cells of time-mean sums; allowed: at most " +
                format_number(kMaxTimeMeanBlockCells) +
                " (block >= " + format_number(time.end_s * cells / kMaxTimeMeanBlockCells) + " s)");
    }
  }
  if (d.time_mean_from_s && *d.time_mean_from_s >= time.end_s) {
    error("/diagnostics/time_mean_from_s", "is not before the run ends; allowed: < time.end_s (" +
                                               format_number(time.end_s) + " s)");
  }
}

void CaseChecks::check_particle_limit(double fed_particles) {
  std::int64_t initial = static_cast<std::int64_t>(c_.initial_particles.particles.size());
  for (const RandomBed& bed : c_.initial_particles.random_beds)
    initial += std::min(bed_particle_count(bed, c_.species), kMaxBedParticles + 1);
  const auto limit = static_cast<double>(limits_.max_particles);
  if (static_cast<double>(initial) > limit) {
    error("/initial_particles", std::to_string(initial) +
                                    " initial particles exceed the limit; allowed: at most " +
                                    std::to_string(limits_.max_particles));
    return;
  }
  if (static_cast<double>(initial) + fed_particles > limit) {
    const char* rate_key =
        c_.feed->particles_per_s ? "/feed/particles_per_s" : "/feed/mass_rate_kg_s_per_m";
    error(rate_key, "the feed would bring the particle count to " +
                        format_number(std::round(static_cast<double>(initial) + fed_particles)) +
                        "; allowed: at most " + std::to_string(limits_.max_particles) +
                        " particles over the run");
  }
}

}  // namespace riser::case_checks
