// The pure part of the Slurm executor (server/slurm_job.cpp): the batch script runs riser run
// with the run's files and records its exit status even when the job is signalled (the script
// itself ignores SIGTERM, riser run stops at a step); sbatch's and scontrol's answers read as
// Slurm prints them; and a job's end maps to its run's outcome: riserd's own stop is a stop, a
// stop or a kill that riserd did not ask for is a failure with Slurm's state and reason.

#include "server/slurm_job.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "server/subprocess.hpp"
#include "sim/core/text_file.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

TEST(SlurmJob, TheScriptRecordsRiserRunsExitStatusAfterASigterm) {
  // A directory whose name needs quoting, and a stand-in for riser that records its arguments,
  // then waits to be signalled and exits 4 as riser run does after a stop.
  const fs::path dir = test::fresh_directory("script") / "run it's";
  fs::create_directories(dir);
  const fs::path riser = dir.parent_path() / "fake-riser";
  std::ofstream(riser) << "#!/bin/bash\necho \"$@\" > \"$(dirname \"$0\")/args\"\n"
                          "trap 'exit 4' TERM\ntouch \"$(dirname \"$0\")/started\"\n"
                          "for i in $(seq 100); do sleep 0.1; done\nexit 0\n";
  fs::permissions(riser, fs::perms::owner_all);
  std::ofstream(dir / "job.sh") << slurm_job_script(riser, dir, true, 2);
  // As Slurm signals a job: SIGTERM to every process of it.
  const CommandResult result =
      run_command({"bash", "-c",
                   "setsid bash \"$1/job.sh\" & job=$!; "
                   "for i in $(seq 100); do [[ -e \"$2/started\" ]] && break; sleep 0.05; done; "
                   "kill -TERM -- -$job; wait $job",
                   "bash", dir.string(), dir.parent_path().string()},
                  20s);
  EXPECT_EQ(result.exit_status, 0) << result.err;
  EXPECT_EQ(read_text_file(dir / "exit-code"), "4\n") << "the script outlived the signal";
  const std::string args = read_text_file(dir.parent_path() / "args").value_or("");
  EXPECT_EQ(args, "run --quiet " + (dir / "case.json").string() + " --dir " + dir.string() +
                      " --progress-file " + (dir / "progress.json").string() +
                      " --threads 2 --resume\n");
  EXPECT_EQ(slurm_job_script(riser, dir, false, 1).find("--resume"), std::string::npos);
}

TEST(SlurmJob, SbatchAndScontrolAnswersRead) {
  EXPECT_EQ(job_id_from_sbatch("42\n"), "42");
  EXPECT_EQ(job_id_from_sbatch("42;cluster\n"), "42");
  EXPECT_EQ(job_id_from_sbatch(""), std::nullopt);
  EXPECT_EQ(job_id_from_sbatch("sbatch: error: invalid partition"), std::nullopt);
  const SlurmJobInfo job = parse_scontrol_job(
      "JobId=17 JobName=riser-run-000003 UserId=root(0) Priority=1 JobState=TIMEOUT "
      "Reason=TimeLimit Dependency=(null) Requeue=1 ExitCode=0:15 RunTime=00:01:30\n");
  EXPECT_EQ(job.state, "TIMEOUT");
  EXPECT_EQ(job.reason, "TimeLimit");
  EXPECT_EQ(job.exit_code, "0:15");
  EXPECT_EQ(parse_scontrol_job("slurm_load_jobs error: Invalid job id specified\n").state, "");
  EXPECT_TRUE(is_live_job_state("PENDING"));
  EXPECT_TRUE(is_live_job_state("COMPLETING"));
  EXPECT_FALSE(is_live_job_state("COMPLETED"));
  EXPECT_FALSE(is_live_job_state(""));
}

TEST(SlurmJob, AJobsEndIsItsRunsOutcome) {
  const SlurmJobInfo completed{"COMPLETED", "None", "0:0"};
  const SlurmJobInfo timeout{"TIMEOUT", "TimeLimit", "0:15"};
  const SlurmJobInfo cancelled{"CANCELLED", "None", "0:15"};
  EXPECT_EQ(job_outcome(0, false, "5", completed, "").status, RunStatus::succeeded);
  const RunOutcome failed = job_outcome(3, false, "5", completed, "gas solver diverged");
  EXPECT_EQ(failed.status, RunStatus::failed);
  EXPECT_EQ(failed.reason, "gas solver diverged");
  EXPECT_EQ(job_outcome(4, true, "5", completed, "").status, RunStatus::stopped);
  EXPECT_EQ(job_outcome(std::nullopt, true, "5", cancelled, "").status, RunStatus::stopped)
      << "a pending job riserd cancelled";
  const RunOutcome timed_out = job_outcome(4, false, "5", timeout, "");
  EXPECT_EQ(timed_out.status, RunStatus::failed);
  EXPECT_NE(timed_out.reason.find("Slurm job 5 ended TIMEOUT (reason TimeLimit)"),
            std::string::npos)
      << timed_out.reason;
  const RunOutcome killed = job_outcome(std::nullopt, false, "5", cancelled, "");
  EXPECT_EQ(killed.status, RunStatus::failed);
  EXPECT_NE(killed.reason.find("ended CANCELLED"), std::string::npos) << killed.reason;
  EXPECT_NE(job_outcome(std::nullopt, false, "5", {}, "").reason.find("no longer knows job 5"),
            std::string::npos);
  EXPECT_NE(job_outcome(1, false, "5", completed, "").reason.find("exited 1"), std::string::npos);
}

}  // namespace
}  // namespace riser::server
