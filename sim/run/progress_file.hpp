#pragma once

// progress.json: how far a run has come, as `riser run --progress-file` keeps it up to date for
// a reader in another process (riserd's Slurm executor follows a job's run this way):
//   {"time_s": ..., "end_s": ..., "steps": ..., "total_steps": ..., "wall_s": ...,
//    "start_steps": ...}
// every number written to read back exactly.

#include <optional>
#include <string>
#include <string_view>

#include "sim/run/case_run.hpp"

namespace riser {

std::string progress_file_text(const RunProgress& progress);
// The progress a progress.json holds (its series is null); none when the text is not one.
std::optional<RunProgress> read_progress_file(std::string_view text);

}  // namespace riser
