#include "server/run_manager.hpp"

#include <cstdio>

#include "sim/core/simulation_error.hpp"

namespace riser::server {

std::string_view state_name(RunState state) {
  switch (state) {
    case RunState::queued:
      return "queued";
    case RunState::running:
      return "running";
    case RunState::paused:
      return "paused";
    case RunState::succeeded:
      return "succeeded";
    case RunState::failed:
      return "failed";
    case RunState::cancelled:
      return "cancelled";
  }
  return "unknown";
}

bool is_terminal(RunState state) {
  return state == RunState::succeeded || state == RunState::failed || state == RunState::cancelled;
}

RunManager::RunManager(Config config) : config_(std::move(config)) {
  for (int k = 0; k < config_.workers; ++k)
    workers_.emplace_back([this] { work(); });
}

RunManager::~RunManager() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  workers_.clear();  // joins
}

RunManager::Run* RunManager::find(const std::string& id) const {
  const auto found = runs_.find(id);
  return found == runs_.end() ? nullptr : found->second.get();
}

SubmitResult RunManager::submit(const Case& c) {
  std::unique_lock lock(mutex_);
  if (queue_.size() >= config_.queue_limit) return {Submit::queue_full, ""};
  char id[24];
  std::snprintf(id, sizeof id, "run-%06llu", static_cast<unsigned long long>(next_id_++));
  auto run = std::make_unique<Run>();
  run->status.id = id;
  run->status.directory = config_.data_dir / "runs" / id;
  run->status.progress.end_s = c.time.end_s;
  run->spec = c;
  runs_.emplace(id, std::move(run));
  queue_.push_back(id);
  lock.unlock();
  wake_.notify_one();
  return {Submit::accepted, id};
}

Control RunManager::pause(const std::string& id) {
  const std::lock_guard lock(mutex_);
  Run* found = find(id);
  if (found == nullptr) return Control::not_found;
  Run& run = *found;
  switch (run.status.state) {
    case RunState::queued:
      run.status.state = RunState::paused;
      std::erase(queue_, id);
      return Control::ok;
    case RunState::running:
      run.pause_requested = true;
      return Control::ok;
    case RunState::paused:
      return Control::ok;
    default:
      return Control::conflict;
  }
}

Control RunManager::resume(const std::string& id) {
  std::unique_lock lock(mutex_);
  Run* found = find(id);
  if (found == nullptr) return Control::not_found;
  Run& run = *found;
  if (run.status.state == RunState::queued || run.status.state == RunState::running) {
    run.pause_requested = false;
    return Control::ok;
  }
  if (run.status.state != RunState::paused) return Control::conflict;
  run.status.state = RunState::queued;
  queue_.push_back(id);
  lock.unlock();
  wake_.notify_one();
  return Control::ok;
}

Control RunManager::cancel(const std::string& id) {
  const std::lock_guard lock(mutex_);
  Run* found = find(id);
  if (found == nullptr) return Control::not_found;
  Run& run = *found;
  switch (run.status.state) {
    case RunState::queued:
    case RunState::paused:
      std::erase(queue_, id);
      run.status.state = RunState::cancelled;
      return Control::ok;
    case RunState::running:
      run.cancel_requested = true;
      return Control::ok;
    case RunState::cancelled:
      return Control::ok;
    default:
      return Control::conflict;
  }
}

std::optional<RunStatus> RunManager::status(const std::string& id) const {
  const std::lock_guard lock(mutex_);
  const Run* found = find(id);
  if (found == nullptr) return std::nullopt;
  return found->status;
}

std::vector<RunStatus> RunManager::list() const {
  const std::lock_guard lock(mutex_);
  std::vector<RunStatus> all;
  for (const auto& [id, run] : runs_)
    all.push_back(run->status);
  return all;
}

std::size_t RunManager::queue_depth() const {
  const std::lock_guard lock(mutex_);
  return queue_.size();
}

void RunManager::work() {
  while (true) {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    Run& run = *runs_.at(queue_.front());
    queue_.pop_front();
    run.status.state = RunState::running;
    RunOptions options;
    options.directory = run.status.directory;
    options.resume = run.resume;
    options.on_progress = [this, &run](const RunProgress& progress) {
      const std::lock_guard guard(mutex_);
      run.status.progress = progress;
    };
    options.should_stop = [this, &run] {
      const std::lock_guard guard(mutex_);
      return stopping_ || run.pause_requested || run.cancel_requested;
    };
    const Case spec = run.spec;
    lock.unlock();
    RunOutcome outcome;
    try {
      outcome = run_case(spec, options);
    } catch (const std::exception& error) {
      outcome.status = riser::RunStatus::failed;
      outcome.reason = error.what();
    }
    lock.lock();
    finish(run, outcome);
  }
}

void RunManager::finish(Run& run, const RunOutcome& outcome) {
  run.status.reason = outcome.reason;
  if (outcome.status == riser::RunStatus::succeeded) {
    run.status.state = RunState::succeeded;
  } else if (outcome.status == riser::RunStatus::failed) {
    run.status.state = RunState::failed;
  } else if (run.cancel_requested) {
    run.status.state = RunState::cancelled;
  } else {
    run.status.state = RunState::paused;
    run.resume = true;
  }
  run.pause_requested = false;
}

}  // namespace riser::server
