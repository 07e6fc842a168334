// Files that appear complete or not at all (sim/output/atomic_file.hpp).

#include "sim/output/atomic_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "sim/output/output_error.hpp"
#include "tests/unit/output/output_test_support.hpp"

namespace riser::output {
namespace {

using test::read_text;
using test::TempDir;
using testing::HasSubstr;

TEST(AtomicFile, PartPathAppendsPart) {
  EXPECT_EQ(part_path("run/snapshots/snap_000001.h5"), "run/snapshots/snap_000001.h5.part");
}

TEST(AtomicFile, WritesUnderThePartNameThenRenames) {
  const TempDir dir;
  std::vector<std::string> seen_during_write;
  publish_atomically(dir / "a.txt", [&](const std::filesystem::path& part) {
    EXPECT_EQ(part, dir / "a.txt.part");
    std::ofstream(part) << "complete";
    seen_during_write = dir.entries();
  });
  EXPECT_EQ(seen_during_write, std::vector<std::string>{"a.txt.part"});
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
  EXPECT_EQ(read_text(dir / "a.txt"), "complete");
}

TEST(AtomicFile, AFailedWriteRemovesThePartAndKeepsTheOldFile) {
  const TempDir dir;
  write_text_atomically(dir / "a.txt", "old");
  EXPECT_THROW(publish_atomically(dir / "a.txt",
                                  [](const std::filesystem::path& part) {
                                    std::ofstream(part) << "half";
                                    throw std::runtime_error("killed halfway");
                                  }),
               std::runtime_error);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
  EXPECT_EQ(read_text(dir / "a.txt"), "old");
}

TEST(AtomicFile, TextReplacesTheFileWhole) {
  const TempDir dir;
  write_text_atomically(dir / "index.xdmf", "first, longer text");
  write_text_atomically(dir / "index.xdmf", "second");
  EXPECT_EQ(read_text(dir / "index.xdmf"), "second");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"index.xdmf"});
}

TEST(AtomicFile, AMissingDirectoryThrowsNamingThePath) {
  const TempDir dir;
  const std::filesystem::path file = dir / "missing" / "index.xdmf";
  try {
    write_text_atomically(file, "text");
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    EXPECT_THAT(error.what(), HasSubstr(file.string()));
    EXPECT_THAT(error.what(), HasSubstr("No such file or directory"));
  }
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace riser::output
