#include "sim/case/case_error.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <numeric>

namespace riser {

std::string CaseError::to_string() const {
  return (pointer.empty() ? std::string("(document)") : pointer) + ": " + message;
}

namespace spec {

std::string pointer_token(std::string_view key) {
  std::string token;
  for (const char c : key) {
    if (c == '~') {
      token += "~0";
    } else if (c == '/') {
      token += "~1";
    } else {
      token += c;
    }
  }
  return token;
}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                          std::chars_format::general);
  return std::string(buffer.data(), end);
}

std::string range_text(const NumberRule& rule) {
  constexpr double unbounded = std::numeric_limits<double>::max();
  std::string text;
  if (rule.min == -unbounded && rule.max == unbounded) {
    text = "any finite number";
  } else if (rule.max == unbounded) {
    text = (rule.min_exclusive ? "> " : ">= ") + format_number(rule.min);
  } else if (rule.min == -unbounded) {
    text = (rule.max_exclusive ? "< " : "<= ") + format_number(rule.max);
  } else {
    text = std::string(rule.min_exclusive ? "(" : "[") + format_number(rule.min) + ", " +
           format_number(rule.max) + (rule.max_exclusive ? ")" : "]");
  }
  if (!rule.unit.empty() && rule.unit != "1") text += " " + std::string(rule.unit);
  return text;
}

std::string range_text(const IntegerRule& rule) {
  if (rule.max == std::numeric_limits<std::int64_t>::max()) {
    return "integer >= " + std::to_string(rule.min);
  }
  return "integer in [" + std::to_string(rule.min) + ", " + std::to_string(rule.max) + "]";
}

std::string in_quotes(std::string_view text) {
  return "\"" + std::string(text) + "\"";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string_view nearest_name(std::string_view name, std::span<const std::string_view> candidates) {
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string_view candidate : candidates) {
    // One name inside the other ("gravity" in "gravity_m_s2") is the likeliest intent.
    const bool contained = !name.empty() && (candidate.find(name) != std::string_view::npos ||
                                             name.find(candidate) != std::string_view::npos);
    const std::size_t distance = contained ? 1 : edit_distance(name, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

}  // namespace spec
}  // namespace riser
