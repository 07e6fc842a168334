// The XDMF2 index files of a run directory (sim/output/xdmf_index.hpp). ParaView reading them
// is checked by tests/output/check_paraview.py, well-formed XML by tests/output/check_output.py.

#include "sim/output/xdmf_index.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/unit/output/output_test_support.hpp"

namespace riser::output {
namespace {

using test::read_text;
using test::sample_snapshot;
using test::TempDir;
using testing::HasSubstr;
using testing::Not;

const std::vector<SnapshotEntry> kEntries = {
    {"snapshots/snap_000000.h5", 0.0, 0, 0},
    {"snapshots/snap_000050.h5", 0.005, 50, 120},
};

TEST(XdmfIndex, WritesBothIndexesAndNoPart) {
  const TempDir dir;
  write_xdmf_indexes(dir.path(), kEntries, sample_snapshot(22, 44, 3));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"gas.xdmf", "particles.xdmf"}));
}

TEST(XdmfIndex, GasIsAOneCellThickCoRectMeshWithCellFields) {
  const TempDir dir;
  write_xdmf_indexes(dir.path(), kEntries, sample_snapshot(22, 44, 3));
  const std::string gas = read_text(dir / "gas.xdmf");
  EXPECT_THAT(gas, HasSubstr("CollectionType=\"Temporal\""));
  EXPECT_THAT(gas, HasSubstr("<Time Value=\"0.005\"/>"));
  EXPECT_THAT(gas, HasSubstr("<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"2 45 23\"/>"));
  EXPECT_THAT(gas, HasSubstr(">0.003181818181818182 0.008590909090909092 "
                             "0.003181818181818182</DataItem>"));
  EXPECT_THAT(gas, HasSubstr("<Attribute Name=\"porosity\" AttributeType=\"Scalar\" "
                             "Center=\"Cell\">"));
  EXPECT_THAT(gas, HasSubstr("<DataItem Dimensions=\"1 44 22 2\" NumberType=\"Float\" "
                             "Precision=\"8\" Format=\"HDF\">snapshots/snap_000050.h5:/gas/"
                             "gas_velocity</DataItem>"));
}

TEST(XdmfIndex, ParticlesArePolyvertexWithPointData) {
  const TempDir dir;
  write_xdmf_indexes(dir.path(), kEntries, sample_snapshot(22, 44, 3));
  const std::string particles = read_text(dir / "particles.xdmf");
  EXPECT_THAT(particles, HasSubstr("<Topology TopologyType=\"Polyvertex\" "
                                   "NumberOfElements=\"120\" NodesPerElement=\"1\"/>"));
  EXPECT_THAT(particles, HasSubstr("<Geometry GeometryType=\"XY\">"));
  EXPECT_THAT(particles, HasSubstr("snapshots/snap_000050.h5:/particles/position"));
  for (const char* name : {"velocity", "spin", "diameter", "species", "origin", "id"}) {
    EXPECT_THAT(particles, HasSubstr("<Attribute Name=\"" + std::string(name) + "\"")) << name;
  }
  EXPECT_THAT(particles, HasSubstr("NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
                                   "snapshots/snap_000050.h5:/particles/id"));
}

TEST(XdmfIndex, AStepWithoutParticlesIsAnEmptyCollection) {
  const TempDir dir;
  write_xdmf_indexes(dir.path(), kEntries, sample_snapshot(22, 44, 3));
  const std::string particles = read_text(dir / "particles.xdmf");
  EXPECT_THAT(particles, HasSubstr("<Grid Name=\"step_0\" GridType=\"Collection\" "
                                   "CollectionType=\"Spatial\">\n        <Time Value=\"0\"/>\n"
                                   "      </Grid>"));
  EXPECT_THAT(particles, Not(HasSubstr("snap_000000.h5")));
}

TEST(XdmfIndex, NoGasFileWithoutAGrid) {
  const TempDir dir;
  Snapshot particles_only = sample_snapshot(2, 2, 3);
  particles_only.grid.reset();
  particles_only.fields.clear();
  write_xdmf_indexes(dir.path(), kEntries, particles_only);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"particles.xdmf"});
}

TEST(XdmfIndex, RewritingListsTheNewEntries) {
  const TempDir dir;
  write_xdmf_indexes(dir.path(), {kEntries[0]}, sample_snapshot(2, 2, 0));
  EXPECT_THAT(read_text(dir / "gas.xdmf"), Not(HasSubstr("step_50")));
  write_xdmf_indexes(dir.path(), kEntries, sample_snapshot(2, 2, 0));
  EXPECT_THAT(read_text(dir / "gas.xdmf"), HasSubstr("step_50"));
}

TEST(XdmfIndex, FileNamesAreEscaped) {
  const TempDir dir;
  write_xdmf_indexes(dir.path(), {{"snapshots/a&b<1>.h5", 0.0, 0, 1}}, sample_snapshot(2, 2, 0));
  EXPECT_THAT(read_text(dir / "particles.xdmf"), HasSubstr("snapshots/a&amp;b&lt;1&gt;.h5:"));
}

}  // namespace
}  // namespace riser::output
