// Running a program (server/subprocess.cpp): its stdout, stderr and exit status apart; a program
// that does not exist is an error, not a crash; one that outlives its time is killed and reaped.

#include "server/subprocess.hpp"

#include <gtest/gtest.h>

namespace riser::server {
namespace {

using namespace std::chrono_literals;

TEST(Subprocess, OutputErrorAndExitStatusApart) {
  const CommandResult r = run_command({"bash", "-c", "echo out; echo err >&2; exit 7"}, 10s);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
  EXPECT_EQ(r.exit_status, 7);
  EXPECT_FALSE(r.timed_out);
  const CommandResult big = run_command({"bash", "-c", "head -c 200000 /dev/zero"}, 10s);
  EXPECT_EQ(big.out.size(), 200000u) << "more than a pipe holds";
}

TEST(Subprocess, AMissingProgramAndATimeout) {
  EXPECT_EQ(run_command({"riser-no-such-program"}, 10s).exit_status, -1);
  const CommandResult slow = run_command({"sleep", "30"}, 200ms);
  EXPECT_TRUE(slow.timed_out);
  EXPECT_EQ(slow.exit_status, -1);
}

}  // namespace
}  // namespace riser::server
