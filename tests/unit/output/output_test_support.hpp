#pragma once

// Helpers for the tests of riser_output: a temporary directory per test (TempDir) and snapshots
// whose values exercise exact round trips (negative zero, subnormals, values with long mantissas).

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "sim/output/snapshot.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::output::test {

using riser::test::TempDir;

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream stream(file);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

// The bit patterns, so that EXPECT_EQ tells -0.0 from 0.0.
inline std::vector<std::uint64_t> bits(const std::vector<double>& values) {
  std::vector<std::uint64_t> result;
  for (double value : values)
    result.push_back(std::bit_cast<std::uint64_t>(value));
  return result;
}

// A value for element k that needs all 64 bits to round-trip.
inline double awkward_value(std::size_t k) {
  switch (k % 4) {
    case 0:
      return -0.0;
    case 1:
      return std::numeric_limits<double>::denorm_min() * static_cast<double>(k);
    case 2:
      return 0.1 * static_cast<double>(k) + 1.0 / 3.0;
    default:
      return -1e300 / static_cast<double>(k);
  }
}

inline std::vector<double> awkward_values(std::size_t count, std::size_t offset = 0) {
  std::vector<double> values(count);
  for (std::size_t k = 0; k < count; ++k)
    values[k] = awkward_value(k + offset);
  return values;
}

inline ParticleData sample_particles(std::size_t count) {
  ParticleData particles;
  for (std::size_t p = 0; p < count; ++p) {
    particles.id.push_back(1'000'000'000'000ULL + 3 * p);
    particles.species.push_back(static_cast<std::uint8_t>(p % 2));
    particles.origin.push_back(static_cast<std::uint8_t>(p % 3 == 0 ? 1 : 0));
  }
  particles.x = awkward_values(count, 1);
  particles.y = awkward_values(count, 2);
  particles.vx = awkward_values(count, 3);
  particles.vy = awkward_values(count, 4);
  particles.spin = awkward_values(count, 5);
  particles.diameter = awkward_values(count, 6);
  return particles;
}

// A snapshot of nx x ny cells with the four fields of a run and `particle_count` particles.
inline Snapshot sample_snapshot(std::int32_t nx, std::int32_t ny, std::size_t particle_count) {
  Snapshot snapshot;
  snapshot.step = 1234567890123;
  snapshot.time_s = 0.1 + 0.2;
  snapshot.domain_width_m = 0.07;
  snapshot.domain_height_m = 0.378;
  snapshot.grid = GridInfo{.nx = nx, .ny = ny, .width_m = 0.07, .height_m = 0.378};
  const auto cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  snapshot.fields = {
      {.name = "porosity", .unit = "1", .components = 1, .values = awkward_values(cells, 0)},
      {.name = "gas_velocity",
       .unit = "m/s",
       .components = 2,
       .values = awkward_values(2 * cells, 1)},
      {.name = "pressure", .unit = "Pa", .components = 1, .values = awkward_values(cells, 2)},
      {.name = "momentum_source",
       .unit = "N/m^3",
       .components = 2,
       .values = awkward_values(2 * cells, 3)},
  };
  snapshot.particles = sample_particles(particle_count);
  snapshot.species_names = {"sand", "alumina \xce\xb1"};  // UTF-8 survives
  return snapshot;
}

}  // namespace riser::output::test
