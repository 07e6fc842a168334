#include "server/study_manager.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "server/unix_time.hpp"
#include "sim/output/output_error.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;

std::uint64_t id_number(const std::string& id) {
  std::uint64_t number = 0;
  std::sscanf(id.c_str(), "study-%llu", reinterpret_cast<unsigned long long*>(&number));
  return number;
}

std::string ids_json(const std::vector<std::string>& ids) {
  return nlohmann::json(ids).dump();
}

std::vector<std::string> ids_from_json(const std::string& text) {
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  std::vector<std::string> ids;
  if (!json.is_array()) return ids;
  for (const nlohmann::json& id : json)
    if (id.is_string()) ids.push_back(id.get<std::string>());
  return ids;
}

}  // namespace

StudyManager::StudyManager(RunManager& runs, StudyLimits limits)
    : runs_(runs), limits_(std::move(limits)), registry_(runs.data_dir() / "registry.sqlite") {
  recover();
}

void StudyManager::recover() {
  const std::vector<RunRecord> all_runs = runs_.list();
  for (const StudyRegistryRecord& record : registry_.all_studies()) {
    next_id_ = std::max(next_id_, id_number(record.id) + 1);
    StudyParseResult parsed = parse_study(record.study_json, limits_);
    if (!parsed.ok()) {
      std::fprintf(stderr,
                   "riserd: study %s no longer validates (%s); its runs stay, as runs of their "
                   "own\n",
                   record.id.c_str(), parsed.errors.front().to_string().c_str());
      continue;
    }
    Entry entry{record.id,
                std::move(*parsed.value),
                record.study_json,
                record.created_s,
                record.idempotency_key,
                record.request_digest,
                ids_from_json(record.run_ids_json)};
    // riserd before 2026-12 stored a study's row first and its runs one commit each, so a crash
    // could leave part of a study. Its client was never answered: the study is dropped, and the
    // runs it did store are cancelled.
    if (entry.run_ids.size() != entry.study.runs().size()) {
      std::size_t stored = 0;
      for (const RunRecord& run : all_runs) {
        if (run.study_id != record.id) continue;
        ++stored;
        if (!is_terminal(run.state)) runs_.cancel(run.id);
      }
      std::fprintf(stderr,
                   "riserd: study %s was stored in part (%zu of its %zu runs) by a riserd that "
                   "crashed while storing it; it is dropped and those runs are cancelled\n",
                   record.id.c_str(), stored, entry.study.runs().size());
      registry_.remove_study(record.id);
      continue;
    }
    if (!entry.idempotency_key.empty()) by_key_[entry.idempotency_key] = record.id;
    studies_.emplace(record.id, std::move(entry));
  }
}

SubmitResult StudyManager::submit(const Study& study, const std::string& study_json,
                                  const SubmitRequest& request) {
  const std::lock_guard lock(mutex_);
  if (!request.idempotency_key.empty()) {
    if (const auto found = by_key_.find(request.idempotency_key); found != by_key_.end()) {
      const Entry& earlier = studies_.at(found->second);
      return {
          earlier.request_digest == request.request_digest ? Submit::replayed : Submit::key_reused,
          found->second};
    }
  }
  char id[24];
  std::snprintf(id, sizeof id, "study-%06llu", static_cast<unsigned long long>(next_id_));
  Entry entry{id, study, study_json, unix_now(), request.idempotency_key, request.request_digest,
              {}};
  std::vector<Case> cases;
  for (const StudyRun& run : study.runs())
    cases.push_back(run.spec);
  std::optional<RunManager::StudyRuns> reserved = runs_.reserve_study_runs(cases, entry.id);
  if (!reserved) return {Submit::queue_full, ""};
  entry.run_ids = reserved->ids();
  // One transaction on this manager's own connection, outside the run manager's lock: the
  // study is on disk with every run, or not at all, and nothing waits for the fsync meanwhile.
  try {
    registry_.put_study_with_runs({entry.id, study_json, entry.created_s, entry.idempotency_key,
                                   entry.request_digest, ids_json(entry.run_ids)},
                                  reserved->records());
  } catch (const RegistryError& failure) {
    runs_.note_registry_write(&failure);
    throw;
  }
  runs_.note_registry_write(nullptr);
  runs_.admit_study_runs(std::move(*reserved));
  ++next_id_;
  if (!entry.idempotency_key.empty()) by_key_[entry.idempotency_key] = entry.id;
  studies_.emplace(entry.id, std::move(entry));
  return {Submit::accepted, id};
}

StudyView StudyManager::view_of(const Entry& entry) const {
  StudyView view{entry.id, entry.study, entry.study_json, entry.created_s, {}};
  const std::vector<StudyRun> runs = entry.study.runs();
  for (std::size_t k = 0; k < runs.size() && k < entry.run_ids.size(); ++k)
    view.runs.push_back(
        {runs[k].member, runs[k].seed, entry.run_ids[k], runs_.status(entry.run_ids[k])});
  return view;
}

std::vector<StudyView> StudyManager::list() const {
  const std::lock_guard lock(mutex_);
  std::vector<StudyView> views;
  for (const auto& [id, entry] : studies_)
    views.push_back(view_of(entry));
  return views;
}

std::optional<StudyView> StudyManager::get(const std::string& id) const {
  const std::lock_guard lock(mutex_);
  const auto found = studies_.find(id);
  if (found == studies_.end()) return std::nullopt;
  return view_of(found->second);
}

Control StudyManager::cancel(const std::string& id) {
  const std::lock_guard lock(mutex_);
  const auto found = studies_.find(id);
  if (found == studies_.end()) return Control::not_found;
  bool any = false;
  for (const std::string& run : found->second.run_ids) {
    const std::optional<RunRecord> status = runs_.status(run);
    if (status && !is_terminal(status->state) && runs_.cancel(run) == Control::ok) any = true;
  }
  return any ? Control::ok : Control::conflict;
}

Control StudyManager::remove(const std::string& id) {
  const std::lock_guard lock(mutex_);
  const auto found = studies_.find(id);
  if (found == studies_.end()) return Control::not_found;
  for (const std::string& run : found->second.run_ids) {
    const std::optional<RunRecord> status = runs_.status(run);
    if (status && !is_terminal(status->state)) return Control::conflict;
  }
  for (const std::string& run : found->second.run_ids)
    runs_.remove(run);
  registry_.remove_study(id);
  if (!found->second.idempotency_key.empty()) by_key_.erase(found->second.idempotency_key);
  studies_.erase(found);
  {
    const std::lock_guard reports_lock(report_mutex_);
    reports_.erase(id);
  }
  std::error_code ignored;
  fs::remove_all(runs_.data_dir() / "studies" / id, ignored);
  return Control::ok;
}

std::optional<StudyReport> StudyManager::report(const std::string& id) {
  const std::optional<StudyView> view = get(id);
  if (!view) return std::nullopt;
  std::string made_from;
  StudyReport report;
  for (const StudyRunView& run : view->runs) {
    StudyRunRecord record{run.member, run.seed, false, "deleted", "", run.run_id, {}};
    if (run.run) {
      record.succeeded = run.run->state == RunState::succeeded;
      record.state = std::string(state_name(run.run->state));
      record.reason = run.run->reason;
      record.directory = run.run->directory;
    }
    made_from += record.run + " " + record.state + "\n";
    report.runs.push_back(std::move(record));
  }
  const std::lock_guard lock(report_mutex_);
  const auto cached = reports_.find(id);
  if (cached != reports_.end() && cached->second.first == made_from) return cached->second.second;
  report.results = aggregate_study(view->study, view->study_json, report.runs);
  reports_[id] = {made_from, report};
  return report;
}

std::optional<std::filesystem::path> StudyManager::write_results(const std::string& id) {
  const std::optional<StudyReport> made = report(id);
  if (!made) return std::nullopt;
  const fs::path directory = runs_.data_dir() / "studies" / id;
  const std::lock_guard lock(report_mutex_);
  fs::create_directories(directory);
  output::write_study_results(directory / "results.h5", made->results);
  return directory / "results.h5";
}

}  // namespace riser::server
