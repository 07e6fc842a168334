#pragma once

// Runs a program (no shell) and collects what it prints, bounded in time: how the Slurm executor
// calls sbatch, squeue, scontrol and scancel.

#include <chrono>
#include <string>
#include <vector>

namespace riser::server {

struct CommandResult {
  int exit_status = -1;  // the program's exit status; -1 when it could not start, timed out or
                         // ended by a signal
  std::string out, err;
  bool timed_out = false;
};

// Runs argv[0] (looked up in PATH) with the arguments, stdin from /dev/null. A program still
// running after `timeout` is killed (SIGKILL) and reaped.
CommandResult run_command(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

}  // namespace riser::server
