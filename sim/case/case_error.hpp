#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sim/case/field_visitor.hpp"

namespace riser {

// One problem with a case, located by the RFC 6901 JSON pointer of the offending value ("" is
// the whole document).
struct CaseError {
  std::string pointer;
  std::string message;

  std::string to_string() const;  // "pointer: message", with "(document)" for ""
};

// Limits that a deployment sets on cases, so that one case cannot exhaust memory or time.
struct CaseLimits {
  std::int64_t max_cells = 4'000'000;
  std::int64_t max_particles = 2'000'000;
  double max_end_time_s = 1e4;
  std::int64_t max_steps = 100'000'000;
  std::int64_t max_snapshots = 10'000;  // snapshots, and checkpoints, over one run
};

namespace spec {

std::string pointer_token(std::string_view key);  // escapes '~' and '/' (RFC 6901)
std::string format_number(double value);          // shortest text that reads back exactly
std::string range_text(const NumberRule& rule);   // e.g. "(0, 100] m"
std::string range_text(const IntegerRule& rule);  // e.g. "integer in [1, 1048576]"
std::string in_quotes(std::string_view text);

// The candidate closest to `name` by edit distance, where one name containing the other counts
// as distance 1; the first of equals; empty if there are no candidates.
std::string_view nearest_name(std::string_view name, std::span<const std::string_view> candidates);
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace spec
}  // namespace riser
