#include "sim/run/progress_file.hpp"

#include <nlohmann/json.hpp>

namespace riser {

std::string progress_file_text(const RunProgress& p) {
  return nlohmann::ordered_json{{"time_s", p.time_s}, {"end_s", p.end_s},
                                {"steps", p.steps},   {"total_steps", p.total_steps},
                                {"wall_s", p.wall_s}, {"start_steps", p.start_steps}}
             .dump() +
         "\n";
}

std::optional<RunProgress> read_progress_file(std::string_view text) {
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (!json.is_object()) return std::nullopt;
  RunProgress p;
  try {
    p.time_s = json.at("time_s").get<double>();
    p.end_s = json.at("end_s").get<double>();
    p.steps = json.at("steps").get<std::int64_t>();
    p.total_steps = json.at("total_steps").get<std::int64_t>();
    p.wall_s = json.at("wall_s").get<double>();
    p.start_steps = json.at("start_steps").get<std::int64_t>();
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  return p;
}

}  // namespace riser
