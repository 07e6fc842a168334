#include "sim/cli/study_command.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "sim/core/text_file.hpp"
#include "sim/output/atomic_file.hpp"
#include "sim/output/results.hpp"
#include "sim/output/study_results.hpp"
#include "sim/run/case_run.hpp"
#include "sim/study/study.hpp"
#include "sim/study/study_aggregate.hpp"

namespace riser::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitInvalid = 2;
constexpr int kExitRunFailed = 3;
constexpr int kExitStopped = 4;

// A directory name from a study or member name: letters, digits, '-', '_' and '.', the rest '_'.
std::string directory_name(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_' || c == '.';
    out += plain ? c : '_';
  }
  return out.empty() ? "study" : out;
}

volatile std::sig_atomic_t g_stop_requested = 0;

void request_stop(int /*signal*/) {
  g_stop_requested = 1;
}

constexpr std::string_view kStudyUsage =
    "usage: riser study STUDY.json [--jobs N] [--dir DIR] [--resume] [--quiet]\n";

}  // namespace

int study(std::vector<std::string_view> args) {
  std::optional<fs::path> file;
  std::optional<fs::path> directory;
  int jobs = 1;
  bool quiet = false;
  bool resume = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if ((a == "--jobs" || a == "--dir") && i + 1 < args.size()) {
      const std::string value(args[++i]);
      if (a == "--dir") {
        directory = value;
        continue;
      }
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || n < 1 || n > 64) {
        std::fprintf(stderr, "riser study: --jobs %s: expected an integer in [1, 64]\n",
                     value.c_str());
        return kExitUsage;
      }
      jobs = static_cast<int>(n);
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--resume") {
      resume = true;
    } else if (!a.starts_with("--") && !file) {
      file = fs::path(std::string(a));
    } else {
      std::fprintf(stderr, "riser study: unknown option or missing value: %s\n%s",
                   std::string(a).c_str(), kStudyUsage.data());
      return kExitUsage;
    }
  }
  if (!file) {
    std::fprintf(stderr, "%s", kStudyUsage.data());
    return kExitUsage;
  }
  const std::optional<std::string> text = read_text_file(*file);
  if (!text) {
    std::fprintf(stderr, "riser study: cannot read %s\n", file->string().c_str());
    return kExitInvalid;
  }
  const StudyParseResult parsed = parse_study(*text);
  if (!parsed.ok()) {
    for (const CaseError& error : parsed.errors)
      std::fprintf(stderr, "riser study: %s: %s\n", file->string().c_str(),
                   error.to_string().c_str());
    return kExitInvalid;
  }
  const Study& s = *parsed.value;
  const fs::path root = directory.value_or(fs::path("runs") / directory_name(s.name));
  const std::vector<StudyRun> runs = s.runs();
  std::vector<StudyRunRecord> records(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const fs::path relative = fs::path("member-" + std::to_string(runs[k].member)) /
                              ("seed-" + std::to_string(runs[k].seed));
    records[k] = {runs[k].member, runs[k].seed, false, "queued", "", relative.generic_string(),
                  root / relative};
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::atomic<std::size_t> next = 0;
  std::atomic<std::size_t> done = 0;
  std::mutex report;
  const auto work = [&] {
    for (std::size_t k = next++; k < runs.size() && g_stop_requested == 0; k = next++) {
      StudyRunRecord& record = records[k];
      RunOptions options;
      options.directory = record.directory;
      options.should_stop = [] { return g_stop_requested != 0; };
      const bool earlier_succeeded =
          resume &&
          output::read_results_attribute(options.directory / "results.h5", "status") == "succeeded";
      options.resume = resume && fs::exists(options.directory / "checkpoint.bin");
      try {
        const RunOutcome outcome =
            earlier_succeeded ? RunOutcome{} : run_case(runs[k].spec, options);
        record.succeeded = outcome.status == RunStatus::succeeded;
        record.state = std::string(status_name(outcome.status));
        record.reason = outcome.reason;
      } catch (const std::exception& error) {
        record.state = "failed";
        record.reason = error.what();
      }
      const std::lock_guard lock(report);
      ++done;
      if (!quiet) {
        std::fprintf(stderr, "riser study: [%zu/%zu] %s, seed %lld: %s%s%s%s\n", done.load(),
                     runs.size(), s.members[runs[k].member].name.c_str(),
                     static_cast<long long>(runs[k].seed), record.state.c_str(),
                     earlier_succeeded ? " (earlier)" : "", record.reason.empty() ? "" : ": ",
                     record.reason.c_str());
      }
    }
  };
  {
    std::vector<std::jthread> workers;
    for (int w = 0; w < std::min<int>(jobs, static_cast<int>(runs.size())); ++w)
      workers.emplace_back(work);
  }
  const output::StudyResults results = aggregate_study(s, *text, records);
  fs::create_directories(root);
  output::write_text_atomically(root / "summary.json", study_summary_json(results, records));
  output::write_text_atomically(root / "summary.csv", study_summary_csv(results));
  output::write_study_results(root / "results.h5", results);
  const bool stopped = g_stop_requested != 0;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!quiet)
    std::fprintf(stderr, "riser study: %s: %zu runs, summary in %s\n", s.name.c_str(), runs.size(),
                 (root / "summary.json").string().c_str());
  if (stopped) {
    std::fprintf(stderr, "riser study: stopped; continue with: riser study %s --dir %s --resume\n",
                 file->string().c_str(), root.string().c_str());
    return kExitStopped;
  }
  const bool all_succeeded = std::all_of(records.begin(), records.end(),
                                         [](const StudyRunRecord& r) { return r.succeeded; });
  return all_succeeded ? kExitOk : kExitRunFailed;
}

}  // namespace riser::cli
