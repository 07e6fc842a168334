#pragma once

// The daemon's run manager, without any transport: a bounded queue of submitted cases, worker
// threads that run them (riser_run), and the state machine of docs/design.md section 3.4, whose
// transitions are the table of run_state.hpp: every change of state here is an event looked up
// there. Control takes effect at a step boundary: pause stops the run with a checkpoint, resume
// queues it again to continue from there, cancel ends it. A failing run (solver divergence, runaway
// collisions) ends as failed with its reason; it never takes the workers or other runs down.
//
// Every run is in the registry (SQLite) before submit returns, and every change of state is
// written there. On start the manager reads the registry back: runs that were queued or running
// when the daemon stopped or crashed are queued again and continue from their last checkpoint;
// a run whose case no longer validates is marked failed with the reason.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include "server/frame_slot.hpp"
#include "server/registry.hpp"
#include "server/run_executor.hpp"
#include "server/run_record.hpp"
#include "server/run_state.hpp"
#include "sim/case/case.hpp"
#include "sim/case/case_error.hpp"

namespace riser::server {

enum class Control { ok, not_found, conflict };

// A delete removes a run's registry row before its directory, so that the run is gone for clients
// at once; a kill between the two leaves a directory without a row. A directory can also be
// removed outside riserd. Both are put right, and counted here for /healthz.
struct Reconciliation {
  int orphans_removed_at_start = 0;   // run directories without a row, removed at start
  int orphans_removed_by_delete = 0;  // the same, removed by a DELETE of their id
  // Succeeded or paused runs whose directory was gone at start: marked failed, saying so.
  int runs_without_directory_at_start = 0;
};
enum class Submit { accepted, replayed, key_reused, queue_full };

struct SubmitRequest {
  std::string idempotency_key;  // optional
  std::string request_digest;   // what the key was first used with
};

struct SubmitResult {
  Submit outcome = Submit::accepted;
  std::string id;
};

// A change of a run's steerable members (docs/api.md, "Steering a run").
struct SteerRequest {
  std::string patch;                    // an RFC 7396 merge patch, as JSON text
  std::string origin;                   // who asks, for the run's log
  std::optional<std::string> if_match;  // the ETag the client saw; none: any
};

enum class Steer {
  taken,  // the run took it at `step`
  not_found,
  conflict,             // the run has ended, or cannot be steered while it computes
  precondition_failed,  // If-Match is not the run's steering ETag
  invalid,              // `errors` name the members of the patch
  busy,                 // another change is on its way into the run
  not_reached,          // the running run reached no step boundary in time; nothing changed
};

struct SteerResult {
  Steer outcome = Steer::taken;
  std::string etag;  // of the run's steering state now
  std::vector<CaseError> errors;
  std::string detail;
  std::int64_t step = 0;  // where the change took effect, or takes effect once the run resumes
  double time_s = 0.0;
};

class RunManager {
  struct Run;

 public:
  struct Config {
    std::filesystem::path data_dir;  // registry.sqlite and runs/<id>/
    int workers = 1;
    int threads_per_run = 1;       // RunOptions::threads of every run
    std::size_t queue_limit = 16;  // runs waiting (queued), beyond which submissions are refused
    // Runs of studies waiting, beyond which a study is refused; they do not count against
    // queue_limit, so a study does not shut single runs out, but they queue behind it.
    std::size_t study_queue_limit = 1000;
    int viewers_per_run = 16;
    CaseLimits limits;  // applied again to the cases read back from the registry
    std::shared_ptr<RunExecutor> executor;  // required: what carries the runs out
  };

  // Opens the registry and queues the runs it finds interrupted; throws RegistryError, and
  // std::invalid_argument without an executor.
  explicit RunManager(Config config);
  // Stops the workers; running runs stop at their next step with a checkpoint (runs that
  // outlive the daemon, Slurm jobs, are left running) and are queued again on the next start.
  ~RunManager();
  RunManager(const RunManager&) = delete;
  RunManager& operator=(const RunManager&) = delete;

  SubmitResult submit(const Case& c, const SubmitRequest& request = {});

  // The runs of a study between being made and being queued. reserve_study_runs makes them
  // (their ids and registry rows) without storing or showing them; the study manager stores the
  // rows with the study's in one transaction, then admit_study_runs queues them all. Dropped
  // without admit, they are forgotten, and nothing of them was ever seen.
  class StudyRuns {
   public:
    StudyRuns(StudyRuns&& other) noexcept;
    StudyRuns& operator=(StudyRuns&&) = delete;
    ~StudyRuns();
    std::vector<std::string> ids() const;  // in the order of the cases
    const std::vector<RegistryRecord>& records() const { return records_; }

   private:
    friend class RunManager;
    explicit StudyRuns(RunManager& manager) : manager_(&manager) {}
    RunManager* manager_;  // null once admitted or moved from
    std::vector<std::unique_ptr<Run>> runs_;
    std::vector<RegistryRecord> records_;
  };
  // Makes every case a run of study `study_id`; none when they would take the study runs waiting
  // (and reserved) beyond study_queue_limit.
  std::optional<StudyRuns> reserve_study_runs(const std::vector<Case>& cases,
                                              const std::string& study_id);
  // Queues runs whose rows the registry holds.
  void admit_study_runs(StudyRuns runs);
  std::size_t study_queue_limit() const { return config_.study_queue_limit; }
  const std::filesystem::path& data_dir() const { return config_.data_dir; }
  Control pause(const std::string& id);
  Control resume(const std::string& id);
  Control cancel(const std::string& id);
  // A change of the run's steerable members, checked as a submission is (with the schedule's
  // checks, sim/case/case_schedule.hpp): a queued or paused run has it in its case at once, from
  // the step it stands at; a running run takes it at its next step boundary, and this waits for
  // that (at most `wait`). The change is in the registry's copy of the case before this returns.
  // Throws RegistryError when the registry cannot record it, and then nothing changed.
  SteerResult steer(const std::string& id, const SteerRequest& request,
                    std::chrono::milliseconds wait = std::chrono::seconds(10));
  // Removes a run that has ended, with its directory; for an id with no run, a directory of that
  // name left under runs/ (an interrupted delete) is removed instead. Throws RegistryError when
  // the registry cannot record it, and then the run stays as it was.
  Control remove(const std::string& id);
  std::optional<RunRecord> status(const std::string& id) const;
  std::vector<RunRecord> list() const;
  // The runs by state and the steps per second of those running, without copying a record:
  // what /healthz and /metrics need however many runs there are.
  struct Census {
    std::map<RunState, int> by_state;  // every state, zero when no run is in it
    double steps_per_s = 0.0;
  };
  Census census() const;

  // Whether the data directory can take what a run writes: its free space, and whether the
  // registry's last write failed (a full disk, a read-only mount). While it has failed, each
  // call tries again, at most once a second, to write the states not yet recorded and a probe.
  struct Storage {
    std::uintmax_t free_bytes = 0;
    bool registry_writable = true;
    std::string registry_error;  // of the last failed write, while it is not writable
  };
  Storage storage();
  // What the study manager's registry connection met: a failed or a successful write.
  void note_registry_write(const RegistryError* failure);
  std::size_t queue_depth() const;
  std::size_t queue_limit() const { return config_.queue_limit; }
  // Runs recovered from the registry at start, and those of them marked failed.
  std::pair<int, int> recovered() const { return {recovered_, unrecoverable_}; }
  // What the manager found out of step between the registry and the run directories, and did.
  Reconciliation reconciliation() const;
  // The run's frames; for a run that has ended, filled from its last snapshot on first use.
  std::shared_ptr<FrameSlot> frames(const std::string& id);

 private:
  struct Run {
    RunRecord status;
    Case spec;
    std::shared_ptr<FrameSlot> frames;
    bool resume = false;  // continue from the checkpoint when next started
    std::atomic<bool> pause_requested = false;
    std::atomic<bool> cancel_requested = false;
    // Steering a running run: the change on its way (taken at the next step boundary) and what
    // the run made of it, under steering_mutex, which the simulation thread takes each step.
    bool steering_busy = false;  // under the manager's mutex
    std::mutex steering_mutex;
    std::condition_variable steering_heard;
    std::optional<SteeringChange> live_change;
    std::optional<SteeringTaken> live_result;
    bool live_missed = false;  // the run stopped with the change not taken
    // changed_case_json of spec with the first `changed_patches.size()` of its changes, whose
    // patches these are: a change is checked on top of it (the caller holds the manager's mutex).
    std::string changed_json;
    std::vector<std::string> changed_patches;
    std::string idempotency_key, request_digest;
    double wall_before_s = 0.0;  // of the parts before the current one
    // The simulation thread writes progress every step under its own lock, not the manager's.
    mutable std::mutex progress_mutex;
    RunProgressView progress;
    std::vector<SeriesValue> latest;
    std::shared_ptr<const std::vector<SeriesMatrixInfo>> matrices;
    std::size_t latest_records = 0;
  };

  // The run with this id, or null; the caller holds mutex_.
  Run* find(const std::string& id) const;
  // A new run with the next id, and its registry row (the caller holds mutex_). `case_json` is
  // write_case_json(c), made before the lock is taken.
  std::pair<std::unique_ptr<Run>, RegistryRecord> make_run(const Case& c, std::string case_json,
                                                           const SubmitRequest& request,
                                                           const std::string& study_id);
  // Shows and queues a run whose row the registry holds (the caller holds mutex_).
  void add_run(std::unique_ptr<Run> run);
  // The runs waiting that belong to a study, or to none (the caller holds mutex_).
  std::size_t queued(bool of_studies) const;
  RunRecord status_of(const Run& run) const;
  // Looks `event` up in the transition table and carries it out (the caller holds mutex_):
  // Control::conflict when the table has no such transition, and nothing changes.
  Control apply(Run& run, RunEvent event);
  // A client's control of run `id`.
  Control control(const std::string& id, RunEvent event);
  void recover();
  void remove_orphaned_directories();
  void record_state(Run& run);
  // Writes the states of unrecorded_ (the caller holds mutex_), until a write fails.
  void record_unrecorded();
  // Notes a registry write's failure (or, with none, its success) for storage(); the caller
  // holds mutex_.
  void note_write_locked(const RegistryError* failure);
  // Carries out a registry write (the caller holds mutex_), noting how it went, and throws its
  // RegistryError on.
  template <typename Write>
  void write_registry(Write&& write) {
    try {
      write();
    } catch (const RegistryError& failure) {
      note_write_locked(&failure);
      throw;
    }
    note_write_locked(nullptr);
  }
  void work();
  void finish(Run& run, const RunOutcome& outcome);
  // Takes a case the run reports (its schedule grown) as the run's, into the registry too; a
  // registry failure is logged, the run going on with it (the caller holds mutex_).
  void adopt_case(Run& run, const std::string& case_json);
  // The change checked against the run's case with all its changes (change_errors): the case
  // with it in its schedule as if taken at `step`, or the problems, by their pointers in the
  // patch (the caller holds mutex_).
  std::variant<Case, std::vector<CaseError>> steered_case(Run& run, const SteerRequest& request,
                                                          std::int64_t step) const;

  Config config_;
  Registry registry_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // Runs handed to the executor whose end it has not yet reported; the destructor waits for
  // them (a Slurm run ends as stopped, left to go on, once detached).
  std::size_t handed_over_ = 0;
  std::condition_variable all_ended_;
  std::map<std::string, std::unique_ptr<Run>> runs_;
  std::map<std::string, std::string> by_key_;  // idempotency key -> run id
  std::deque<std::string> queue_;
  std::uint64_t next_id_ = 1;
  std::atomic<bool> stopping_ = false;
  int recovered_ = 0, unrecoverable_ = 0;
  Reconciliation reconciliation_;
  std::set<std::string> removing_;       // runs removed whose directories are being removed
  std::size_t reserved_study_runs_ = 0;  // made by reserve_study_runs, not yet admitted
  // The registry's last failed write while no write has succeeded since, and the runs whose
  // state it holds older than the run's (written again when the registry takes writes again,
  // so that a run that failed on a full disk is not run again after a restart).
  std::optional<std::string> registry_failure_;
  std::set<std::string> unrecorded_;
  std::chrono::steady_clock::time_point last_probe_{};
  std::vector<std::jthread> workers_;
};

}  // namespace riser::server
