// progress.json (sim/run/progress_file.cpp): what riser run --progress-file writes reads back
// exactly, and text that is not such a file reads as none.

#include "sim/run/progress_file.hpp"

#include <gtest/gtest.h>

namespace riser {
namespace {

TEST(ProgressFile, ReadsBackExactly) {
  RunProgress p;
  p.time_s = 0.1 + 0.2;
  p.end_s = 1.2;
  p.steps = 6000;
  p.total_steps = 24000;
  p.wall_s = 1.0 / 3.0;
  p.start_steps = 2000;
  const std::optional<RunProgress> read = read_progress_file(progress_file_text(p));
  ASSERT_TRUE(read);
  EXPECT_EQ(read->time_s, p.time_s);
  EXPECT_EQ(read->end_s, p.end_s);
  EXPECT_EQ(read->steps, p.steps);
  EXPECT_EQ(read->total_steps, p.total_steps);
  EXPECT_EQ(read->wall_s, p.wall_s);
  EXPECT_EQ(read->start_steps, p.start_steps);
  EXPECT_EQ(read->series, nullptr);
}

TEST(ProgressFile, OtherTextIsNone) {
  EXPECT_FALSE(read_progress_file(""));
  EXPECT_FALSE(read_progress_file(R"({"time_s": 1})"));
  EXPECT_FALSE(read_progress_file(R"({"time_s": "a", "end_s": 1, "steps": 1, "total_steps": 1,
      "wall_s": 1, "start_steps": 0})"));
}

}  // namespace
}  // namespace riser
