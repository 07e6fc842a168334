#pragma once

// checkpoint.bin: a header (magic, layout version, the run's case with its schedule, how many of
// the schedule's changes the run had taken and at which step), then the binary image of the
// simulation, its diagnostics and the run's snapshot list. Written atomically.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/output/snapshot.hpp"

namespace riser {

class BinaryReader;
class BinaryWriter;
class DiagnosticsRecorder;
class Simulation;

struct CheckpointContents {
  Simulation& simulation;
  DiagnosticsRecorder& diagnostics;
  std::vector<output::SnapshotEntry>& snapshots;
  double& wall_s;
};

struct CheckpointHead {
  std::string case_json;  // write_case_json of the run's case, with its schedule
  std::size_t changes_taken = 0;
  std::int64_t step = 0;
};

void write_checkpoint(const std::filesystem::path& file, const CheckpointHead& head,
                      const CheckpointContents& contents);

// The header alone: what a run needs to set up the case in force before it restores the rest.
// Throws std::runtime_error naming the file when it is not a checkpoint or was written by
// another layout version.
CheckpointHead read_checkpoint_head(const std::filesystem::path& file);

// Restores what write_checkpoint saved; throws std::runtime_error naming the file when it is
// not a checkpoint or was written by another layout version.
void read_checkpoint(const std::filesystem::path& file, const CheckpointContents& contents);

}  // namespace riser
