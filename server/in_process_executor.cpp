#include "server/in_process_executor.hpp"

#include <vector>

#include "sim/output/snapshot.hpp"
#include "sim/run/run_directory.hpp"

namespace riser::server {

RunOutcome InProcessExecutor::run(const Case& c, const RunOptions& options) {
  return run_case(c, options);
}

std::optional<Frame> InProcessExecutor::last_frame(const std::filesystem::path& directory) {
  return last_snapshot_frame(directory);
}

std::optional<Frame> last_snapshot_frame(const std::filesystem::path& directory) {
  const std::vector<std::filesystem::path> files = snapshot_files(directory);
  if (files.empty()) return std::nullopt;
  try {
    return frame_of(output::read_snapshot(files.back()), {});
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace riser::server
