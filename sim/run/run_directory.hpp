#pragma once

// The names of the files in a run directory that more than the run itself reads (the daemon
// lists and serves snapshots): the layout is in case_run.hpp.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace riser {

// The file name of snapshot number `index` in a run directory's snapshots/: snap_NNNNNN.h5.
std::string snapshot_name(std::size_t index);
bool is_snapshot_name(std::string_view name);
// The snapshot files of a run directory, oldest first; none when it has no snapshots/. Only
// regular files count: a symbolic link of a snapshot's name is not one the run wrote.
std::vector<std::filesystem::path> snapshot_files(const std::filesystem::path& directory);

}  // namespace riser
