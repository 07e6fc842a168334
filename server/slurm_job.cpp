#include "server/slurm_job.hpp"

#include <algorithm>
#include <array>

namespace riser::server {
namespace {

// A word for a POSIX shell: in single quotes, each ' as '\''.
std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The value of `key=` in scontrol's one-line output, up to the next space.
std::string field(std::string_view out, std::string_view key) {
  const std::string needle = " " + std::string(key) + "=";
  std::size_t at = (" " + std::string(out)).find(needle);
  if (at == std::string::npos) return "";
  at += needle.size() - 1;
  const std::size_t end = out.find_first_of(" \n", at);
  return std::string(out.substr(at, end == std::string_view::npos ? end : end - at));
}

std::string slurm_words(const std::string& job_id, const SlurmJobInfo& job) {
  if (job.state.empty())
    return "Slurm no longer knows job " + job_id + " (it ended more than MinJobAge ago)";
  std::string words = "Slurm job " + job_id + " ended " + job.state;
  if (!job.reason.empty() && job.reason != "None") words += " (reason " + job.reason + ")";
  if (!job.exit_code.empty()) words += ", exit code " + job.exit_code;
  return words;
}

}  // namespace

std::string slurm_job_script(const std::filesystem::path& riser,
                             const std::filesystem::path& directory, bool resume, int threads) {
  const std::string dir = shell_quoted(directory.string());
  std::string script = "#!/bin/bash\n";
  script += "# riserd's job for the run in " + directory.string() + "\n";
  script += "trap 'true' TERM\n";
  script += shell_quoted(riser.string()) + " run --quiet " + dir + "/case.json --dir " + dir +
            " --progress-file " + dir + "/progress.json" + " --threads " + std::to_string(threads) +
            (resume ? " --resume" : "") + "\n";
  script += "echo $? > " + dir + "/exit-code.part && mv " + dir + "/exit-code.part " + dir +
            "/exit-code\n";
  return script;
}

std::optional<std::string> job_id_from_sbatch(std::string_view out) {
  const std::size_t end = out.find_first_of(";\n");
  const std::string_view id = out.substr(0, end);
  if (id.empty()) return std::nullopt;
  for (const char c : id)
    if (c < '0' || c > '9') return std::nullopt;
  return std::string(id);
}

SlurmJobInfo parse_scontrol_job(std::string_view out) {
  return {field(out, "JobState"), field(out, "Reason"), field(out, "ExitCode")};
}

bool is_live_job_state(std::string_view state) {
  static constexpr std::array<std::string_view, 10> live = {
      "PENDING",  "RUNNING",  "CONFIGURING", "COMPLETING", "SUSPENDED",
      "REQUEUED", "RESIZING", "SIGNALING",   "STAGE_OUT",  "REQUEUE_HOLD"};
  for (const std::string_view s : live)
    if (state == s) return true;
  return false;
}

RunOutcome job_outcome(std::optional<int> exit_code, bool stop_requested, const std::string& job_id,
                       const SlurmJobInfo& job, const std::string& reason) {
  constexpr int kRunFailed = 3, kStopped = 4;
  RunOutcome outcome;
  if (exit_code == 0) return outcome;
  outcome.status = RunStatus::failed;
  if (exit_code == kRunFailed) {
    outcome.reason =
        reason.empty() ? "riser run failed in Slurm job " + job_id + "; see slurm.out" : reason;
  } else if (stop_requested && (exit_code == kStopped || !exit_code)) {
    // Stopped at a step with a checkpoint, or cancelled before it started.
    outcome.status = RunStatus::stopped;
  } else if (exit_code == kStopped || !exit_code) {
    outcome.reason = slurm_words(job_id, job) + (exit_code ? "; riser run stopped with a checkpoint"
                                                           : "; riser run did not finish");
  } else {
    outcome.reason = "riser run exited " + std::to_string(*exit_code) + " in Slurm job " + job_id +
                     "; see slurm.out";
  }
  return outcome;
}

std::map<std::string, std::string> parse_squeue_states(std::string_view out) {
  std::map<std::string, std::string> states;
  while (!out.empty()) {
    const std::size_t end = std::min(out.find('\n'), out.size());
    std::string_view line = out.substr(0, end);
    out.remove_prefix(std::min(end + 1, out.size()));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
      line.remove_suffix(1);
    while (!line.empty() && line.front() == ' ')
      line.remove_prefix(1);
    const std::size_t space = line.find(' ');
    if (space == std::string_view::npos || space == 0) continue;
    const std::string_view id = line.substr(0, space), state = line.substr(space + 1);
    if (state.empty() || state.find(' ') != std::string_view::npos ||
        id.find_first_not_of("0123456789_") != std::string_view::npos)
      continue;
    states[std::string(id)] = std::string(state);
  }
  return states;
}

}  // namespace riser::server
