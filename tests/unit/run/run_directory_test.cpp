// The names in a run directory (sim/run/run_directory.cpp): snapshot names are numbered with six
// digits, only those names count as snapshots, and the snapshots are listed oldest first.

#include "sim/run/run_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/temp_dir.hpp"

namespace riser {
namespace {

namespace fs = std::filesystem;

TEST(RunDirectory, SnapshotNamesAreNumberedWithSixDigitsAndRecognised) {
  EXPECT_EQ(snapshot_name(0), "snap_000000.h5");
  EXPECT_EQ(snapshot_name(41), "snap_000041.h5");
  EXPECT_TRUE(is_snapshot_name(snapshot_name(999999)));
  for (const char* other : {"snap_00004.h5", "snap_0000041.h5", "snap_00004a.h5", "snap_000041.h6",
                            "Snap_000041.h5", "../snap_000041.h5", ""})
    EXPECT_FALSE(is_snapshot_name(other)) << other;
}

TEST(RunDirectory, SnapshotFilesAreListedOldestFirstAndOtherFilesLeftOut) {
  const fs::path run = test::fresh_directory("run_directory");
  EXPECT_TRUE(snapshot_files(run).empty());
  fs::create_directories(run / "snapshots");
  for (const std::string& name :
       {snapshot_name(10), snapshot_name(2), std::string("notes.txt"), snapshot_name(7) + ".tmp"})
    std::ofstream(run / "snapshots" / name) << "x";
  const std::vector<fs::path> files = snapshot_files(run);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), snapshot_name(2));
  EXPECT_EQ(files[1].filename(), snapshot_name(10));
}

}  // namespace
}  // namespace riser
