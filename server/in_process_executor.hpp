#pragma once

// Runs cases on the calling worker thread with sim/run's run_case, and reads a run's last
// snapshot with sim/output: how riserd's --workers threads carry out runs.

#include <memory>

#include "server/run_executor.hpp"

namespace riser::server {

class InProcessExecutor final : public BlockingRunExecutor {
 public:
  RunOutcome run(const Case& c, const RunOptions& options) override;
  std::optional<Frame> last_frame(const std::filesystem::path& directory) override;
};

// The frame of the last snapshot in a run directory; none when it has none or it is unreadable.
std::optional<Frame> last_snapshot_frame(const std::filesystem::path& directory);

inline std::shared_ptr<RunExecutor> in_process_executor() {
  return std::make_shared<InProcessExecutor>();
}

}  // namespace riser::server
