#pragma once

// The daemon's studies (sim/study): a study submitted over the API is validated as a whole, then
// every member x seed becomes an ordinary run of the run manager, queued all at once, which
// streams, pauses and opens in the viewer like any other. The study itself is a registry row (its
// JSON as submitted and its runs' ids), stored with its runs' rows in one transaction, and a
// directory, data_dir/studies/<id>/, for its results.h5. Its state, counts, progress and numbers
// are read from its runs whenever they are asked for.

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "server/registry.hpp"
#include "server/run_manager.hpp"
#include "sim/study/study.hpp"
#include "sim/study/study_aggregate.hpp"

namespace riser::server {

struct StudyRunView {
  std::size_t member = 0;
  std::int64_t seed = 0;
  std::string run_id;
  std::optional<RunRecord> run;  // none when the run was deleted on its own
};

struct StudyView {
  std::string id;
  Study study;
  std::string study_json;
  double created_s = 0.0;
  std::vector<StudyRunView> runs;  // in the order of Study::runs()
};

// A study's numbers from the runs that have succeeded so far.
struct StudyReport {
  output::StudyResults results;
  std::vector<StudyRunRecord> runs;
};

class StudyManager {
 public:
  // Reads the studies from the registry in the run manager's data directory; throws
  // RegistryError. A study stored in part by an older riserd is dropped, its runs cancelled.
  StudyManager(RunManager& runs, StudyLimits limits);

  // Throws RegistryError when the study cannot be stored, and then nothing of it exists.
  SubmitResult submit(const Study& study, const std::string& study_json,
                      const SubmitRequest& request = {});
  std::vector<StudyView> list() const;
  std::optional<StudyView> get(const std::string& id) const;
  // Cancels every run of the study that has not ended; conflict when all have.
  Control cancel(const std::string& id);
  // Removes a study whose runs have all ended, with its runs; conflict otherwise. Throws
  // RegistryError when the registry cannot record it (the runs removed before stay removed).
  Control remove(const std::string& id);
  // The study's numbers so far; none for an unknown id. They are computed again only when a run
  // of the study has changed state since the last time (a succeeded run's files do not change).
  std::optional<StudyReport> report(const std::string& id);
  // The study's results.h5 (data_dir/studies/<id>/), written anew from report(); none for an
  // unknown id.
  std::optional<std::filesystem::path> write_results(const std::string& id);
  const StudyLimits& limits() const { return limits_; }

 private:
  struct Entry {
    std::string id;
    Study study;
    std::string study_json;
    double created_s = 0.0;
    std::string idempotency_key, request_digest;
    std::vector<std::string> run_ids;
  };

  StudyView view_of(const Entry& entry) const;
  void recover();

  RunManager& runs_;
  StudyLimits limits_;
  Registry registry_;
  mutable std::mutex mutex_;
  std::mutex report_mutex_;  // guards reports_, and one results.h5 written at a time
  // By study: the runs' ids and states the report was made from, and the report.
  std::map<std::string, std::pair<std::string, StudyReport>> reports_;
  std::map<std::string, Entry> studies_;
  std::map<std::string, std::string> by_key_;
  std::uint64_t next_id_ = 1;
};

}  // namespace riser::server
