#include "server/run_manager.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <utility>

#include "server/unix_time.hpp"
#include "sim/case/case_json.hpp"
#include "sim/case/case_schedule.hpp"
#include "sim/case/step_count.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;

std::string progress_for_registry(const RunProgressView& p) {
  return nlohmann::json{{"time_s", p.time_s},
                        {"end_s", p.end_s},
                        {"steps", p.steps},
                        {"total_steps", p.total_steps},
                        {"wall_s", p.wall_s}}
      .dump();
}

RunProgressView progress_from_registry(const std::string& text) {
  RunProgressView p;
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (!json.is_object()) return p;
  p.time_s = json.value("time_s", 0.0);
  p.end_s = json.value("end_s", 0.0);
  p.steps = json.value("steps", std::int64_t{0});
  p.total_steps = json.value("total_steps", std::int64_t{0});
  p.wall_s = json.value("wall_s", 0.0);
  return p;
}

std::uint64_t id_number(const std::string& id) {
  std::uint64_t number = 0;
  std::sscanf(id.c_str(), "run-%llu", reinterpret_cast<unsigned long long*>(&number));
  return number;
}

// Run ids as submit makes them ("run-000042"): nothing else may name a directory under runs/.
bool is_run_id(std::string_view id) {
  constexpr std::string_view prefix = "run-";
  return id.size() > prefix.size() && id.starts_with(prefix) &&
         std::all_of(id.begin() + prefix.size(), id.end(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

// Removes a run directory that has no registry row, and says so in the log.
void remove_orphan(const fs::path& orphan) {
  std::error_code ignored;
  fs::remove_all(orphan, ignored);
  std::fprintf(stderr,
               "riserd: removed %s, a run directory without a registry row (a delete that was "
               "interrupted)\n",
               orphan.string().c_str());
}

// A run's steering state changes with each change in its case's schedule, and only so.
std::string steering_etag(std::size_t changes) {
  return "\"steer-" + std::to_string(changes) + "\"";
}
std::string steering_etag(const Case& c) {
  return steering_etag(c.schedule.changes.size());
}

// Whether an If-Match header (RFC 9110 section 13.1.1: "*" or a list of entity tags, compared
// strongly, so a weak one never matches) lets a change of a run whose ETag is `etag` through.
bool if_match_allows(std::string_view header, std::string_view etag) {
  std::size_t start = 0;
  while (start <= header.size()) {
    const std::size_t comma = std::min(header.find(',', start), header.size());
    std::string_view tag = header.substr(start, comma - start);
    while (!tag.empty() && (tag.front() == ' ' || tag.front() == '\t'))
      tag.remove_prefix(1);
    while (!tag.empty() && (tag.back() == ' ' || tag.back() == '\t'))
      tag.remove_suffix(1);
    if (tag == "*" || tag == etag) return true;
    start = comma + 1;
  }
  return false;
}

RunManager::Config with_executor(RunManager::Config config) {
  if (!config.executor) throw std::invalid_argument("RunManager::Config::executor is required");
  return config;
}

}  // namespace

RunManager::RunManager(Config config)
    : config_(with_executor(std::move(config))),
      registry_((fs::create_directories(config_.data_dir), config_.data_dir / "registry.sqlite")) {
  recover();
  remove_orphaned_directories();
  for (int k = 0; k < config_.workers; ++k)
    workers_.emplace_back([this] { work(); });
}

RunManager::~RunManager() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  config_.executor->detach();
  wake_.notify_all();
  {
    std::unique_lock lock(mutex_);
    all_ended_.wait(lock, [this] { return handed_over_ == 0; });
  }
  workers_.clear();  // joins
}

void RunManager::recover() {
  for (const RegistryRecord& record : registry_.all()) {
    auto run = std::make_unique<Run>();
    run->status.id = record.id;
    run->status.directory = record.directory;
    run->status.reason = record.reason;
    run->status.created_s = record.created_s;
    run->status.case_json = record.case_json;
    run->status.study_id = record.study_id;
    const nlohmann::json stored = nlohmann::json::parse(record.case_json, nullptr, false);
    if (stored.is_object()) run->status.case_name = stored.value("name", "");
    // An ended run's case is not read back; its ETag counts the changes in the stored text.
    const nlohmann::json::json_pointer changes("/schedule/changes");
    run->status.steering_etag =
        steering_etag(stored.is_object() && stored.contains(changes) && stored[changes].is_array()
                          ? stored[changes].size()
                          : 0);
    run->idempotency_key = record.idempotency_key;
    run->request_digest = record.request_digest;
    run->progress = progress_from_registry(record.progress_json);
    run->wall_before_s = run->progress.wall_s;
    run->frames = std::make_shared<FrameSlot>(config_.viewers_per_run);
    const std::optional<RunState> stored_state = state_named(record.state);
    run->status.state = stored_state.value_or(RunState::failed);
    if (!stored_state) {
      run->status.reason = "the registry held an unknown state \"" + record.state + "\"";
      record_state(*run);
    }
    if (!fs::exists(run->status.directory) && next(run->status.state, RunEvent::results_lost)) {
      ++reconciliation_.runs_without_directory_at_start;
      run->status.reason =
          "its run directory was gone when riserd started (removed outside "
          "riserd); its results are lost";
      std::fprintf(stderr, "riserd: %s was %s, but %s is gone: marked failed\n", record.id.c_str(),
                   record.state.c_str(), record.directory.c_str());
      apply(*run, RunEvent::results_lost);
    }
    if (!is_terminal(run->status.state)) {
      ++recovered_;
      CaseParseResult parsed = parse_case(record.case_json, config_.limits);
      if (parsed.ok()) {
        run->spec = std::move(*parsed.value);
        run->status.steering_etag = steering_etag(run->spec);
        run->resume = fs::exists(run->status.directory / "checkpoint.bin");
        apply(*run, RunEvent::restarted);
      } else {
        ++unrecoverable_;
        run->status.reason = "could not resume after a restart: the case no longer validates: " +
                             parsed.errors.front().to_string();
        apply(*run, RunEvent::case_unreadable);
      }
    }
    if (!run->idempotency_key.empty()) by_key_[run->idempotency_key] = record.id;
    next_id_ = std::max(next_id_, id_number(record.id) + 1);
    run->frames->publish_status(status_of(*run));
    runs_.emplace(record.id, std::move(run));
  }
}

void RunManager::remove_orphaned_directories() {
  std::set<fs::path> owned;
  std::error_code error;
  for (const auto& [id, run] : runs_)
    owned.insert(fs::weakly_canonical(run->status.directory, error));
  std::vector<fs::path> orphans;
  const fs::path runs = config_.data_dir / "runs";
  for (auto entry = fs::directory_iterator(runs, error);
       !error && entry != fs::directory_iterator(); entry.increment(error)) {
    if (is_run_id(entry->path().filename().string()) &&
        !owned.contains(fs::weakly_canonical(entry->path(), error)))
      orphans.push_back(entry->path());
  }
  for (const fs::path& orphan : orphans) {
    remove_orphan(orphan);
    ++reconciliation_.orphans_removed_at_start;
  }
}

void RunManager::record_state(Run& run) {
  RunProgressView progress;
  {
    const std::lock_guard guard(run.progress_mutex);
    progress = run.progress;
  }
  try {
    registry_.set_state(run.status.id, std::string(state_name(run.status.state)), run.status.reason,
                        progress_for_registry(progress));
    unrecorded_.erase(run.status.id);
    registry_failure_.reset();
  } catch (const RegistryError& error) {
    // The run goes on in memory, and its state is written again once the registry takes writes.
    std::fprintf(stderr, "riserd: %s\n", error.what());
    unrecorded_.insert(run.status.id);
    registry_failure_ = error.what();
  }
}

void RunManager::record_unrecorded() {
  const std::set<std::string> pending = unrecorded_;
  for (const std::string& id : pending) {
    if (Run* run = find(id))
      record_state(*run);
    else
      unrecorded_.erase(id);
    if (registry_failure_) return;
  }
}

void RunManager::note_registry_write(const RegistryError* failure) {
  const std::lock_guard lock(mutex_);
  note_write_locked(failure);
}

void RunManager::note_write_locked(const RegistryError* failure) {
  if (failure != nullptr)
    registry_failure_ = failure->what();
  else if (unrecorded_.empty())
    registry_failure_.reset();
}

RunManager::Storage RunManager::storage() {
  Storage storage;
  std::error_code error;
  storage.free_bytes = fs::space(config_.data_dir, error).available;
  const std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (registry_failure_ && now - last_probe_ >= std::chrono::seconds(1)) {
    last_probe_ = now;
    try {
      registry_.probe_write();
      registry_failure_.reset();
      record_unrecorded();
    } catch (const RegistryError& failure) {
      registry_failure_ = failure.what();
    }
  }
  storage.registry_writable = !registry_failure_;
  storage.registry_error = registry_failure_.value_or("");
  return storage;
}

RunManager::Run* RunManager::find(const std::string& id) const {
  const auto found = runs_.find(id);
  return found == runs_.end() ? nullptr : found->second.get();
}

std::size_t RunManager::queued(bool of_studies) const {
  return static_cast<std::size_t>(std::count_if(queue_.begin(), queue_.end(), [&](const auto& id) {
    return runs_.at(id)->status.study_id.empty() != of_studies;
  }));
}

std::pair<std::unique_ptr<RunManager::Run>, RegistryRecord> RunManager::make_run(
    const Case& c, std::string case_json, const SubmitRequest& request,
    const std::string& study_id) {
  char id[24];
  std::snprintf(id, sizeof id, "run-%06llu", static_cast<unsigned long long>(next_id_++));
  auto run = std::make_unique<Run>();
  run->status.id = id;
  run->status.directory = config_.data_dir / "runs" / id;
  run->status.created_s = unix_now();
  run->status.case_json = std::move(case_json);
  run->status.case_name = c.name;
  run->status.study_id = study_id;
  run->progress.end_s = c.time.end_s;
  run->progress.total_steps = step_count(c.time);
  run->spec = c;
  run->status.steering_etag = steering_etag(c);
  run->frames = std::make_shared<FrameSlot>(config_.viewers_per_run);
  run->idempotency_key = request.idempotency_key;
  run->request_digest = request.request_digest;
  run->frames->publish_status(status_of(*run));
  RegistryRecord record{id,
                        "queued",
                        run->status.case_json,
                        run->status.directory.string(),
                        "",
                        request.idempotency_key,
                        request.request_digest,
                        run->status.created_s,
                        progress_for_registry(run->progress),
                        study_id};
  return {std::move(run), std::move(record)};
}

void RunManager::add_run(std::unique_ptr<Run> run) {
  const std::string id = run->status.id;
  if (!run->idempotency_key.empty()) by_key_[run->idempotency_key] = id;
  runs_.emplace(id, std::move(run));
  queue_.push_back(id);
}

SubmitResult RunManager::submit(const Case& c, const SubmitRequest& request) {
  std::string case_json = write_case_json(c);
  std::unique_lock lock(mutex_);
  if (!request.idempotency_key.empty()) {
    if (const auto found = by_key_.find(request.idempotency_key); found != by_key_.end()) {
      const Run& earlier = *runs_.at(found->second);
      return {
          earlier.request_digest == request.request_digest ? Submit::replayed : Submit::key_reused,
          found->second};
    }
  }
  if (queued(false) >= config_.queue_limit) return {Submit::queue_full, ""};
  // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
  std::pair<std::unique_ptr<Run>, RegistryRecord> made =
      make_run(c, std::move(case_json), request, "");
  write_registry([&] { registry_.put(made.second); });
  const std::string id = made.first->status.id;
  add_run(std::move(made.first));
  lock.unlock();
  wake_.notify_one();
  return {Submit::accepted, id};
}

RunManager::StudyRuns::StudyRuns(StudyRuns&& other) noexcept
    : manager_(std::exchange(other.manager_, nullptr)),
      runs_(std::move(other.runs_)),
      records_(std::move(other.records_)) {}

std::vector<std::string> RunManager::StudyRuns::ids() const {
  std::vector<std::string> ids;
  for (const RegistryRecord& record : records_)
    ids.push_back(record.id);
  return ids;
}

RunManager::StudyRuns::~StudyRuns() {
  if (manager_ == nullptr) return;
  const std::lock_guard lock(manager_->mutex_);
  manager_->reserved_study_runs_ -= runs_.size();
}

std::optional<RunManager::StudyRuns> RunManager::reserve_study_runs(const std::vector<Case>& cases,
                                                                    const std::string& study_id) {
  // The cases' JSON before the lock, which a thousand of them would hold for a while.
  std::vector<std::string> case_jsons;
  for (const Case& c : cases)
    case_jsons.push_back(write_case_json(c));
  const std::lock_guard lock(mutex_);
  if (queued(true) + reserved_study_runs_ + cases.size() > config_.study_queue_limit)
    return std::nullopt;
  StudyRuns reserved(*this);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    auto [run, record] = make_run(cases[k], std::move(case_jsons[k]), {}, study_id);
    reserved.records_.push_back(std::move(record));
    reserved.runs_.push_back(std::move(run));
  }
  reserved_study_runs_ += cases.size();
  return reserved;
}

void RunManager::admit_study_runs(StudyRuns runs) {
  {
    const std::lock_guard lock(mutex_);
    reserved_study_runs_ -= runs.runs_.size();
    runs.manager_ = nullptr;
    for (std::unique_ptr<Run>& run : runs.runs_)
      add_run(std::move(run));
  }
  wake_.notify_all();
}

Control RunManager::apply(Run& run, RunEvent event) {
  const std::optional<RunTransition> transition = next(run.status.state, event);
  if (!transition) return Control::conflict;
  switch (transition->effect) {
    case RunEffect::none:
    case RunEffect::remove_run:  // remove() erases the run once the table allows it
      break;
    case RunEffect::enter_queue:
      queue_.push_back(run.status.id);
      wake_.notify_one();
      break;
    case RunEffect::leave_queue:
      std::erase(queue_, run.status.id);
      break;
    case RunEffect::ask_to_stop_for_pause:
      run.pause_requested = true;
      break;
    case RunEffect::ask_to_stop_for_cancel:
      run.cancel_requested = true;
      break;
    case RunEffect::withdraw_pause_request:
      run.pause_requested = false;
      break;
  }
  if (transition->to != run.status.state) {
    run.status.state = transition->to;
    record_state(run);
    run.frames->publish_status(status_of(run));
  }
  return Control::ok;
}

Control RunManager::control(const std::string& id, RunEvent event) {
  const std::lock_guard lock(mutex_);
  Run* run = find(id);
  return run == nullptr ? Control::not_found : apply(*run, event);
}

Control RunManager::pause(const std::string& id) {
  return control(id, RunEvent::pause);
}

Control RunManager::resume(const std::string& id) {
  return control(id, RunEvent::resume);
}

Control RunManager::cancel(const std::string& id) {
  return control(id, RunEvent::cancel);
}

std::variant<Case, std::vector<CaseError>> RunManager::steered_case(Run& run,
                                                                    const SteerRequest& request,
                                                                    std::int64_t step) const {
  const std::vector<ScheduledChange>& made = run.spec.schedule.changes;
  const bool extends = run.changed_patches.size() <= made.size() &&
                       std::equal(run.changed_patches.begin(), run.changed_patches.end(),
                                  made.begin(), [](const std::string& patch, const auto& change) {
                                    return patch == change.patch_json;
                                  });
  if (!extends || run.changed_json.empty()) {
    run.changed_json = changed_case_json(run.spec, 0);
    run.changed_patches.clear();
  }
  for (std::size_t k = run.changed_patches.size(); k < made.size(); ++k) {
    run.changed_json = merge_patch(run.changed_json, made[k].patch_json);
    run.changed_patches.push_back(made[k].patch_json);
  }
  std::vector<CaseError> problems =
      change_errors(run.changed_json, run.spec, request.patch, config_.limits);
  if (!problems.empty()) return problems;
  Case next = run.spec;
  std::vector<ScheduledChange>& changes = next.schedule.changes;
  const auto at = std::upper_bound(
      changes.begin(), changes.end(), step,
      [](std::int64_t s, const ScheduledChange& change) { return s < change.step; });
  changes.insert(at, ScheduledChange{step, std::nullopt, request.patch, request.origin});
  return next;
}

SteerResult RunManager::steer(const std::string& id, const SteerRequest& request,
                              std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  Run* found = find(id);
  if (found == nullptr) return {.outcome = Steer::not_found};
  Run& run = *found;
  SteerResult result{.etag = run.status.steering_etag};
  if (is_terminal(run.status.state)) {
    result.outcome = Steer::conflict;
    result.detail = "run " + id + " is " + std::string(state_name(run.status.state)) +
                    "; only a queued, running or paused run can be steered";
    return result;
  }
  const bool running = run.status.state == RunState::running;
  if (running && !config_.executor->steers_running_runs()) {
    result.outcome = Steer::conflict;
    result.detail = "run " + id +
                    " computes as a Slurm job, which takes changes only while it is queued or "
                    "paused: pause it, change it, resume it";
    return result;
  }
  if (request.if_match && !if_match_allows(*request.if_match, result.etag)) {
    result.outcome = Steer::precondition_failed;
    result.detail = "If-Match is " + *request.if_match + "; the run's steering ETag is " +
                    result.etag + " (another change came first)";
    return result;
  }
  if (run.steering_busy) {
    result.outcome = Steer::busy;
    result.detail = "another change is on its way into run " + id;
    return result;
  }
  RunProgressView progress;
  {
    const std::lock_guard guard(run.progress_mutex);
    progress = run.progress;
  }
  std::variant<Case, std::vector<CaseError>> checked = steered_case(run, request, progress.steps);
  if (auto* errors = std::get_if<std::vector<CaseError>>(&checked)) {
    result.outcome = Steer::invalid;
    result.errors = std::move(*errors);
    return result;
  }
  if (!running) {
    const Case& next = std::get<Case>(checked);
    const std::string case_json = write_case_json(next);
    write_registry([&] { registry_.set_case(id, case_json); });
    run.spec = next;
    run.status.case_json = case_json;
    run.status.steering_etag = steering_etag(next);
    run.frames->publish_status(status_of(run));
    return {.outcome = Steer::taken,
            .etag = run.status.steering_etag,
            .step = progress.steps,
            .time_s = progress.time_s};
  }
  run.steering_busy = true;
  std::unique_lock steering(run.steering_mutex);
  run.live_result.reset();
  run.live_missed = false;
  run.live_change = SteeringChange{request.patch, request.origin};
  lock.unlock();
  const auto heard = [&run] { return run.live_result.has_value(); };
  if (!run.steering_heard.wait_for(steering, wait, heard) && run.live_change) {
    run.live_change.reset();
    steering.unlock();
    lock.lock();
    run.steering_busy = false;
    result.outcome = Steer::not_reached;
    result.detail = "run " + id + " reached no step boundary within " +
                    std::to_string(wait.count()) + " ms; nothing was changed";
    return result;
  }
  run.steering_heard.wait(steering, heard);
  const SteeringTaken taken = *run.live_result;
  const bool missed = run.live_missed;
  steering.unlock();
  lock.lock();
  run.steering_busy = false;
  result.etag = run.status.steering_etag;
  if (missed) {
    result.outcome = Steer::not_reached;
    result.detail = taken.error;
    return result;
  }
  if (!taken.error.empty()) {
    result.outcome = Steer::invalid;
    result.errors = {{"", taken.error}};
    return result;
  }
  result.outcome = Steer::taken;
  result.step = taken.step;
  result.time_s = taken.time_s;
  return result;
}

void RunManager::adopt_case(Run& run, const std::string& case_json) {
  // The run checked each change as it took it.
  CaseParseResult parsed = parse_case(case_json, {}, ScheduleChecks::ramps_only);
  if (!parsed.ok()) {
    std::fprintf(stderr, "riserd: %s reported a case that does not read back: %s\n",
                 run.status.id.c_str(), parsed.errors.front().to_string().c_str());
    return;
  }
  run.spec = std::move(*parsed.value);
  run.status.case_json = case_json;
  run.status.steering_etag = steering_etag(run.spec);
  try {
    write_registry([&] { registry_.set_case(run.status.id, case_json); });
  } catch (const RegistryError& error) {
    // The run's checkpoint holds the case too, and a resume takes the longer of the two.
    std::fprintf(stderr, "riserd: %s\n", error.what());
  }
  run.frames->publish_status(status_of(run));
}

Control RunManager::remove(const std::string& id) {
  std::unique_ptr<Run> removed;
  {
    const std::lock_guard lock(mutex_);
    const auto found = runs_.find(id);
    if (found == runs_.end()) {
      // A run removed a moment ago whose directory is still going is not an orphan.
      const fs::path orphan = config_.data_dir / "runs" / id;
      if (!is_run_id(id) || removing_.contains(id) || !fs::exists(orphan))
        return Control::not_found;
      remove_orphan(orphan);
      ++reconciliation_.orphans_removed_by_delete;
      return Control::ok;
    }
    // A PATCH still waiting for the run's answer holds the run until it has one.
    if (!next(found->second->status.state, RunEvent::remove) || found->second->steering_busy)
      return Control::conflict;
    write_registry([&] { registry_.remove(id); });  // a throw changes nothing
    apply(*found->second, RunEvent::remove);
    if (!found->second->idempotency_key.empty()) by_key_.erase(found->second->idempotency_key);
    removed = std::move(found->second);
    runs_.erase(found);
    removing_.insert(id);
    removed->frames->publish_removed();
  }
  std::error_code ignored;
  fs::remove_all(removed->status.directory, ignored);
  const std::lock_guard lock(mutex_);
  removing_.erase(id);
  return Control::ok;
}

RunRecord RunManager::status_of(const Run& run) const {
  RunRecord status = run.status;
  const std::lock_guard guard(run.progress_mutex);
  status.progress = run.progress;
  status.latest = run.latest;
  status.matrices = run.matrices;
  if (status.state != RunState::running) status.progress.eta_s.reset();
  return status;
}

std::optional<RunRecord> RunManager::status(const std::string& id) const {
  const std::lock_guard lock(mutex_);
  const Run* found = find(id);
  if (found == nullptr) return std::nullopt;
  return status_of(*found);
}

RunManager::Census RunManager::census() const {
  Census census;
  for (const RunState state : kRunStates)
    census.by_state[state] = 0;
  const std::lock_guard lock(mutex_);
  for (const auto& [id, run] : runs_) {
    ++census.by_state[run->status.state];
    if (run->status.state == RunState::running) {
      const std::lock_guard guard(run->progress_mutex);
      census.steps_per_s += run->progress.steps_per_s;
    }
  }
  return census;
}

std::vector<RunRecord> RunManager::list() const {
  const std::lock_guard lock(mutex_);
  std::vector<RunRecord> all;
  all.reserve(runs_.size());
  for (const auto& [id, run] : runs_)
    all.push_back(status_of(*run));
  return all;
}

Reconciliation RunManager::reconciliation() const {
  const std::lock_guard lock(mutex_);
  return reconciliation_;
}

std::size_t RunManager::queue_depth() const {
  const std::lock_guard lock(mutex_);
  return queue_.size();
}

std::shared_ptr<FrameSlot> RunManager::frames(const std::string& id) {
  std::shared_ptr<FrameSlot> slot;
  fs::path directory;
  {
    const std::lock_guard lock(mutex_);
    const Run* run = find(id);
    if (run == nullptr) return nullptr;
    slot = run->frames;
    if (!is_terminal(run->status.state) || slot->latest_sequence() != 0) return slot;
    directory = run->status.directory;
  }
  // An unreadable last snapshot leaves the stream without a frame; it still says it ended.
  if (std::optional<Frame> last = config_.executor->last_frame(directory))
    slot->publish(std::move(*last));
  return slot;
}

void RunManager::work() {
  while (true) {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    Run& run = *runs_.at(queue_.front());
    queue_.pop_front();
    apply(run, RunEvent::start);
    RunOptions options;
    options.directory = run.status.directory;
    options.threads = config_.threads_per_run;
    options.resume = run.resume;
    options.on_progress = [&run](const RunProgress& p) {
      const std::lock_guard guard(run.progress_mutex);
      RunProgressView& view = run.progress;
      view.time_s = p.time_s;
      view.end_s = p.end_s;
      view.steps = p.steps;
      view.total_steps = p.total_steps;
      view.wall_s = run.wall_before_s + p.wall_s;
      const std::int64_t done = p.steps - p.start_steps;
      if (p.wall_s > 0.0 && done > 0) {
        view.steps_per_s = static_cast<double>(done) / p.wall_s;
        view.sim_s_per_wall_s = view.steps_per_s * (p.time_s / static_cast<double>(p.steps));
        view.eta_s = static_cast<double>(p.total_steps - p.steps) / view.steps_per_s;
      }
      if (p.series != nullptr && p.series->records() != run.latest_records) {
        run.latest_records = p.series->records();
        run.latest.clear();
        for (const SeriesColumn& column : p.series->columns())
          run.latest.push_back({column.name, column.unit, column.values.back()});
        if (!run.matrices) {
          std::vector<SeriesMatrixInfo> matrices;
          for (const SeriesMatrix& m : p.series->matrices())
            matrices.push_back({m.name, m.unit, m.axis_name, m.axis_unit, m.axis});
          run.matrices = std::make_shared<const std::vector<SeriesMatrixInfo>>(std::move(matrices));
          run.frames->publish_series(run.latest, run.matrices);
        }
      }
    };
    // A run that outlives the daemon is left to go on when the daemon stops (detach).
    const bool stop_with_daemon = !config_.executor->outlives_daemon();
    options.should_stop = [this, &run, stop_with_daemon] {
      return run.pause_requested || run.cancel_requested || (stop_with_daemon && stopping_);
    };
    options.take_steering = [&run]() -> std::optional<SteeringChange> {
      const std::lock_guard guard(run.steering_mutex);
      return std::exchange(run.live_change, std::nullopt);
    };
    options.on_steered = [this, &run](const SteeringTaken& taken) {
      if (taken.error.empty()) {
        const std::lock_guard guard(mutex_);
        adopt_case(run, taken.case_json);
      }
      if (!taken.live) return;
      const std::lock_guard guard(run.steering_mutex);
      run.live_result = taken;
      run.steering_heard.notify_all();
    };
    const std::shared_ptr<FrameSlot> frames = run.frames;
    options.frame_due = [frames] { return frames->due(FrameSlot::Clock::now()); };
    options.on_frame = [frames](Frame frame) { frames->publish(std::move(frame)); };
    const Case spec = run.spec;
    ++handed_over_;
    lock.unlock();
    const auto ended = [this, &run](const RunOutcome& outcome) {
      const std::lock_guard guard(mutex_);
      finish(run, outcome);
      --handed_over_;
      all_ended_.notify_all();
    };
    try {
      config_.executor->start(spec, std::move(options), ended);
    } catch (const std::exception& error) {
      RunOutcome failed;
      failed.status = riser::RunStatus::failed;
      failed.reason = error.what();
      ended(failed);
    }
  }
}

void RunManager::finish(Run& run, const RunOutcome& outcome) {
  {
    const std::lock_guard guard(run.steering_mutex);
    if (run.live_change) {
      run.live_change.reset();
      run.live_result = SteeringTaken{.error =
                                          "the run stopped before a step boundary took the "
                                          "change; nothing was changed"};
      run.live_missed = true;
      run.steering_heard.notify_all();
    }
  }
  run.status.reason = outcome.reason;
  {
    const std::lock_guard guard(run.progress_mutex);
    run.progress.eta_s.reset();
    run.wall_before_s = run.progress.wall_s;
  }
  if (outcome.status == riser::RunStatus::succeeded) {
    apply(run, RunEvent::succeeded);
    return;
  }
  if (outcome.status == riser::RunStatus::failed) {
    apply(run, RunEvent::failed);
    return;
  }
  run.resume = true;
  if (run.cancel_requested) {
    apply(run, RunEvent::stopped_for_cancel);
  } else if (run.pause_requested || !stopping_) {
    apply(run, RunEvent::stopped_for_pause);
    // A resume that came after the run had seen the pause but before it stopped withdrew the
    // request: the pause took effect all the same, and the resume is carried out now.
    if (!run.pause_requested) apply(run, RunEvent::resume);
  } else {
    apply(run, RunEvent::stopped_for_shutdown);
  }
  run.pause_requested = false;
}
}  // namespace riser::server
