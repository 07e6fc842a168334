#pragma once

// The pure part of riserd's Slurm executor: the batch script a run's job runs, and how the
// answers of sbatch, squeue and scontrol read, and what a job's end means for its run. Each job
// runs `riser run` into the run's directory, on storage the daemon shares, and leaves there:
//   case.json     the resolved case            job.sh        the batch script
//   slurm-job     the job's id, while riserd follows it
//   progress.json the run's progress (riser run --progress-file)
//   exit-code     riser run's exit status, written by the script when riser run ends
//   slurm.out     the job's stdout and stderr

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "sim/run/case_run.hpp"

namespace riser::server {

// The batch script of a run in `directory`, with riser at `riser` on `threads` threads. The
// script ignores SIGTERM itself, so that when Slurm signals the job (scancel, a time limit) riser
// run stops at its next step with a checkpoint and the script still records its exit status.
std::string slurm_job_script(const std::filesystem::path& riser,
                             const std::filesystem::path& directory, bool resume, int threads);

// The job id `sbatch --parsable` printed ("42" or "42;cluster"); none when it printed none.
std::optional<std::string> job_id_from_sbatch(std::string_view out);

// What `scontrol show job -o ID` says of a job; empty fields when it no longer knows the job.
struct SlurmJobInfo {
  std::string state;      // JobState, e.g. COMPLETED, CANCELLED, TIMEOUT, NODE_FAIL
  std::string reason;     // Reason
  std::string exit_code;  // ExitCode, "status:signal"
};
SlurmJobInfo parse_scontrol_job(std::string_view out);

// Whether a state that squeue prints (%T) is one of a job not yet ended.
bool is_live_job_state(std::string_view state);

// The states in what `squeue --noheader --format="%i %T"` printed, by job id; a line that is not
// an id and a state is skipped.
std::map<std::string, std::string> parse_squeue_states(std::string_view out);

// What a job's end means for its run. `exit_code` is riser run's exit status from the exit-code
// file (none when the script did not get to write it: the job was killed, or never started);
// `stop_requested` whether riserd signalled the job to stop (pause, cancel); `reason` the
// failure riser run recorded. A job that stopped or ended without riserd asking is a failure
// with Slurm's state and reason.
RunOutcome job_outcome(std::optional<int> exit_code, bool stop_requested, const std::string& job_id,
                       const SlurmJobInfo& job, const std::string& reason);

}  // namespace riser::server
