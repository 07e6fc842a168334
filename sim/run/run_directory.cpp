#include "sim/run/run_directory.hpp"

#include <algorithm>
#include <cstdio>

namespace riser {

namespace fs = std::filesystem;

std::string snapshot_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "snap_%06zu.h5", index);
  return name;
}

bool is_snapshot_name(std::string_view name) {
  constexpr std::string_view prefix = "snap_", suffix = ".h5";
  if (name.size() != prefix.size() + 6 + suffix.size() || !name.starts_with(prefix) ||
      !name.ends_with(suffix))
    return false;
  const std::string_view digits = name.substr(prefix.size(), 6);
  return std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::vector<fs::path> snapshot_files(const fs::path& directory) {
  std::vector<fs::path> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory / "snapshots", error)) {
    if (is_snapshot_name(entry.path().filename().string()) &&
        fs::is_regular_file(entry.symlink_status()))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace riser
