#pragma once

// How the run manager has a run carried out and reads back the last frame of one that has ended.
// riserd runs cases in its own process (in_process_executor.hpp) or as Slurm jobs
// (slurm_executor.hpp); the manager itself knows only this interface, so that it and the API can be
// built and exercised without the simulation (the router fuzz target in fuzz/ does).

#include <filesystem>
#include <functional>
#include <optional>

#include "sim/case/case.hpp"
#include "sim/run/case_run.hpp"
#include "sim/run/frame.hpp"

namespace riser::server {

class RunExecutor {
 public:
  using Ended = std::function<void(RunOutcome)>;

  virtual ~RunExecutor() = default;
  // Carries the case out into options.directory, with control and progress as RunOptions says,
  // and calls `ended` once with how it ended. An executor that computes the run here does so
  // before it returns (BlockingRunExecutor); one that hands it to a scheduler (a Slurm job)
  // returns once the run is handed over and calls `ended` later from a thread of its own. A
  // throw means the run was not started, and `ended` is not called. May be called from several
  // worker threads at once, for different runs.
  virtual void start(const Case& c, RunOptions options, Ended ended) = 0;
  // The frame of the last snapshot in a run directory; none when it has none or it is unreadable.
  virtual std::optional<Frame> last_frame(const std::filesystem::path& directory) = 0;
  // Whether a run goes on without the daemon (a Slurm job): then the daemon's shutdown does not
  // ask runs to stop; it calls detach(), and every run handed over ends as stopped within a
  // poll, left to go on, and is found again when started for the same directory after the next
  // start.
  virtual bool outlives_daemon() const { return false; }
  // Whether a run that computes takes RunOptions::take_steering's changes (in this process);
  // when not, runs are steered only while queued or paused.
  virtual bool steers_running_runs() const { return true; }
  virtual void detach() {}
};

// An executor that computes each run on the worker thread that starts it.
class BlockingRunExecutor : public RunExecutor {
 public:
  void start(const Case& c, RunOptions options, Ended ended) final { ended(run(c, options)); }
  virtual RunOutcome run(const Case& c, const RunOptions& options) = 0;
};

}  // namespace riser::server
