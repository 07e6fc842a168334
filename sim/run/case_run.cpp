#include "sim/run/case_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "sim/case/case_json.hpp"
#include "sim/case/case_schedule.hpp"
#include "sim/case/case_steering.hpp"
#include "sim/core/simulation_error.hpp"
#include "sim/core/stage_timer.hpp"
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

// steering.jsonl: the changes taken so far, a line each (step, time, patch, origin).
std::string steering_log(const Case& c, std::size_t taken) {
  std::string log;
  for (std::size_t k = 0; k < taken && k < c.schedule.changes.size(); ++k) {
    const ScheduledChange& change = c.schedule.changes[k];
    nlohmann::json line = {{"step", change.step},
                           {"patch", nlohmann::json::parse(change.patch_json)},
                           {"origin", change.origin}};
    line["time_s"] = change.time_s ? nlohmann::json(*change.time_s) : nlohmann::json(nullptr);
    log += line.dump() + "\n";
  }
  return log;
}

// The state a run starts from: the case in force at the checkpoint's step when it resumes, else
// the case without any of its schedule, which the first step boundary then takes as it takes
// every later one. The given case must continue the checkpoint's, or the checkpoint's continue
// the given one (changes whose record in the caller's copy of the case failed): then the run
// goes on with the checkpoint's, and says so at its first step boundary.
struct StartingPoint {
  Case run_case;
  Case in_force;
  std::size_t changes_taken = 0;
  bool case_from_checkpoint = false;
};

StartingPoint starting_point(const Case& c, const fs::path& checkpoint, bool resume) {
  if (!resume || !fs::exists(checkpoint)) return {c, case_in_force(c, 0, -1)};
  const CheckpointHead head = read_checkpoint_head(checkpoint);
  const std::string given = write_case_json(c);
  if (continues_case(head.case_json, given))
    return {c, case_in_force(c, head.changes_taken, head.step), head.changes_taken};
  CaseParseResult saved = parse_case(head.case_json);
  if (!saved.ok() || !continues_case(given, head.case_json))
    throw std::runtime_error("checkpoint " + checkpoint.string() +
                             ": it belongs to another case (the resolved cases differ)");
  Case in_force = case_in_force(*saved.value, head.changes_taken, head.step);
  return {std::move(*saved.value), std::move(in_force), head.changes_taken, true};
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
                           const std::string& case_json, const std::string& log,
                           const RunOutcome& outcome, const fs::path& run_dir) {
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
  if (!log.empty()) results.text_attributes.emplace_back("steering", log);
  add_steady_state(outcome.steady, diagnostics.residences(), results);
  add_time_means(sim, diagnostics, outcome.steady, run_dir, results);
  return results;
}

class RunDriver {
 public:
  RunDriver(const Case& c, const RunOptions& options)
      : options_(options),
        start_(starting_point(c, checkpoint_path(), options.resume)),
        case_(start_.run_case),
        case_json_(write_case_json(case_)),
        taken_(start_.changes_taken),
        changed_json_(changed_case_json(case_, taken_)),
        sim_(start_.in_force, options.threads),
        diagnostics_(sim_) {
    set_intervals();
    fs::create_directories(options_.directory / "snapshots");
    if (options_.resume && fs::exists(checkpoint_path())) {
      read_checkpoint(checkpoint_path(), contents());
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
    steer_if_due();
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
        if (sim_.steps() % checkpoint_every_ == 0)
          write_checkpoint(checkpoint_path(), head(), contents());
      }
      diagnostics_.add_observers_time(observers_s);
      if (options_.on_progress) {
        options_.on_progress({sim_.time(), sim_.spec().time.end_s, sim_.steps(), sim_.total_steps(),
                              elapsed(), start_steps, &diagnostics_.series()});
      }
      if (options_.on_frame && options_.frame_due && options_.frame_due()) publish_frame();
      steer_if_due();
      if (options_.should_stop && options_.should_stop() && !sim_.finished()) {
        outcome.status = RunStatus::stopped;
        break;
      }
    }
    wall_s_ = wall_before + elapsed();
    if (outcome.status == RunStatus::stopped) {
      write_checkpoint(checkpoint_path(), head(), contents());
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
          results_of(sim_, diagnostics_, snapshots_, case_json_, steering_log(case_, taken_),
                     outcome, options_.directory);
      output::write_results(outcome.results_file, results);
      output::write_text_atomically(options_.directory / "results.json",
                                    results_summary_json(results));
    }
    return outcome;
  }

 private:
  fs::path checkpoint_path() const { return options_.directory / "checkpoint.bin"; }

  CheckpointHead head() const { return {case_json_, taken_, sim_.steps()}; }

  void set_intervals() {
    const Case& c = sim_.spec();
    snapshot_every_ = steps_per(c.output.snapshot_interval_s, c.time.dt_s);
    checkpoint_every_ = steps_per(c.output.checkpoint_interval_s, c.time.dt_s);
  }

  // At a step boundary: takes the schedule's changes due (late ones, of a run resumed past their
  // step, at this step, saying so), a live change if there is one, and the ramps' new values.
  void steer_if_due() {
    const std::int64_t step = sim_.steps();
    std::vector<ScheduledChange>& changes = case_.schedule.changes;
    bool taken_any = false;
    std::optional<SteeringTaken> late;
    if (std::exchange(start_.case_from_checkpoint, false))
      late = SteeringTaken{.live = false, .step = step, .time_s = sim_.time()};
    for (; taken_ < changes.size() && changes[taken_].step <= step; ++taken_) {
      taken_any = true;
      changed_json_ = merge_patch(changed_json_, changes[taken_].patch_json);
      if (changes[taken_].step == step) continue;
      changes[taken_].step = step;
      changes[taken_].time_s = sim_.time();
      late = SteeringTaken{.live = false, .step = step, .time_s = sim_.time()};
    }
    std::optional<SteeringTaken> live = take_live_change(step);
    if (live && live->error.empty()) taken_any = true;
    if (taken_any || ramp_sample_due(case_, step)) {
      sim_.steer(case_in_force_from(changed_json_, case_, step));
      set_intervals();
    }
    if (taken_any || late) {
      case_json_ = write_case_json(case_);
      output::write_text_atomically(options_.directory / "steering.jsonl",
                                    steering_log(case_, taken_));
    }
    for (std::optional<SteeringTaken>* taken : {&late, &live}) {
      if (!*taken) continue;
      if ((*taken)->error.empty()) (*taken)->case_json = case_json_;
      if (options_.on_steered) options_.on_steered(**taken);
    }
    // The checkpoint holds what was steered in, so that a resume continues with it.
    if (late || (live && live->error.empty()))
      write_checkpoint(checkpoint_path(), head(), contents());
  }

  // The change take_steering gives, if any, put into the schedule before the changes still to
  // come when change_errors finds nothing against the changes taken so far.
  std::optional<SteeringTaken> take_live_change(std::int64_t step) {
    if (!options_.take_steering) return std::nullopt;
    std::optional<SteeringChange> change = options_.take_steering();
    if (!change) return std::nullopt;
    SteeringTaken taken{.live = true, .step = step, .time_s = sim_.time()};
    const std::vector<CaseError> problems = change_errors(changed_json_, case_, change->patch, {});
    if (!problems.empty()) {
      taken.error = problems.front().to_string();
      return taken;
    }
    case_.schedule.changes.insert(
        case_.schedule.changes.begin() + static_cast<std::ptrdiff_t>(taken_),
        ScheduledChange{step, sim_.time(), change->patch, change->origin});
    changed_json_ = merge_patch(changed_json_, change->patch);
    ++taken_;
    return taken;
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
  StartingPoint start_;
  Case case_;  // the run's case, its schedule grown by the changes steered in
  std::string case_json_;
  std::size_t taken_;         // of case_.schedule.changes
  std::string changed_json_;  // changed_case_json(case_, taken_), kept as changes are taken
  Simulation sim_;
  DiagnosticsRecorder diagnostics_;
  std::optional<SeriesCsvFile> series_;
  std::vector<output::SnapshotEntry> snapshots_;
  std::int64_t snapshot_every_ = 1;
  std::int64_t checkpoint_every_ = 1;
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
