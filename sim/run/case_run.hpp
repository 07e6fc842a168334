#pragma once

// One run of a case from start (or from its last checkpoint) to its end, with the files of
// docs/design.md section 4.2 in its directory:
//   snapshots/snap_NNNNNN.h5   one closed, self-contained HDF5 file per snapshot
//   gas.xdmf, particles.xdmf   XDMF2 indexes over the snapshots, rewritten after each one
//   series.csv                 the scalar diagnostic series, a line per record
//   checkpoint.bin             the complete state at the last checkpoint
//   results.h5                 (or --out) series, snapshot list and the resolved case, at the end
//   results.json               what a browser shows of results.h5 (sim/run/results_summary.hpp)
//   steering.jsonl             the changes the run has taken (steered or scheduled), a JSON line
//                              each, in order (sim/case/case_schedule.hpp)
// The CLI and the daemon drive it the same way; control (stop requests) takes effect at step
// boundaries, progress is reported through a callback.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/diagnostics/diagnostics.hpp"
#include "sim/diagnostics/steady_state.hpp"
#include "sim/run/frame.hpp"

namespace riser {

struct RunProgress {
  double time_s = 0.0;
  double end_s = 0.0;
  std::int64_t steps = 0;
  std::int64_t total_steps = 0;
  double wall_s = 0.0;                  // of this process's part of the run
  std::int64_t start_steps = 0;         // steps done before this process's part (a resumed run)
  const SeriesTable* series = nullptr;  // the recorded series; valid during the callback only
};

// A change steered into a running case (case_steering.hpp): a merge patch of its steerable
// members, which the run takes at a step boundary and records in its case's schedule.
struct SteeringChange {
  std::string patch;   // the RFC 7396 merge patch, as JSON text
  std::string origin;  // who asked for it, for the log
};

// What became of a change: taken at a step, with the run's case (its schedule grown by the
// change) as write_case_json gives it; or refused, saying why. A scheduled change that a run
// resumed after its step could only take late is reported too (live false), with its step moved
// to the step it was taken at.
struct SteeringTaken {
  bool live = true;   // a change of take_steering's, rather than one of the schedule
  std::string error;  // empty when taken
  std::int64_t step = 0;
  double time_s = 0.0;
  std::string case_json;
};

struct RunOptions {
  std::filesystem::path directory;
  std::filesystem::path results_file;  // empty: <directory>/results.h5
  bool resume = false;                 // continue from <directory>/checkpoint.bin
  int threads = 1;  // the stages' threads (Simulation); the results are the same for any count
  std::function<void(const RunProgress&)> on_progress;  // after every step
  std::function<bool()> should_stop;                    // checked after every step
  // Frames for viewers: frame_due is asked after every step, and on_frame then gets the frame
  // of the state; on_frame also gets the last state when the run ends or stops.
  std::function<bool()> frame_due;
  std::function<void(Frame)> on_frame;
  // Steering: asked before the first step and after every step; a change it gives is taken from
  // the next step on, and on_steered hears of it (before the checkpoint that holds it is written,
  // so that whoever keeps the run's case has it first).
  std::function<std::optional<SteeringChange>()> take_steering;
  std::function<void(const SteeringTaken&)> on_steered;
};

enum class RunStatus { succeeded, failed, stopped };

struct RunOutcome {
  RunStatus status = RunStatus::succeeded;
  std::string reason;  // why a run failed
  double wall_s = 0.0;
  std::int64_t steps = 0;
  double time_s = 0.0;
  std::size_t snapshots = 0;
  std::size_t particles = 0;
  RunTotals totals;
  ParticleTally tally;
  SteadyState steady;  // of the series as they stand at the end
  std::filesystem::path results_file;
};

std::string_view status_name(RunStatus status);

// Runs the case. A SimulationError ends the run as failed (results.h5 is still written, with the
// reason); a stop request writes a checkpoint and returns stopped. Output errors throw.
RunOutcome run_case(const Case& c, const RunOptions& options);

}  // namespace riser
