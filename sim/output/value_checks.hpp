#pragma once

// Internal to riser_output: checks that the writers make before they create a file, so that
// bad data throws OutputError and leaves no file behind.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace riser::output {

// The index of the first NaN or infinity in `values`, if there is one.
std::optional<std::size_t> first_non_finite(std::span<const double> values);

// Throws OutputError naming `object` and the element if a value is not finite: a result file
// never holds NaN.
void require_finite(const std::filesystem::path& file, std::string_view object,
                    std::span<const double> values);

// Names that become HDF5 link names and XDMF attribute names: one or more ASCII letters,
// digits and underscores, so that they need no escaping anywhere.
void require_name(const std::filesystem::path& file, std::string_view what, std::string_view name);

// Every dataset of a physical quantity states its unit, "1" if it is dimensionless.
void require_unit(const std::filesystem::path& file, std::string_view object,
                  std::string_view unit);

// Throws OutputError unless `count` equals `expected`.
void require_size(const std::filesystem::path& file, std::string_view object, std::size_t count,
                  std::size_t expected);

// The shortest text that reads back as the same double ("0.1", "1e-05", "nan").
std::string number_text(double value);

}  // namespace riser::output
