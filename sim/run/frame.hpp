#pragma once

// What a viewer sees of a run at one step, and its binary encoding for the WebSocket stream
// (docs/design.md section 3.3; the layout is documented in docs/api.md, "Stream frames").
//
// A frame on the wire, little-endian, every section starting on an 8-byte boundary so that a
// browser can view it as a typed array without copying:
//   header (48 bytes): char[4] "RSF1", u32 section count, u64 sequence, i64 step, f64 time (s),
//                      u32 particle count, u32 nx, u32 ny (0 without gas), u32 zero
//   section table:     per section 24 bytes: u32 kind, u32 element type, u32 byte offset,
//                      u32 element count, f32 offset, f32 scale (value = offset + scale * stored)
//   sections:          the arrays, in table order
// A frame is built once per publication from the run's state and encoded once per distinct
// request (fields, encoding) by whoever shares it.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/output/snapshot.hpp"

namespace riser {

enum class FrameSection : std::uint32_t {
  position = 1,           // x y per particle (m)
  species = 2,            // u8, species index per particle
  speed = 3,              // |v| per particle (m/s)
  porosity = 4,           // per cell, row-major from the lower left (1)
  gas_velocity = 5,       // per cell, x y interleaved, at cell centres (m/s)
  pressure = 6,           // per cell (Pa)
  scalars = 7,            // f64, the latest record of the scalar series (names in the hello)
  matrices = 8,           // f64, the latest row of each matrix series, one after another (hello)
  vertical_velocity = 9,  // v_y per particle (m/s)
};
inline constexpr std::array<FrameSection, 9> kFrameSections = {
    FrameSection::position, FrameSection::species,      FrameSection::speed,
    FrameSection::porosity, FrameSection::gas_velocity, FrameSection::pressure,
    FrameSection::scalars,  FrameSection::matrices,     FrameSection::vertical_velocity};

enum class FrameElement : std::uint32_t { f32 = 1, u16 = 2, u8 = 3, f64 = 4 };

std::string_view section_name(FrameSection section);
std::optional<FrameSection> section_named(std::string_view name);

inline constexpr std::size_t kFrameHeaderBytes = 48;
inline constexpr std::size_t kFrameSectionEntryBytes = 24;

struct Frame {
  std::uint64_t sequence = 0;  // numbered by the publisher, from 1
  std::int64_t step = 0;
  double time_s = 0.0;
  std::vector<float> position;  // 2 per particle
  std::vector<std::uint8_t> species;
  std::vector<float> speed;
  std::vector<float> vertical_velocity;
  std::int32_t nx = 0, ny = 0;                          // 0 without gas
  std::vector<float> porosity, gas_velocity, pressure;  // empty when the case does not output them
  std::vector<double> scalars;
  std::vector<double> matrices;  // the rows of the matrix series in their order, concatenated

  std::size_t particle_count() const { return species.size(); }
  std::size_t cell_count() const {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  }
};

// The frame of a snapshot, with the latest values of the scalar series and the latest rows of the
// matrix series (either may be empty).
Frame frame_of(const output::Snapshot& snapshot, std::span<const double> scalars,
               std::span<const double> matrices = {});

// What one viewer asked for: the sections, and whether the f32 sections (positions, speeds,
// vertical velocities and cell fields) are quantised to u16 over their range, which halves a
// frame.
struct FrameRequest {
  std::vector<FrameSection> sections{kFrameSections.begin(), kFrameSections.end()};
  bool quantise = false;

  // A key that two requests share exactly when they encode the same bytes.
  std::string key() const;
};

// The frame's bytes on the wire. Sections the frame does not have are left out of the table.
std::string encode_frame(const Frame& frame, const FrameRequest& request);

// Reads bytes that encode_frame wrote, back into a frame (quantised sections come back within
// half a step of their scale); for tests and clients. Throws std::invalid_argument on a malformed
// frame.
Frame decode_frame(std::string_view bytes);

}  // namespace riser
