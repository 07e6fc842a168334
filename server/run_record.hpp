#pragma once

// A run as the daemon shows it: its state, progress, latest series values and where its files
// are (RunRecord), shared by the run manager, which keeps it, the frame slot, which publishes it
// to viewers with the frames, and the API, which writes it as JSON.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server/run_state.hpp"

namespace riser::server {

struct RunProgressView {
  double time_s = 0.0;
  double end_s = 0.0;
  std::int64_t steps = 0;
  std::int64_t total_steps = 0;
  double wall_s = 0.0;       // over every part of the run
  double steps_per_s = 0.0;  // of the current (or last) part
  double sim_s_per_wall_s = 0.0;
  std::optional<double> eta_s;  // while running, from the current speed
};

struct SeriesValue {
  std::string name, unit;
  double value = 0.0;
};

// A matrix series as a viewer needs it to read a frame's matrices section: its row length is
// the axis length.
struct SeriesMatrixInfo {
  std::string name, unit, axis_name, axis_unit;
  std::vector<double> axis;  // bin centres
};

struct RunRecord {
  std::string id;
  RunState state = RunState::queued;
  std::string reason;  // why a run failed
  std::string case_name;
  RunProgressView progress;
  std::vector<SeriesValue> latest;  // the last record of the scalar series
  // The matrix series, once the first record is made; fixed from then on, so every status
  // shares one copy.
  std::shared_ptr<const std::vector<SeriesMatrixInfo>> matrices;
  std::filesystem::path directory;
  double created_s = 0.0;     // Unix time
  std::string case_json;      // the resolved case, its schedule grown by the changes steered in
  std::string steering_etag;  // the ETag of its steering state (RunManager::steer)
  std::string study_id;       // the study the run belongs to; empty for a run of its own
};

}  // namespace riser::server
