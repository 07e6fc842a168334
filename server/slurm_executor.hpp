#pragma once

// riserd --executor slurm: each run is a Slurm batch job that runs `riser run` into the run's
// directory, on storage the daemon and the cluster's nodes share (the files: slurm_job.hpp). A
// worker thread of the run manager submits the job (sbatch) and is free again at once: the
// queue's one thread follows every job, its state from squeue (one call per poll for all the jobs
// riserd follows, slurm_queue.hpp), its progress from progress.json, a frame for viewers from
// each new snapshot, and reports its end. So every queued run is handed to Slurm as soon as a
// worker takes it, however few --workers there are, and waits in Slurm's queue. Pause and
// cancel signal the job (scancel --full --signal=TERM), and riser run stops at its next step with a
// checkpoint; resume submits a new job that continues from it. When the daemon stops, the jobs go
// on; after a restart (or a kill -9) the run's next start finds its job by the id in slurm-job and
// follows it again, or reads how it ended. A job that Slurm ends (time limit, node failure, an
// scancel riserd did not send) fails its run with Slurm's state and reason (scontrol show job).

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "server/run_executor.hpp"
#include "server/slurm_job.hpp"
#include "server/slurm_queue.hpp"

namespace riser::server {

struct SlurmSettings {
  std::filesystem::path riser;                       // the riser binary the jobs run, absolute
  std::vector<std::string> sbatch_options;           // e.g. --partition=debug, --time=60
  std::chrono::milliseconds poll{500};               // how often a job is looked at
  std::chrono::milliseconds command_timeout{30000};  // for each sbatch, squeue, ... call
  int threads_per_run = 1;  // riser run --threads, and the job's --cpus-per-task
};

class SlurmExecutor final : public RunExecutor {
 public:
  explicit SlurmExecutor(SlurmSettings settings)
      : settings_(std::move(settings)),
        queue_(std::make_unique<SlurmQueue>(settings_.poll, settings_.command_timeout)) {}
  void start(const Case& c, RunOptions options, Ended ended) override;
  std::optional<Frame> last_frame(const std::filesystem::path& directory) override;
  bool outlives_daemon() const override { return true; }
  // A job's riser run has no channel from the daemon but its stop signal.
  bool steers_running_runs() const override { return false; }
  void detach() override { detached_ = true; }

 private:
  // The job's id, submitted for the run in `directory`; throws std::runtime_error with sbatch's
  // words if it refuses.
  std::string submit(const Case& c, const std::filesystem::path& directory, bool resume) const;
  void signal_stop(const std::string& job) const;
  SlurmJobInfo job_info(const std::string& job) const;
  struct Followed;
  // What the queue's thread does for a job after each poll; false once the run has ended.
  bool look_at(Followed& run, const std::string& state) const;
  RunOutcome outcome_of(Followed& run) const;

  SlurmSettings settings_;
  std::unique_ptr<SlurmQueue> queue_;  // one squeue call per poll for every job followed
  std::atomic<bool> detached_ = false;
};

}  // namespace riser::server
