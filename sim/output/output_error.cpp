#include "sim/output/output_error.hpp"

namespace riser::output {
namespace {

std::string error_message(const std::filesystem::path& file, std::string_view object,
                          std::string_view problem) {
  std::string message = file.string();
  message += ": ";
  if (!object.empty()) {
    message += object;
    message += ": ";
  }
  message += problem;
  return message;
}

}  // namespace

OutputError::OutputError(const std::filesystem::path& file, std::string_view object,
                         std::string_view problem)
    : std::runtime_error(error_message(file, object, problem)), file_(file), object_(object) {}

}  // namespace riser::output
