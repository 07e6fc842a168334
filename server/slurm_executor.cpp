#include "server/slurm_executor.hpp"

#include <cstdio>
#include <stdexcept>

#include "server/in_process_executor.hpp"
#include "server/subprocess.hpp"
#include "sim/case/case_json.hpp"
#include "sim/core/text_file.hpp"
#include "sim/output/atomic_file.hpp"
#include "sim/output/results.hpp"
#include "sim/run/progress_file.hpp"
#include "sim/run/run_directory.hpp"
#include "sim/run/series_csv.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\r'))
    text.pop_back();
  return text;
}

std::optional<int> exit_code_in(const fs::path& directory) {
  const std::optional<std::string> text = read_text_file(directory / "exit-code");
  if (!text) return std::nullopt;
  try {
    return std::stoi(*text);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The scalar series of a series.csv as a SeriesTable, so that the run manager keeps a Slurm run's
// latest values as it does a local run's.
SeriesTable table_of(const SeriesCsv& csv) {
  SeriesTable table;
  for (std::size_t c = 1; c < csv.columns.size(); ++c)
    table.add_column(csv.columns[c].name, csv.columns[c].unit, "");
  for (const std::vector<double>& row : csv.rows) {
    table.begin_record(row[0]);
    for (std::size_t c = 1; c < row.size(); ++c)
      table.set(c - 1, row[c]);
  }
  return table;
}

}  // namespace

std::string SlurmExecutor::submit(const Case& c, const fs::path& directory, bool resume) const {
  output::write_text_atomically(directory / "case.json", write_case_json(c));
  output::write_text_atomically(
      directory / "job.sh",
      slurm_job_script(settings_.riser, directory, resume, settings_.threads_per_run));
  fs::remove(directory / "exit-code");
  fs::remove(directory / "progress.json");
  std::vector<std::string> argv = {"sbatch",
                                   "--parsable",
                                   "--job-name=riser-" + directory.filename().string(),
                                   "--chdir=" + directory.string(),
                                   "--output=" + (directory / "slurm.out").string(),
                                   "--ntasks=1",
                                   "--cpus-per-task=" + std::to_string(settings_.threads_per_run)};
  argv.insert(argv.end(), settings_.sbatch_options.begin(), settings_.sbatch_options.end());
  argv.push_back((directory / "job.sh").string());
  const CommandResult result = run_command(argv, settings_.command_timeout);
  const std::optional<std::string> job = job_id_from_sbatch(result.out);
  if (result.exit_status != 0 || !job)
    throw std::runtime_error("sbatch refused the run's job: " +
                             trimmed(result.err.empty() ? result.out : result.err));
  output::write_text_atomically(directory / "slurm-job", *job + "\n");
  return *job;
}

void SlurmExecutor::signal_stop(const std::string& job) const {
  // A job still pending is cancelled (its run has not started); a running one is signalled, every
  // process of it (--full: the batch script's child too), and riser run stops at its next step
  // with a checkpoint. A signal to a pending job is refused, and scancel retries it for half a
  // minute, so each call names the state it acts in and does nothing in another.
  run_command({"scancel", "--state=PENDING", job}, settings_.command_timeout);
  run_command({"scancel", "--state=RUNNING", "--full", "--signal=TERM", job},
              settings_.command_timeout);
}

SlurmJobInfo SlurmExecutor::job_info(const std::string& job) const {
  return parse_scontrol_job(
      run_command({"scontrol", "--oneliner", "show", "job", job}, settings_.command_timeout).out);
}

struct SlurmExecutor::Followed {
  std::string job;
  RunOptions options;
  Ended ended;
  bool stop_requested = false;
  std::size_t snapshots = 0;
  RunProgress progress;
  // The series are read again only when series.csv has grown.
  std::optional<SeriesTable> series;
  std::uintmax_t series_bytes = 0;

  void report_progress() {
    const fs::path& directory = options.directory;
    if (const std::optional<std::string> text = read_text_file(directory / "progress.json"))
      if (const std::optional<RunProgress> read = read_progress_file(*text)) progress = *read;
    if (!options.on_progress || progress.total_steps <= 0) return;
    std::error_code ignored;
    if (const std::uintmax_t bytes = fs::file_size(directory / "series.csv", ignored);
        !ignored && bytes != series_bytes) {
      series_bytes = bytes;
      if (const std::optional<std::string> text = read_text_file(directory / "series.csv"))
        if (const std::optional<SeriesCsv> csv = read_series_csv(*text); csv && !csv->rows.empty())
          series = table_of(*csv);
    }
    progress.series = series ? &*series : nullptr;
    options.on_progress(progress);
    progress.series = nullptr;
  }

  void offer_frame() {
    if (!options.on_frame) return;
    const std::size_t now = snapshot_files(options.directory).size();
    if (now == snapshots || (options.frame_due && !options.frame_due())) return;
    snapshots = now;
    if (std::optional<Frame> frame = last_snapshot_frame(options.directory))
      options.on_frame(std::move(*frame));
  }
};

void SlurmExecutor::start(const Case& c, RunOptions options, Ended ended) {
  const fs::path directory = options.directory;
  fs::create_directories(directory);
  std::string job = trimmed(read_text_file(directory / "slurm-job").value_or(""));
  const std::string state = job.empty() ? "" : queue_->next_state(job);
  // Followed again by its watch below, or, ended, replaced by a new job.
  if (!job.empty()) queue_->forget(job);
  // No job followed, or one that ended with no word of how (its exit-code file) : a new job.
  if (job.empty() || (!is_live_job_state(state) && !exit_code_in(directory))) {
    const bool resume = options.resume && fs::exists(directory / "checkpoint.bin");
    job = submit(c, directory, resume);
  }
  std::fprintf(stderr, "riserd: %s is Slurm job %s\n", directory.filename().c_str(), job.c_str());
  auto run = std::make_shared<Followed>();
  run->job = job;
  run->options = std::move(options);
  run->ended = std::move(ended);
  run->snapshots = snapshot_files(directory).size();
  queue_->watch(job, [this, run](const std::string& now) { return look_at(*run, now); });
}

bool SlurmExecutor::look_at(Followed& run, const std::string& state) const {
  RunOutcome outcome;
  try {
    if (detached_) {
      outcome.status = RunStatus::stopped;
    } else if (is_live_job_state(state)) {
      if (!run.stop_requested && run.options.should_stop && run.options.should_stop()) {
        signal_stop(run.job);
        run.stop_requested = true;
      }
      run.report_progress();
      run.offer_frame();
      return true;
    } else {
      outcome = outcome_of(run);
    }
  } catch (const std::exception& error) {
    outcome.status = RunStatus::failed;
    outcome.reason = std::string("following Slurm job ") + run.job + ": " + error.what();
  }
  run.ended(outcome);
  return false;
}

RunOutcome SlurmExecutor::outcome_of(Followed& run) const {
  const fs::path& directory = run.options.directory;
  run.report_progress();
  const std::optional<int> exit_code = exit_code_in(directory);
  const std::string reason =
      output::read_results_attribute(directory / "results.h5", "reason").value_or("");
  // Slurm's word is needed only for an end that riser run did not report as success.
  const SlurmJobInfo info = exit_code == 0 ? SlurmJobInfo{} : job_info(run.job);
  RunOutcome outcome = job_outcome(exit_code, run.stop_requested, run.job, info, reason);
  outcome.steps = run.progress.steps;
  outcome.time_s = run.progress.time_s;
  outcome.wall_s = run.progress.wall_s;
  if (run.options.on_frame)
    if (std::optional<Frame> frame = last_snapshot_frame(directory))
      run.options.on_frame(std::move(*frame));
  // Its end is read: a later start for this directory submits a new job.
  fs::remove(directory / "slurm-job");
  fs::remove(directory / "exit-code");
  return outcome;
}

std::optional<Frame> SlurmExecutor::last_frame(const fs::path& directory) {
  return last_snapshot_frame(directory);
}

}  // namespace riser::server
