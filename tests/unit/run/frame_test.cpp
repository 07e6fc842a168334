// The stream frame (sim/run/frame.cpp): the layout of docs/design.md section 3.3 (little-endian,
// sections 8-byte aligned), exact round trips of float32 sections, quantised fields within half
// a quantisation step, the requested sections only, and a frame of a real run that matches its
// final snapshot.

#include "sim/run/frame.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "sim/run/case_run.hpp"
#include "sim/run/run_directory.hpp"
#include "tests/support/scene.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser {
namespace {

Frame sample_frame() {
  Frame frame;
  frame.sequence = 7;
  frame.step = 1234;
  frame.time_s = 0.0617;
  frame.position = {0.01f, 0.02f, 0.03f, 0.5f, 0.07f, 1.1f};
  frame.species = {0, 1, 1};
  frame.speed = {0.5f, 1.25f, 3.0f};
  frame.vertical_velocity = {-0.4f, 1.25f, 2.9f};
  frame.nx = 2;
  frame.ny = 3;
  frame.porosity = {1.0f, 0.95f, 0.6f, 0.71f, 0.99f, 1.0f};
  frame.gas_velocity = {0, 5, 0.1f, 5.2f, -0.3f, 4.9f, 0, 5, 0.2f, 5.1f, 0, 4.8f};
  frame.pressure = {300, 250, 200, 150, 100, 50};
  frame.scalars = {12.0, 0.25};
  frame.matrices = {0, 2, 1, 0, 3, 0, 0};
  return frame;
}

TEST(Frame, HeaderAndSectionsFollowTheLayout) {
  const std::string bytes = encode_frame(sample_frame(), {});
  ASSERT_EQ(bytes.substr(0, 4), "RSF1");
  std::uint32_t sections = 0, particles = 0, nx = 0, ny = 0;
  std::memcpy(&sections, bytes.data() + 4, 4);
  std::memcpy(&particles, bytes.data() + 32, 4);
  std::memcpy(&nx, bytes.data() + 36, 4);
  std::memcpy(&ny, bytes.data() + 40, 4);
  EXPECT_EQ(sections, kFrameSections.size());
  EXPECT_EQ(particles, 3u);
  EXPECT_EQ(nx, 2u);
  EXPECT_EQ(ny, 3u);
  for (std::uint32_t k = 0; k < sections; ++k) {
    std::uint32_t offset = 0;
    std::memcpy(&offset, bytes.data() + kFrameHeaderBytes + k * kFrameSectionEntryBytes + 8, 4);
    EXPECT_EQ(offset % 8, 0u) << "section " << k;
  }
  EXPECT_EQ(bytes.size() % 8, 0u);
}

TEST(Frame, Float32SectionsRoundTripExactly) {
  const Frame frame = sample_frame();
  const Frame back = decode_frame(encode_frame(frame, {}));
  EXPECT_EQ(back.sequence, frame.sequence);
  EXPECT_EQ(back.step, frame.step);
  EXPECT_EQ(back.time_s, frame.time_s);
  EXPECT_EQ(back.position, frame.position);
  EXPECT_EQ(back.species, frame.species);
  EXPECT_EQ(back.speed, frame.speed);
  EXPECT_EQ(back.vertical_velocity, frame.vertical_velocity);
  EXPECT_EQ(back.nx, frame.nx);
  EXPECT_EQ(back.ny, frame.ny);
  EXPECT_EQ(back.porosity, frame.porosity);
  EXPECT_EQ(back.gas_velocity, frame.gas_velocity);
  EXPECT_EQ(back.pressure, frame.pressure);
  EXPECT_EQ(back.scalars, frame.scalars);
  EXPECT_EQ(back.matrices, frame.matrices);
}

TEST(Frame, QuantisedSectionsAreWithinHalfAStep) {
  const Frame frame = sample_frame();
  FrameRequest request;
  request.quantise = true;
  const std::string bytes = encode_frame(frame, request);
  EXPECT_LT(bytes.size(), encode_frame(frame, {}).size());
  const Frame back = decode_frame(bytes);
  const auto check = [](const std::vector<float>& original, const std::vector<float>& decoded) {
    ASSERT_EQ(original.size(), decoded.size());
    const auto [low, high] = std::minmax_element(original.begin(), original.end());
    const float step = (*high - *low) / 65535.0f;
    for (std::size_t k = 0; k < original.size(); ++k)
      EXPECT_NEAR(decoded[k], original[k], 0.5f * step + 1e-6f * std::abs(original[k]));
  };
  check(frame.porosity, back.porosity);
  check(frame.gas_velocity, back.gas_velocity);
  check(frame.pressure, back.pressure);
  check(frame.position, back.position);
  check(frame.speed, back.speed);
  check(frame.vertical_velocity, back.vertical_velocity);
  EXPECT_EQ(back.species, frame.species);
  EXPECT_EQ(back.scalars, frame.scalars) << "f64 sections are sent as they are";
}

TEST(Frame, AQuantisedFrameOfManyParticlesIsAboutHalfTheSize) {
  Frame frame = sample_frame();
  const std::size_t n = 10000;
  frame.position.resize(2 * n);
  frame.speed.resize(n);
  frame.vertical_velocity.resize(n);
  frame.species.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    frame.position[2 * i] = 0.1f * static_cast<float>(i % 97) / 97.0f;
    frame.position[2 * i + 1] = 2.0f * static_cast<float>(i) / static_cast<float>(n);
    frame.speed[i] = static_cast<float>(i % 13);
    frame.vertical_velocity[i] = static_cast<float>(i % 7) - 3.0f;
  }
  FrameRequest quantised;
  quantised.quantise = true;
  const std::size_t f32_bytes = encode_frame(frame, {}).size();
  const std::size_t u16_bytes = encode_frame(frame, quantised).size();
  // 17 bytes a particle become 9 (a u8 species stays as it is).
  EXPECT_NEAR(static_cast<double>(u16_bytes) / static_cast<double>(f32_bytes), 9.0 / 17.0, 0.01);
  const Frame back = decode_frame(encode_frame(frame, quantised));
  // Over a 2 m tall riser a position is within half of 2 m / 65535, 15 micrometres.
  for (std::size_t k = 0; k < back.position.size(); ++k)
    ASSERT_NEAR(back.position[k], frame.position[k], 1.6e-5f);
}

TEST(Frame, AQuantisedFrameWithoutParticlesHasEmptyParticleSections) {
  Frame frame = sample_frame();
  frame.position.clear();
  frame.speed.clear();
  frame.vertical_velocity.clear();
  frame.species.clear();
  FrameRequest request;
  request.quantise = true;
  const Frame back = decode_frame(encode_frame(frame, request));
  EXPECT_TRUE(back.position.empty());
  EXPECT_TRUE(back.speed.empty());
  EXPECT_TRUE(back.vertical_velocity.empty());
  EXPECT_EQ(back.porosity.size(), frame.porosity.size());
}

TEST(Frame, OnlyTheRequestedSectionsAreSent) {
  FrameRequest request;
  request.sections = {FrameSection::position, FrameSection::porosity};
  const Frame back = decode_frame(encode_frame(sample_frame(), request));
  EXPECT_EQ(back.position.size(), 6u);
  EXPECT_EQ(back.porosity.size(), 6u);
  EXPECT_TRUE(back.species.empty());
  EXPECT_TRUE(back.speed.empty());
  EXPECT_TRUE(back.gas_velocity.empty());
  EXPECT_TRUE(back.scalars.empty());
  EXPECT_NE(request.key(), FrameRequest{}.key());
}

TEST(Frame, MalformedBytesAreRefused) {
  EXPECT_THROW(decode_frame("RSF"), std::invalid_argument);
  std::string bytes = encode_frame(sample_frame(), {});
  bytes[0] = 'X';
  EXPECT_THROW(decode_frame(bytes), std::invalid_argument);
  bytes = encode_frame(sample_frame(), {});
  EXPECT_THROW(decode_frame(bytes.substr(0, bytes.size() - 16)), std::invalid_argument);
}

TEST(Frame, TheLastFrameOfARunIsItsFinalSnapshot) {
  const Case c = test::preset_case("inelastic", R"({"time": {"end_s": 0.002}})");
  RunOptions options;
  options.directory = test::fresh_directory("run");
  std::vector<Frame> frames;
  int steps = 0;
  options.frame_due = [&steps] { return ++steps % 10 == 0; };
  options.on_frame = [&frames](Frame frame) { frames.push_back(std::move(frame)); };
  const RunOutcome outcome = run_case(c, options);
  ASSERT_EQ(outcome.status, RunStatus::succeeded);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(outcome.steps / 10 + 1));
  for (std::size_t k = 1; k < frames.size(); ++k)
    EXPECT_GE(frames[k].step, frames[k - 1].step);
  const Frame& last = frames.back();
  EXPECT_EQ(last.step, outcome.steps);
  const output::Snapshot final_snapshot =
      output::read_snapshot(options.directory / "snapshots" / snapshot_name(outcome.snapshots - 1));
  ASSERT_EQ(final_snapshot.step, outcome.steps);
  ASSERT_EQ(last.particle_count(), final_snapshot.particles.x.size());
  for (std::size_t i = 0; i < last.particle_count(); ++i) {
    EXPECT_EQ(last.position[2 * i], static_cast<float>(final_snapshot.particles.x[i]));
    EXPECT_EQ(last.position[2 * i + 1], static_cast<float>(final_snapshot.particles.y[i]));
    EXPECT_EQ(last.vertical_velocity[i], static_cast<float>(final_snapshot.particles.vy[i]));
  }
  EXPECT_EQ(last.cell_count(), static_cast<std::size_t>(c.gas->grid.nx * c.gas->grid.ny));
  EXPECT_EQ(last.porosity.size(), last.cell_count());
  EXPECT_FALSE(last.scalars.empty());

  // The matrices are the rows of the last diagnostic record, made at the last step: the height
  // distribution (44 bins) and the vertical-velocity histogram (40 bins, plus the particles
  // outside it) each count every particle in the riser once.
  ASSERT_EQ(last.matrices.size(), 44u + 40u + 40u);
  const auto count = [&last](std::size_t from, std::size_t bins) {
    double sum = 0.0;
    for (std::size_t k = from; k < from + bins; ++k)
      sum += last.matrices[k];
    return sum;
  };
  EXPECT_EQ(count(0, 44), static_cast<double>(last.particle_count()));
  EXPECT_LE(count(44, 40), static_cast<double>(last.particle_count()));
  EXPECT_GT(count(44, 40), 0.0);
}

}  // namespace
}  // namespace riser
