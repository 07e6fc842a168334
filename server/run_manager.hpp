#pragma once

// The daemon's run manager, without any transport: a bounded queue of submitted cases, worker
// threads that run them (riser_run), and the state machine of DESIGN.md section 3:
//   queued -> running -> paused -> succeeded | failed | cancelled (the last three terminal).
// Control takes effect at a step boundary: pause stops the run with a checkpoint, resume queues
// it again to continue from there, cancel ends it. A failing run (solver divergence, runaway
// collisions) ends as failed with its reason; it never takes the workers or other runs down.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/run/case_run.hpp"

namespace riser::server {

enum class RunState { queued, running, paused, succeeded, failed, cancelled };

std::string_view state_name(RunState state);
bool is_terminal(RunState state);

struct RunStatus {
  std::string id;
  RunState state = RunState::queued;
  std::string reason;  // why a run failed
  RunProgress progress;
  std::filesystem::path directory;
};

enum class Control { ok, not_found, conflict };
enum class Submit { accepted, queue_full };

struct SubmitResult {
  Submit outcome = Submit::accepted;
  std::string id;
};

class RunManager {
 public:
  struct Config {
    std::filesystem::path data_dir;
    int workers = 1;
    std::size_t queue_limit = 16;  // runs waiting (queued), beyond which submissions are refused
  };

  explicit RunManager(Config config);
  // Stops the workers; running runs stop at their next step with a checkpoint (state paused).
  ~RunManager();
  RunManager(const RunManager&) = delete;
  RunManager& operator=(const RunManager&) = delete;

  SubmitResult submit(const Case& c);
  Control pause(const std::string& id);
  Control resume(const std::string& id);
  Control cancel(const std::string& id);
  std::optional<RunStatus> status(const std::string& id) const;
  std::vector<RunStatus> list() const;
  std::size_t queue_depth() const;

 private:
  struct Run {
    RunStatus status;
    Case spec;
    bool resume = false;  // continue from the checkpoint when next started
    bool pause_requested = false;
    bool cancel_requested = false;
  };

  // The run with this id, or null; the caller holds mutex_.
  Run* find(const std::string& id) const;
  void work();
  void finish(Run& run, const RunOutcome& outcome);

  Config config_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::map<std::string, std::unique_ptr<Run>> runs_;
  std::deque<std::string> queue_;
  std::uint64_t next_id_ = 1;
  bool stopping_ = false;
  std::vector<std::jthread> workers_;
};

}  // namespace riser::server
