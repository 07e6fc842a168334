#pragma once

// checkpoint.bin: a header (magic, layout version, the resolved case), then the binary image of
// the simulation, its diagnostics and the run's snapshot list. Written atomically.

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

void write_checkpoint(const std::filesystem::path& file, const std::string& case_json,
                      const CheckpointContents& contents);

// Restores what write_checkpoint saved; throws std::runtime_error naming the file when it is
// not a checkpoint, was written by another layout version, or belongs to another case.
void read_checkpoint(const std::filesystem::path& file, const std::string& case_json,
                     const CheckpointContents& contents);

}  // namespace riser
