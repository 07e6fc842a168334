// Snapshot files (sim/output/snapshot.hpp): exact round trips, atomic publication, units, and
// rejection of data that would make a wrong or unreadable file.

#include "sim/output/snapshot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "sim/output/hdf5_file.hpp"
#include "tests/unit/output/output_test_support.hpp"

namespace riser::output {
namespace {

using test::bits;
using test::sample_snapshot;
using test::TempDir;
using testing::HasSubstr;

void expect_same_particles(const ParticleData& read, const ParticleData& written) {
  EXPECT_EQ(read.id, written.id);
  EXPECT_EQ(bits(read.x), bits(written.x));
  EXPECT_EQ(bits(read.y), bits(written.y));
  EXPECT_EQ(bits(read.vx), bits(written.vx));
  EXPECT_EQ(bits(read.vy), bits(written.vy));
  EXPECT_EQ(bits(read.spin), bits(written.spin));
  EXPECT_EQ(bits(read.diameter), bits(written.diameter));
  EXPECT_EQ(read.species, written.species);
  EXPECT_EQ(read.origin, written.origin);
}

void expect_same_snapshot(const Snapshot& read, const Snapshot& written) {
  EXPECT_EQ(read.step, written.step);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(read.time_s),
            std::bit_cast<std::uint64_t>(written.time_s));
  EXPECT_EQ(read.domain_width_m, written.domain_width_m);
  EXPECT_EQ(read.domain_height_m, written.domain_height_m);
  ASSERT_EQ(read.grid.has_value(), written.grid.has_value());
  if (written.grid) {
    EXPECT_EQ(read.grid->nx, written.grid->nx);
    EXPECT_EQ(read.grid->ny, written.grid->ny);
    EXPECT_EQ(read.grid->width_m, written.grid->width_m);
    EXPECT_EQ(read.grid->height_m, written.grid->height_m);
  }
  ASSERT_EQ(read.fields.size(), written.fields.size());
  for (std::size_t f = 0; f < written.fields.size(); ++f) {
    EXPECT_EQ(read.fields[f].name, written.fields[f].name);
    EXPECT_EQ(read.fields[f].unit, written.fields[f].unit);
    EXPECT_EQ(read.fields[f].components, written.fields[f].components);
    EXPECT_EQ(bits(read.fields[f].values), bits(written.fields[f].values))
        << written.fields[f].name;
  }
  expect_same_particles(read.particles, written.particles);
  EXPECT_EQ(read.species_names, written.species_names);
}

// Expects `write` to throw OutputError whose message holds each of `parts`, leaving no file.
template <class Write>
void expect_rejected(const TempDir& dir, Write write, const std::vector<std::string>& parts) {
  try {
    write();
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    for (const std::string& part : parts)
      EXPECT_THAT(error.what(), HasSubstr(part));
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Snapshot, RoundTripIsBitForBit) {
  const TempDir dir;
  const Snapshot written = sample_snapshot(5, 7, 11);
  write_snapshot(dir / "snap.h5", written);
  expect_same_snapshot(read_snapshot(dir / "snap.h5"), written);
}

TEST(Snapshot, LargeCompressedDatasetsRoundTripBitForBit) {
  const TempDir dir;
  const Snapshot written = sample_snapshot(176, 352, 70'000);
  write_snapshot(dir / "snap.h5", written);
  expect_same_snapshot(read_snapshot(dir / "snap.h5"), written);
}

TEST(Snapshot, LeavesOnlyTheFinishedFile) {
  const TempDir dir;
  write_snapshot(dir / "snap_000001.h5", sample_snapshot(3, 4, 2));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"snap_000001.h5"});
}

TEST(Snapshot, ReplacesAnOlderFileAndAStalePart) {
  const TempDir dir;
  write_snapshot(dir / "snap.h5", sample_snapshot(3, 4, 2));
  std::ofstream(dir / "snap.h5.part") << "left by a killed run";
  const Snapshot newer = sample_snapshot(2, 2, 5);
  write_snapshot(dir / "snap.h5", newer);
  expect_same_snapshot(read_snapshot(dir / "snap.h5"), newer);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"snap.h5"});
}

TEST(Snapshot, EmptyParticleSetsAndNoGasAreFine) {
  const TempDir dir;
  Snapshot no_particles = sample_snapshot(3, 4, 0);
  write_snapshot(dir / "a.h5", no_particles);
  expect_same_snapshot(read_snapshot(dir / "a.h5"), no_particles);

  Snapshot particles_only = sample_snapshot(3, 4, 6);
  particles_only.grid.reset();
  particles_only.fields.clear();
  write_snapshot(dir / "b.h5", particles_only);
  expect_same_snapshot(read_snapshot(dir / "b.h5"), particles_only);
}

TEST(Snapshot, DatasetsCarryTheirUnits) {
  const TempDir dir;
  write_snapshot(dir / "snap.h5", sample_snapshot(3, 4, 2));
  const hdf5::Reader reader(dir / "snap.h5");
  const std::pair<const char*, const char*> expected[] = {
      {"/grid/x_edges", "m"},       {"/grid/y_edges", "m"},
      {"/gas/porosity", "1"},       {"/gas/gas_velocity", "m/s"},
      {"/gas/pressure", "Pa"},      {"/gas/momentum_source", "N/m^3"},
      {"/particles/position", "m"}, {"/particles/velocity", "m/s"},
      {"/particles/spin", "rad/s"}, {"/particles/diameter", "m"}};
  for (const auto& [dataset, unit] : expected) {
    EXPECT_EQ(reader.string_attribute(dataset, "unit"), unit) << dataset;
  }
  EXPECT_EQ(reader.shape("/gas/gas_velocity"), (hdf5::Shape{4, 3, 2}));
  EXPECT_EQ(reader.shape("/gas/porosity"), (hdf5::Shape{4, 3}));
  EXPECT_EQ(reader.shape("/particles/position"), (hdf5::Shape{2, 2}));
  EXPECT_EQ(reader.attribute<std::int32_t>("/", "riser_format_version"), kFormatVersion);
  EXPECT_EQ(reader.attribute<double>("/grid", "dx_m"), 0.07 / 3);
}

TEST(Snapshot, UnwritableDirectoryThrowsNamingThePathAndLeavesNoFile) {
  const TempDir dir;
  const std::filesystem::path missing = dir / "no_such_directory" / "snap.h5";
  expect_rejected(dir, [&] { write_snapshot(missing, sample_snapshot(3, 4, 2)); },
                  {missing.string(), "cannot create file"});

  // A regular file where the directory should be fails for root too.
  std::ofstream(dir / "not_a_directory") << "";
  const std::filesystem::path inside_file = dir / "not_a_directory" / "snap.h5";
  EXPECT_THROW(write_snapshot(inside_file, sample_snapshot(3, 4, 2)), OutputError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"not_a_directory"});
}

TEST(Snapshot, NaNInAFieldIsRejectedNamingTheFieldAndCell) {
  const TempDir dir;
  Snapshot snapshot = sample_snapshot(3, 4, 2);
  snapshot.fields[1].values[2 * (1 * 3 + 2) + 1] = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(
      dir, [&] { write_snapshot(dir / "snap.h5", snapshot); },
      {(dir / "snap.h5").string(), "/gas/gas_velocity", "cell (i 2, j 1) component 1", "nan"});
}

TEST(Snapshot, InfinityInAParticleIsRejectedNamingTheParticle) {
  const TempDir dir;
  Snapshot snapshot = sample_snapshot(3, 4, 5);
  snapshot.particles.spin[3] = std::numeric_limits<double>::infinity();
  expect_rejected(dir, [&] { write_snapshot(dir / "snap.h5", snapshot); },
                  {"/particles/spin", "particle 3 (id 1000000000009)", "inf"});
}

TEST(Snapshot, InconsistentDataIsRejectedBeforeAFileIsMade) {
  const TempDir dir;
  const auto rejects = [&](Snapshot snapshot, const std::string& message) {
    expect_rejected(dir, [&] { write_snapshot(dir / "snap.h5", snapshot); }, {message});
  };
  Snapshot short_field = sample_snapshot(3, 4, 2);
  short_field.fields[0].values.pop_back();
  rejects(short_field, "/gas/porosity: has 11 values where 12 are expected");

  Snapshot short_particles = sample_snapshot(3, 4, 2);
  short_particles.particles.vy.pop_back();
  rejects(short_particles, "/particles/velocity: has 1 values where 2 are expected");

  Snapshot unknown_species = sample_snapshot(3, 4, 2);
  unknown_species.species_names.pop_back();
  rejects(unknown_species, "particle 1 has species 1 but there are 1 species names");

  Snapshot bad_name = sample_snapshot(3, 4, 2);
  bad_name.fields[0].name = "gas/porosity";
  rejects(bad_name, "gas field name \"gas/porosity\"");

  Snapshot twice = sample_snapshot(3, 4, 2);
  twice.fields[1] = twice.fields[0];
  rejects(twice, "/gas/porosity: is given twice");

  Snapshot three_components = sample_snapshot(3, 4, 2);
  three_components.fields[0].components = 3;
  rejects(three_components, "needs 1 or 2 components");

  Snapshot no_unit = sample_snapshot(3, 4, 2);
  no_unit.fields[2].unit.clear();
  rejects(no_unit, "/gas/pressure: needs a unit");

  Snapshot fields_without_grid = sample_snapshot(3, 4, 2);
  fields_without_grid.grid.reset();
  rejects(fields_without_grid, "gas fields need a grid");
}

TEST(Snapshot, ReadingAMissingFileNamesIt) {
  const TempDir dir;
  try {
    read_snapshot(dir / "absent.h5");
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    EXPECT_THAT(error.what(), HasSubstr((dir / "absent.h5").string() + ": cannot open file"));
  }
}

}  // namespace
}  // namespace riser::output
