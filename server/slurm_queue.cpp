#include "server/slurm_queue.hpp"

#include "server/slurm_job.hpp"

namespace riser::server {

SlurmQueue::SlurmQueue(std::chrono::milliseconds poll, std::chrono::milliseconds timeout,
                       Command command)
    : poll_(poll), timeout_(timeout), command_(std::move(command)) {
  thread_ = std::thread([this] { poll_loop(); });
}

SlurmQueue::~SlurmQueue() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  polled_.notify_all();
  thread_.join();
}

std::map<std::string, std::string> SlurmQueue::ask(const std::vector<std::string>& jobs) const {
  std::string list;
  for (const std::string& job : jobs)
    list += (list.empty() ? "" : ",") + job;
  const CommandResult result =
      command_({"squeue", "--noheader", "--jobs=" + list, "--format=%i %T"}, timeout_);
  std::map<std::string, std::string> states;
  const bool unknown = result.exit_status != 0 && !result.timed_out &&
                       result.err.find("Invalid job id") != std::string::npos;
  if (result.exit_status == 0) {
    states = parse_squeue_states(result.out);
    for (const std::string& job : jobs)
      states.try_emplace(job, "");  // not listed: ended
  } else if (unknown && jobs.size() > 1) {
    for (const std::string& job : jobs)
      states[job] = ask({job}).at(job);
  } else {
    for (const std::string& job : jobs)
      states[job] = unknown ? "" : "RUNNING";
  }
  return states;
}

void SlurmQueue::poll_loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    polled_.wait_for(lock, poll_, [this] { return stopping_; });
    if (stopping_) return;
    if (followed_.empty()) continue;
    const std::vector<std::string> jobs(followed_.begin(), followed_.end());
    ++calls_;
    lock.unlock();
    std::map<std::string, std::string> states = ask(jobs);
    lock.lock();
    ++rounds_;
    struct Due {
      std::string job;
      Watch watch;
      std::string state;
    };
    std::vector<Due> due;
    for (auto& [job, state] : states) {
      if (!followed_.contains(job)) continue;
      if (const auto watched = watches_.find(job); watched != watches_.end())
        due.push_back({job, watched->second, state});
      states_[job] = {std::move(state), rounds_};
    }
    polled_.notify_all();
    lock.unlock();
    std::vector<std::string> done;
    for (const Due& one : due)
      if (!one.watch(one.state)) done.push_back(one.job);
    lock.lock();
    for (const std::string& job : done) {
      watches_.erase(job);
      followed_.erase(job);
      states_.erase(job);
    }
  }
}

void SlurmQueue::watch(const std::string& job, Watch watch) {
  const std::lock_guard lock(mutex_);
  followed_.insert(job);
  watches_[job] = std::move(watch);
}

std::string SlurmQueue::next_state(const std::string& job) {
  std::unique_lock lock(mutex_);
  followed_.insert(job);
  const std::uint64_t after = rounds_;
  // The next poll that asked for the job: one under way may have begun without it.
  polled_.wait(lock, [&] {
    const auto found = states_.find(job);
    return stopping_ || (found != states_.end() && found->second.round > after);
  });
  if (stopping_) return "RUNNING";
  return states_.at(job).state;
}

void SlurmQueue::forget(const std::string& job) {
  const std::lock_guard lock(mutex_);
  followed_.erase(job);
  watches_.erase(job);
  states_.erase(job);
}

std::uint64_t SlurmQueue::polls() const {
  const std::lock_guard lock(mutex_);
  return calls_;
}

}  // namespace riser::server
