#pragma once

// How the run manager has a run carried out and reads back the last frame of one that has ended.
// riserd runs cases in its own process (in_process_executor.hpp) or as Slurm jobs
// (slurm_executor.hpp); the manager itself knows only this interface, so that it and the API can be
// built and exercised without the simulation (the router fuzz target in fuzz/ does).

#include <filesystem>
#include <optional>

#include "sim/case/case.hpp"
#include "sim/run/case_run.hpp"
#include "sim/run/frame.hpp"

namespace riser::server {

class RunExecutor {
 public:
  virtual ~RunExecutor() = default;
  // Runs the case into options.directory, with control and progress as RunOptions says. May be
  // called from several worker threads at once, for different runs.
  virtual RunOutcome run(const Case& c, const RunOptions& options) = 0;
  // The frame of the last snapshot in a run directory; none when it has none or it is unreadable.
  virtual std::optional<Frame> last_frame(const std::filesystem::path& directory) = 0;
  // Whether a run goes on without the daemon (a Slurm job): then the daemon's shutdown does not
  // ask runs to stop; it calls detach(), and run() returns stopped at once, leaving the run to
  // go on, and finds it again when called for the same directory after the next start.
  virtual bool outlives_daemon() const { return false; }
  virtual void detach() {}
};

}  // namespace riser::server
