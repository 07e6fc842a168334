#include "sim/run/case_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "sim/case/case_json.hpp"
#include "sim/core/simulation_error.hpp"
#include "sim/core/stage_timer.hpp"
#include "sim/core/text_file.hpp"
#include "sim/output/atomic_file.hpp"
#include "sim/output/results.hpp"
#include "sim/output/xdmf_index.hpp"
#include "sim/run/checkpoint_file.hpp"
#include "sim/run/results_summary.hpp"
#include "sim/run/run_directory.hpp"
#include "sim/run/series_csv.hpp"
#include "sim/run/snapshot_of.hpp"
#include "sim/run/steady_state_output.hpp"
#include "sim/run/time_mean_output.hpp"

namespace riser {
namespace {

namespace fs = std::filesystem;

std::int64_t steps_per(double interval_s, double dt) {
  return std::max<std::int64_t>(1, std::llround(interval_s / dt));
}

// One line of steering.jsonl: the step and time a change took effect at, its patch and origin.
void append_steering_line(const fs::path& file, std::int64_t step, double time_s,
                          std::string_view patch, std::string_view origin) {
  const nlohmann::json line = {{"step", step},
                               {"time_s", time_s},
                               {"patch", nlohmann::json::parse(patch)},
                               {"origin", origin}};
  std::ofstream out(file, std::ios::app);
  out << line.dump() << "\n";
  out.flush();
  if (!out) throw output::OutputError(file, "", "cannot append a steering record");
}

// series.csv (series_csv.hpp): the scalar columns, one line per record, flushed as each record is
// made.
class SeriesCsvFile {
 public:
  // Rewrites the file with every record of `table` so far (a fresh or a resumed run).
  SeriesCsvFile(const fs::path& file, const SeriesTable& table) : file_(file) {
    std::vector<SeriesCsvColumn> columns;
    for (const SeriesColumn& column : table.columns())
      columns.push_back({column.name, column.unit});
    std::string text = series_csv_heading(columns);
    for (std::size_t r = 0; r < table.records(); ++r)
      text += line(table, r);
    output::write_text_atomically(file_, text);
    written_ = table.records();
  }

  void append_new(const SeriesTable& table) {
    if (table.records() == written_) return;
    std::ofstream out(file_, std::ios::app);
    for (; written_ < table.records(); ++written_)
      out << line(table, written_);
    out.flush();
    if (!out) throw output::OutputError(file_, "", "cannot append a record");
  }

 private:
  static std::string line(const SeriesTable& table, std::size_t r) {
    std::vector<double> values;
    values.reserve(table.columns().size());
    for (const SeriesColumn& column : table.columns())
      values.push_back(column.values[r]);
    return series_csv_line(table.time()[r], values);
  }

  fs::path file_;
  std::size_t written_ = 0;
};

output::Results results_of(const Simulation& sim, const DiagnosticsRecorder& diagnostics,
                           const std::vector<output::SnapshotEntry>& snapshots,
                           const std::string& case_json, const RunOutcome& outcome,
                           const fs::path& run_dir) {
  output::Results results;
  results.resolved_case_json = case_json;
  results.text_attributes = {{"status", std::string(status_name(outcome.status))},
                             {"reason", outcome.reason},
                             {"case_name", sim.spec().name},
                             {"riser_version", RISER_VERSION}};
  const RunTotals& totals = diagnostics.totals();
  const double steps = static_cast<double>(std::max<std::int64_t>(totals.steps, 1));
  results.number_attributes = {
      {"wall_time_s", outcome.wall_s},
      {"steps", static_cast<double>(sim.steps())},
      {"simulated_time_s", sim.time()},
      {"stage_forces_s", totals.stage_times.forces_s},
      {"stage_collisions_s", totals.stage_times.collisions_s},
      {"stage_sources_s", totals.stage_times.sources_s},
      {"stage_gas_s", totals.stage_times.gas_s},
      {"stage_observers_s", totals.stage_times.observers_s},
      {"pair_collisions", static_cast<double>(totals.pair_collisions)},
      {"wall_collisions", static_cast<double>(totals.wall_collisions)},
      {"sleep_collisions", static_cast<double>(totals.sleep_collisions)},
      {"remedy_collisions", static_cast<double>(totals.remedy_collisions)},
      {"mean_outer_iterations", totals.outer_iterations_sum / steps},
      {"most_outer_iterations", totals.most_outer_iterations},
      {"mean_pressure_corrections", totals.pressure_corrections_sum / steps},
      {"most_pressure_corrections", totals.most_pressure_corrections},
      {"worst_gas_continuity_residual", totals.worst_continuity_residual},
      {"worst_drag_momentum_imbalance", totals.worst_momentum_imbalance},
      {"worst_piso_momentum_residual", totals.worst_piso_momentum_residual},
      {"particles_in_riser", static_cast<double>(sim.particles().size())}};
  const SeriesTable& table = diagnostics.series();
  results.series_time_s = table.time();
  for (const SeriesColumn& c : table.columns())
    results.series.push_back({c.name, c.unit, c.description, c.values});
  for (const SeriesMatrix& m : table.matrices())
    results.matrices.push_back(
        {m.name, m.unit, m.description, m.axis_name, m.axis_unit, m.axis, m.values});
  results.snapshots = snapshots;
  if (const std::optional<std::string> log = read_text_file(run_dir / "steering.jsonl"))
    results.text_attributes.emplace_back("steering", *log);
  add_steady_state(outcome.steady, diagnostics.residences(), results);
  add_time_means(sim, diagnostics, outcome.steady, run_dir, results);
  return results;
}

class RunDriver {
 public:
  RunDriver(const Case& c, const RunOptions& options)
      : options_(options),
        case_json_(write_case_json(c)),
        sim_(c, options.threads),
        diagnostics_(sim_),
        snapshot_every_(steps_per(c.output.snapshot_interval_s, c.time.dt_s)),
        checkpoint_every_(steps_per(c.output.checkpoint_interval_s, c.time.dt_s)) {
    fs::create_directories(options_.directory / "snapshots");
    if (options_.resume && fs::exists(checkpoint_path())) {
      read_checkpoint(checkpoint_path(), case_json_, contents());
      if (!snapshots_.empty())
        output::write_xdmf_indexes(options_.directory, snapshots_, snapshot_of(sim_));
    }
    series_.emplace(options_.directory / "series.csv", diagnostics_.series());
    if (snapshots_.empty()) write_snapshot();
  }

  RunOutcome run() {
    const auto start = std::chrono::steady_clock::now();
    const double wall_before = wall_s_;
    const std::int64_t start_steps = sim_.steps();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    RunOutcome outcome;
    while (!sim_.finished()) {
      StepReport report;
      try {
        report = sim_.step();
      } catch (const SimulationError& error) {
        outcome.status = RunStatus::failed;
        outcome.reason = error.what();
        break;
      }
      double observers_s = 0.0;
      {
        const StageTimer timer(observers_s);
        diagnostics_.observe(sim_, report);
        series_->append_new(diagnostics_.series());
        if (sim_.steps() % snapshot_every_ == 0) write_snapshot();
        wall_s_ = wall_before + elapsed();
        if (sim_.steps() % checkpoint_every_ == 0) {
          write_checkpoint(checkpoint_path(), case_json_, contents());
        }
      }
      diagnostics_.add_observers_time(observers_s);
      if (options_.on_progress) {
        options_.on_progress({sim_.time(), sim_.spec().time.end_s, sim_.steps(), sim_.total_steps(),
                              elapsed(), start_steps, &diagnostics_.series()});
      }
      if (options_.on_frame && options_.frame_due && options_.frame_due()) publish_frame();
      if (options_.take_steering)
        if (std::optional<SteeringChange> change = options_.take_steering()) steer(*change);
      if (options_.should_stop && options_.should_stop() && !sim_.finished()) {
        outcome.status = RunStatus::stopped;
        break;
      }
    }
    wall_s_ = wall_before + elapsed();
    if (outcome.status == RunStatus::stopped) {
      write_checkpoint(checkpoint_path(), case_json_, contents());
    } else {
      // A failed step may have left values that are not finite: its state is not a snapshot.
      if (outcome.status == RunStatus::succeeded && snapshots_.back().step != sim_.steps()) {
        write_snapshot();
      }
      outcome.results_file =
          options_.results_file.empty() ? options_.directory / "results.h5" : options_.results_file;
    }
    outcome.wall_s = wall_s_;
    outcome.steps = sim_.steps();
    outcome.time_s = sim_.time();
    outcome.snapshots = snapshots_.size();
    outcome.particles = sim_.particles().size();
    outcome.totals = diagnostics_.totals();
    outcome.tally = sim_.tally();
    // A failed step may have left values that are not finite: viewers keep the last good frame.
    if (options_.on_frame && outcome.status != RunStatus::failed) publish_frame();
    if (outcome.status != RunStatus::stopped) {
      outcome.steady = analyse_steady_state(diagnostics_.series(), diagnostics_.residences());
      const output::Results results =
          results_of(sim_, diagnostics_, snapshots_, case_json_, outcome, options_.directory);
      output::write_results(outcome.results_file, results);
      output::write_text_atomically(options_.directory / "results.json",
                                    results_summary_json(results));
    }
    return outcome;
  }

 private:
  fs::path checkpoint_path() const { return options_.directory / "checkpoint.bin"; }

  void steer(const SteeringChange& change) {
    sim_.steer(change.next);
    case_json_ = write_case_json(change.next);
    snapshot_every_ = steps_per(change.next.output.snapshot_interval_s, change.next.time.dt_s);
    checkpoint_every_ = steps_per(change.next.output.checkpoint_interval_s, change.next.time.dt_s);
    append_steering_line(options_.directory / "steering.jsonl", sim_.steps(), sim_.time(),
                         change.patch, change.origin);
    // The checkpoint holds the case the run goes on with, so that a resume continues it.
    write_checkpoint(checkpoint_path(), case_json_, contents());
    if (options_.on_steered) options_.on_steered(sim_.steps(), sim_.time());
  }
  CheckpointContents contents() { return {sim_, diagnostics_, snapshots_, wall_s_}; }

  void publish_frame() {
    std::vector<double> scalars, matrices;
    const SeriesTable& table = diagnostics_.series();
    if (table.records() > 0) {
      for (const SeriesColumn& column : table.columns())
        scalars.push_back(column.values.back());
      for (const SeriesMatrix& matrix : table.matrices())
        matrices.insert(matrices.end(), matrix.values.end() - std::ssize(matrix.axis),
                        matrix.values.end());
    }
    options_.on_frame(frame_of(snapshot_of(sim_), scalars, matrices));
  }

  void write_snapshot() {
    const fs::path relative = fs::path("snapshots") / snapshot_name(snapshots_.size());
    const output::Snapshot snapshot = snapshot_of(sim_);
    output::write_snapshot(options_.directory / relative, snapshot);
    snapshots_.push_back({relative, snapshot.time_s, snapshot.step, snapshot.particles.id.size()});
    output::write_xdmf_indexes(options_.directory, snapshots_, snapshot);
  }

  RunOptions options_;
  std::string case_json_;
  Simulation sim_;
  DiagnosticsRecorder diagnostics_;
  std::optional<SeriesCsvFile> series_;
  std::vector<output::SnapshotEntry> snapshots_;
  std::int64_t snapshot_every_;
  std::int64_t checkpoint_every_;
  double wall_s_ = 0.0;
};

}  // namespace

std::string_view status_name(RunStatus status) {
  switch (status) {
    case RunStatus::succeeded:
      return "succeeded";
    case RunStatus::failed:
      return "failed";
    case RunStatus::stopped:
      return "stopped";
  }
  return "unknown";
}

RunOutcome run_case(const Case& c, const RunOptions& options) {
  RunDriver driver(c, options);
  return driver.run();
}

}  // namespace riser
