#include "sim/output/value_checks.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "sim/output/output_error.hpp"

namespace riser::output {

std::optional<std::size_t> first_non_finite(std::span<const double> values) {
  const auto found = std::find_if(values.begin(), values.end(),
                                  [](double value) { return !std::isfinite(value); });
  if (found == values.end()) return std::nullopt;
  return static_cast<std::size_t>(found - values.begin());
}

void require_finite(const std::filesystem::path& file, std::string_view object,
                    std::span<const double> values) {
  if (const auto index = first_non_finite(values)) {
    throw OutputError(file, object,
                      "element " + std::to_string(*index) + " is " + number_text(values[*index]) +
                          "; results hold finite numbers only");
  }
}

void require_name(const std::filesystem::path& file, std::string_view what, std::string_view name) {
  const bool allowed = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
  if (!allowed) {
    throw OutputError(file, "",
                      std::string(what) + " name \"" + std::string(name) +
                          "\" must be one or more ASCII letters, digits and underscores");
  }
}

void require_unit(const std::filesystem::path& file, std::string_view object,
                  std::string_view unit) {
  if (unit.empty()) throw OutputError(file, object, "needs a unit (\"1\" if dimensionless)");
}

void require_size(const std::filesystem::path& file, std::string_view object, std::size_t count,
                  std::size_t expected) {
  if (count != expected) {
    throw OutputError(file, object,
                      "has " + std::to_string(count) + " values where " + std::to_string(expected) +
                          " are expected");
  }
}

std::string number_text(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace riser::output
