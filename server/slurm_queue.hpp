#pragma once

// Slurm's queue as riserd's runs see it: one thread asks squeue for the states of every job it
// follows at once, each poll, so that the controller answers one call per poll however many runs
// are Slurm jobs. The executor hands each job a watch that the same thread calls after every
// poll, so that following a job takes no thread of its own.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "server/subprocess.hpp"

namespace riser::server {

class SlurmQueue {
 public:
  using Command =
      std::function<CommandResult(const std::vector<std::string>&, std::chrono::milliseconds)>;

  // Polls every `poll`; each squeue call is bounded by `timeout`. `command` runs it (run_command,
  // or a test's stand-in).
  SlurmQueue(std::chrono::milliseconds poll, std::chrono::milliseconds timeout,
             Command command = run_command);
  ~SlurmQueue();
  SlurmQueue(const SlurmQueue&) = delete;
  SlurmQueue& operator=(const SlurmQueue&) = delete;

  // The job's state from the next poll that asks for it: squeue's %T, "" once squeue no longer
  // lists it. While the controller does not answer (a timeout, an error other than an unknown
  // job), a job is taken to go on, RUNNING, and asked again at the next poll. Follows the job
  // until forget().
  std::string next_state(const std::string& job);
  void forget(const std::string& job);
  // Follows the job: after every poll, calls `watch` with the job's state from it (as
  // next_state would give it) on the queue's thread, one watch at a time, until `watch` returns
  // false; then forgets the job. A watch must not throw nor call back into the queue.
  using Watch = std::function<bool(const std::string& state)>;
  void watch(const std::string& job, Watch watch);
  // squeue calls made, for tests and the log.
  std::uint64_t polls() const;

 private:
  void poll_loop();
  // The states of `jobs` from one squeue call (or one per job when squeue refuses the list
  // because one of them is no longer known).
  std::map<std::string, std::string> ask(const std::vector<std::string>& jobs) const;

  const std::chrono::milliseconds poll_, timeout_;
  const Command command_;
  mutable std::mutex mutex_;
  std::condition_variable polled_;
  std::set<std::string> followed_;
  struct Word {
    std::string state;
    std::uint64_t round = 0;  // the poll that said it
  };
  std::map<std::string, Word> states_;
  std::map<std::string, Watch> watches_;
  std::uint64_t rounds_ = 0;  // completed polls
  std::uint64_t calls_ = 0;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace riser::server
