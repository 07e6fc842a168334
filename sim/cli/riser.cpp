// riser: the command-line tool. Runs cases, validates and resolves case files, prints the case
// schema and lists the presets; a CASE argument is a file path or preset:NAME.

#include <atomic>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/cli/bench_command.hpp"
#include "sim/cli/progress_bar.hpp"
#include "sim/cli/progress_file_writer.hpp"
#include "sim/cli/study_command.hpp"
#include "sim/core/simulation_error.hpp"
#include "sim/core/text_file.hpp"
#include "sim/run/case_run.hpp"
#include "sim/study/study_description.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitInvalid = 2;
constexpr int kExitRunFailed = 3;
constexpr int kExitStopped = 4;

// Each command's usage, as `riser COMMAND --help` prints it and `riser help` lists them all.
struct CommandUsage {
  std::string_view name;
  std::string_view text;
};
constexpr CommandUsage kCommands[] = {
    {"run", R"(  run [LIMITS] CASE [--set JSON] [--dir DIR] [--out FILE] [--resume] [--quiet]
      [--progress-file FILE] [--threads N]
                              run the case: snapshots, XDMF indexes, series.csv and checkpoints
                              in DIR (default runs/NAME), the consolidated results in FILE
                              (default DIR/results.h5); --resume continues from DIR's checkpoint;
                              --progress-file keeps FILE's JSON of the run's progress up to date
                              (twice a second and at the end); --threads N (1 to 64, default 1)
                              shares the particle and gas loops among N threads, with results
                              bit for bit those of one.
                              Ctrl-C stops at the next step with a checkpoint. Exit 0 when the
                              run succeeds, 3 when it fails (the reason is printed and kept in
                              the results), 4 when stopped
)"},
    {"validate",
     R"(  validate [LIMITS] CASE...   check cases; exit 0 if all are valid, 2 otherwise, printing every
                              error with its JSON pointer
)"},
    {"resolve", R"(  resolve [LIMITS] CASE [--set JSON]
                              print the case with every default filled in; --set applies a JSON
                              merge patch (RFC 7396) first, e.g. --set '{"time":{"end_s":0.1}}'
)"},
    {"bench", R"(  bench [--report DIR] [--quick] [--only SECTIONS] [--scenes NAMES] [--seeds N]
                              the accuracy-cost report: every verification scene over its cost
                              knobs, the reference riser over gas algorithm and time step with
                              N seeds (default 8) against the paper's SIMPLE at 5e-5 s, cost per
                              step against particle and cell count;
                              writes DIR/results.json, DIR/report.md and its PNG plots (default
                              DIR runs/bench, about an hour; --quick a few seconds).
                              SECTIONS: scenes,riser,scaling; with --only, the sections run
                              are merged into an existing DIR/results.json. Exit 0, 1 usage,
                              3 failed
)"},
    {"study", R"(  study STUDY.json [--jobs N] [--dir DIR] [--resume] [--quiet]
                              a study: a base case x variations x seeds, every run N at a time
                              into DIR/member-M/seed-S (default DIR runs/NAME), then
                              DIR/summary.json, summary.csv and results.h5: each statistic's and
                              each profile's mean over the seeds with its standard error. Ctrl-C
                              stops the runs with a checkpoint; --resume keeps the runs that
                              succeeded and continues the others. Exit 0, 1 usage, 2 invalid
                              study, 3 a run failed, 4 stopped
)"},
    {"schema",
     R"(  schema [study]              print the JSON Schema of a case file (of a study file)
)"},
    {"presets", R"(  presets                     list the preset cases
)"},
    {"help", R"(  help                        print this text

)"},
};
constexpr std::string_view kUsageNotes = R"(
CASE is a path to a JSON file, or preset:NAME for a preset (see `riser presets`).
LIMITS bound what a case may ask for:
  --max-cells N  --max-particles N  --max-end-time SECONDS  --max-steps N  --max-snapshots N
)";

std::string usage() {
  std::string text = "usage: riser COMMAND [OPTIONS]\n\ncommands:\n";
  for (const CommandUsage& command : kCommands)
    text += command.text;
  return text + std::string(kUsageNotes);
}

// `riser COMMAND --help`: that command's usage, and what CASE and LIMITS are.
std::string usage_of(const CommandUsage& command) {
  return "usage: riser " + std::string(command.text.substr(2)) + std::string(kUsageNotes);
}

struct CaseSource {
  std::string label;
  std::optional<std::string> text;  // absent when it could not be read
  std::string read_error;
};

CaseSource load_case(std::string_view argument) {
  CaseSource source{.label = std::string(argument), .text = std::nullopt, .read_error = ""};
  if (argument.starts_with("preset:")) {
    const std::string_view name = argument.substr(7);
    if (const riser::Preset* preset = riser::find_preset(name)) {
      source.text = std::string(preset->json);
    } else {
      source.read_error = "no preset named \"" + std::string(name) + "\" (see `riser presets`)";
    }
    return source;
  }
  source.text = riser::read_text_file(std::string(argument));
  if (!source.text) source.read_error = "cannot open the file";
  return source;
}

template <typename Number>
bool parse_limit(std::string_view text, Number& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && stop == end && value > Number{0};
}

// Consumes the limit options from `args`; returns false after printing the offending option.
bool take_limits(std::vector<std::string_view>& args, riser::CaseLimits& limits) {
  std::vector<std::string_view> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view option = args[i];
    const bool is_limit = option == "--max-cells" || option == "--max-particles" ||
                          option == "--max-end-time" || option == "--max-steps" ||
                          option == "--max-snapshots";
    if (!is_limit) {
      rest.push_back(option);
      continue;
    }
    if (i + 1 == args.size()) {
      std::cerr << "riser: " << option << " needs a value\n";
      return false;
    }
    const std::string_view value = args[++i];
    bool good = false;
    if (option == "--max-cells") good = parse_limit(value, limits.max_cells);
    if (option == "--max-particles") good = parse_limit(value, limits.max_particles);
    if (option == "--max-steps") good = parse_limit(value, limits.max_steps);
    if (option == "--max-snapshots") good = parse_limit(value, limits.max_snapshots);
    if (option == "--max-end-time") good = parse_limit(value, limits.max_end_time_s);
    if (!good) {
      std::cerr << "riser: " << option << " takes a positive number, not \"" << value << "\"\n";
      return false;
    }
  }
  args = std::move(rest);
  return true;
}

void print_errors(std::string_view label, const std::vector<riser::CaseError>& errors) {
  for (const riser::CaseError& error : errors) {
    std::cerr << label << ": " << error.to_string() << "\n";
  }
}

int validate(std::vector<std::string_view> args) {
  riser::CaseLimits limits;
  if (!take_limits(args, limits)) return kExitUsage;
  if (args.empty()) {
    std::cerr << "riser validate: give at least one CASE\n";
    return kExitUsage;
  }
  int status = kExitOk;
  for (const std::string_view argument : args) {
    const CaseSource source = load_case(argument);
    if (!source.text) {
      std::cerr << source.label << ": " << source.read_error << "\n";
      status = kExitInvalid;
      continue;
    }
    const riser::CaseParseResult result = riser::parse_case(*source.text, limits);
    if (result.ok()) {
      std::cout << source.label << ": valid\n";
    } else {
      print_errors(source.label, result.errors);
      std::cerr << source.label << ": " << result.errors.size()
                << (result.errors.size() == 1 ? " error\n" : " errors\n");
      status = kExitInvalid;
    }
  }
  return status;
}

// Reads one case, applies the optional merge patch and validates it; prints the errors and
// returns nothing when it is not a valid case.
std::optional<riser::Case> resolved_case(std::string_view argument,
                                         std::optional<std::string_view> patch,
                                         const riser::CaseLimits& limits) {
  const CaseSource source = load_case(argument);
  if (!source.text) {
    std::cerr << source.label << ": " << source.read_error << "\n";
    return std::nullopt;
  }
  std::string text = *source.text;
  if (patch) {
    try {
      text = riser::merge_patch(text, *patch);
    } catch (const std::invalid_argument& error) {
      std::cerr << source.label << ": " << error.what() << "\n";
      return std::nullopt;
    }
  }
  riser::CaseParseResult result = riser::parse_case(text, limits);
  if (!result.ok()) {
    print_errors(source.label, result.errors);
    return std::nullopt;
  }
  return std::move(result.value);
}

// Takes "OPTION VALUE" from args; false (after a message) when the value is missing.
bool take_value(std::vector<std::string_view>& args, std::size_t& i,
                std::optional<std::string_view>& value) {
  if (i + 1 == args.size()) {
    std::cerr << "riser: " << args[i] << " needs a value\n";
    return false;
  }
  value = args[++i];
  return true;
}

int resolve(std::vector<std::string_view> args) {
  riser::CaseLimits limits;
  if (!take_limits(args, limits)) return kExitUsage;
  std::optional<std::string_view> patch;
  std::vector<std::string_view> cases;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--set") {
      if (!take_value(args, i, patch)) return kExitUsage;
    } else {
      cases.push_back(args[i]);
    }
  }
  if (cases.size() != 1) {
    std::cerr << "riser resolve: give exactly one CASE\n";
    return kExitUsage;
  }
  const std::optional<riser::Case> c = resolved_case(cases.front(), patch, limits);
  if (!c) return kExitInvalid;
  std::cout << riser::write_case_json(*c);
  return kExitOk;
}

volatile std::sig_atomic_t g_stop_requested = 0;

void request_stop(int /*signal*/) {
  g_stop_requested = 1;
}

// The steady state: where the transient ended and the means after it, or why there are none.
void print_steady_state(const riser::SteadyState& steady) {
  if (!steady.stationary) {
    std::fprintf(stderr, "  steady state: not reached (%s)\n", steady.reason.c_str());
    return;
  }
  std::fprintf(stderr,
               "  steady state from t = %.4g s (MSER-5); means with block-averaged errors:\n",
               steady.transient_end_s);
  for (const riser::SteadySeries& s : steady.series) {
    if (!riser::mean_reported(steady, s)) {
      std::fprintf(stderr, "    %-26s no mean: its error bar has no plateau (run longer)\n",
                   s.name.c_str());
      continue;
    }
    std::fprintf(stderr, "    %-26s %.5g +- %.2g %s (%.0f independent samples)\n", s.name.c_str(),
                 s.estimate.mean, s.estimate.standard_error, s.unit.c_str(),
                 s.estimate.effective_samples);
  }
  if (steady.residence.plateau) {
    std::fprintf(stderr, "    %-26s %.4g +- %.2g s, variance %.3g s^2 (%zu departures)\n",
                 "residence_time", steady.residence.mean, steady.residence.standard_error,
                 steady.residence.variance, steady.residence.samples);
  }
}

void print_summary(const riser::RunOutcome& outcome, const riser::Case& c,
                   const std::filesystem::path& dir) {
  const riser::StageTimes& t = outcome.totals.stage_times;
  const double wall = std::max(outcome.wall_s, 1e-12);
  const auto share = [wall](double seconds) { return 100.0 * seconds / wall; };
  char wall_text[16];
  riser::cli::format_duration(outcome.wall_s, wall_text, sizeof wall_text);
  std::fprintf(stderr, "\nriser run: %s  %s\n", c.name.c_str(),
               std::string(riser::status_name(outcome.status)).c_str());
  if (!outcome.reason.empty()) std::fprintf(stderr, "  reason: %s\n", outcome.reason.c_str());
  std::fprintf(stderr, "  simulated %.6g s in %lld steps, wall %s (%.3g sim-s per wall-s)\n",
               outcome.time_s, static_cast<long long>(outcome.steps), wall_text,
               outcome.time_s / wall);
  std::fprintf(stderr,
               "  stages: forces %.1f%%  collisions %.1f%%  sources %.1f%%  gas %.1f%%  "
               "observers %.1f%%\n",
               share(t.forces_s), share(t.collisions_s), share(t.sources_s), share(t.gas_s),
               share(t.observers_s));
  for (std::size_t s = 0; s < c.species.size(); ++s) {
    long long left = 0;
    for (const std::int64_t by_origin : outcome.tally.left[s])
      left += by_origin;
    std::fprintf(stderr, "  %s: fed %lld, returned %lld, left %lld (of them initial %lld)\n",
                 c.species[s].name.c_str(), static_cast<long long>(outcome.tally.fed[s]),
                 static_cast<long long>(outcome.tally.returned[s]), left,
                 static_cast<long long>(outcome.tally.left[s][0]));
  }
  std::fprintf(stderr, "  particles in the riser at the end: %zu\n", outcome.particles);
  print_steady_state(outcome.steady);
  std::fprintf(stderr, "  collisions: %lld pair, %lld wall",
               static_cast<long long>(outcome.totals.pair_collisions),
               static_cast<long long>(outcome.totals.wall_collisions));
  if (c.collisions.collapse_remedy.kind != riser::CollapseRemedyKind::none) {
    const auto all = outcome.totals.pair_collisions + outcome.totals.wall_collisions;
    std::fprintf(stderr, "; %lld made elastic by the collapse remedy (%.1f%%)",
                 static_cast<long long>(outcome.totals.remedy_collisions),
                 all > 0 ? 100.0 * static_cast<double>(outcome.totals.remedy_collisions) /
                               static_cast<double>(all)
                         : 0.0);
  }
  std::fprintf(stderr, "\n");
  if (c.gas) {
    const double steps = static_cast<double>(std::max<std::int64_t>(outcome.totals.steps, 1));
    const riser::GasSolverSettings& solver = c.gas->solver;
    if (solver.algorithm == riser::PressureVelocityAlgorithm::piso) {
      std::fprintf(stderr,
                   "  gas: PISO, one predictor and %.2f pressure correctors per step (most %d), "
                   "worst momentum residual after them %.2g;",
                   outcome.totals.pressure_corrections_sum / steps,
                   outcome.totals.most_pressure_corrections,
                   outcome.totals.worst_piso_momentum_residual);
    } else {
      std::fprintf(
          stderr, "  gas: %.1f %s iterations per step (most %d);",
          outcome.totals.outer_iterations_sum / steps,
          solver.algorithm == riser::PressureVelocityAlgorithm::simplec ? "SIMPLEC" : "SIMPLE",
          outcome.totals.most_outer_iterations);
    }
    std::fprintf(stderr, " worst continuity residual %.2g; worst drag momentum imbalance %.2g\n",
                 outcome.totals.worst_continuity_residual, outcome.totals.worst_momentum_imbalance);
  }
  std::fprintf(stderr, "  files: %s (%zu snapshots, gas.xdmf, particles.xdmf, series.csv)\n",
               dir.string().c_str(), outcome.snapshots);
  if (!outcome.results_file.empty() && outcome.status != riser::RunStatus::stopped)
    std::fprintf(stderr, "  results: %s (its summary for a browser: %s)\n",
                 outcome.results_file.string().c_str(), (dir / "results.json").string().c_str());
  if (outcome.status == riser::RunStatus::stopped)
    std::fprintf(stderr, "  continue with: riser run ... --dir %s --resume\n",
                 dir.string().c_str());
}

int run(std::vector<std::string_view> args) {
  riser::CaseLimits limits;
  if (!take_limits(args, limits)) return kExitUsage;
  std::optional<std::string_view> patch;
  std::optional<std::string_view> dir;
  std::optional<std::string_view> out;
  std::optional<std::string_view> progress_file;
  std::optional<std::string_view> threads;
  bool resume = false;
  bool quiet = false;
  std::vector<std::string_view> cases;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    bool good = true;
    if (a == "--set") {
      good = take_value(args, i, patch);
    } else if (a == "--threads") {
      good = take_value(args, i, threads);
    } else if (a == "--dir") {
      good = take_value(args, i, dir);
    } else if (a == "--out") {
      good = take_value(args, i, out);
    } else if (a == "--progress-file") {
      good = take_value(args, i, progress_file);
    } else if (a == "--resume") {
      resume = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a.starts_with("--")) {
      std::cerr << "riser run: unknown option " << a << "\n";
      return kExitUsage;
    } else {
      cases.push_back(a);
    }
    if (!good) return kExitUsage;
  }
  if (cases.size() != 1) {
    std::cerr << "riser run: give exactly one CASE\n";
    return kExitUsage;
  }
  int thread_count = 1;
  if (threads && !(parse_limit(*threads, thread_count) && thread_count <= 64)) {
    std::cerr << "riser run: --threads " << *threads << ": expected an integer in [1, 64]\n";
    return kExitUsage;
  }
  const std::optional<riser::Case> c = resolved_case(cases.front(), patch, limits);
  if (!c) return kExitInvalid;
  riser::RunOptions options;
  options.threads = thread_count;
  const std::string name = c->name.empty() ? "case" : c->name;
  options.directory = dir ? std::filesystem::path(*dir) : std::filesystem::path("runs") / name;
  if (out) options.results_file = std::filesystem::path(*out);
  options.resume = resume;
  if (resume && !std::filesystem::exists(options.directory / "checkpoint.bin")) {
    std::cerr << "riser run: --resume: no checkpoint.bin in " << options.directory.string()
              << " to continue from\n";
    return kExitUsage;
  }
  riser::cli::ProgressBar bar(stderr);
  riser::cli::ProgressFile progress(progress_file ? std::filesystem::path(*progress_file)
                                                  : std::filesystem::path());
  options.on_progress = [&bar, &progress, quiet](const riser::RunProgress& p) {
    if (!quiet) bar.update(p);
    progress.update(p);
  };
  options.should_stop = [] { return g_stop_requested != 0; };
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    const riser::RunOutcome outcome = riser::run_case(*c, options);
    bar.finish();
    progress.finish();
    print_summary(outcome, *c, options.directory);
    if (outcome.status == riser::RunStatus::failed) return kExitRunFailed;
    if (outcome.status == riser::RunStatus::stopped) return kExitStopped;
    return kExitOk;
  } catch (const riser::SimulationError& error) {
    bar.finish();
    std::cerr << "riser run: the case cannot start: " << error.what() << "\n";
    return kExitRunFailed;
  } catch (const std::exception& error) {
    bar.finish();
    std::cerr << "riser run: " << error.what() << "\n";
    return kExitRunFailed;
  }
}

int list_presets() {
  constexpr std::size_t kDescriptionWidth = 90;
  std::printf("%-24s %-7s %s\n", "NAME", "GROUP", "DESCRIPTION");
  for (const riser::Preset& preset : riser::presets()) {
    const riser::CaseParseResult result = riser::parse_case(preset.json);
    std::string description = result.ok() ? result.value->description : "(invalid preset)";
    if (description.size() > kDescriptionWidth) {
      description = description.substr(0, kDescriptionWidth - 3) + "...";
    }
    std::printf("%-24.*s %-7.*s %s\n", static_cast<int>(preset.name.size()), preset.name.data(),
                static_cast<int>(preset.group.size()), preset.group.data(), description.c_str());
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty() || args.front() == "help" || args.front() == "--help" || args.front() == "-h") {
    std::cout << usage();
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::string_view command = args.front();
  const std::vector<std::string_view> rest(args.begin() + 1, args.end());
  const auto asks_for_help = [](std::string_view a) { return a == "--help" || a == "-h"; };
  if (std::any_of(rest.begin(), rest.end(), asks_for_help)) {
    for (const CommandUsage& known : kCommands) {
      if (known.name != command) continue;
      std::cout << usage_of(known);
      return kExitOk;
    }
  }
  if (command == "run") return run(rest);
  if (command == "bench") return riser::cli::bench(rest);
  if (command == "study") return riser::cli::study(rest);
  if (command == "validate") return validate(rest);
  if (command == "resolve") return resolve(rest);
  if (command == "schema" && rest.empty()) {
    std::cout << riser::case_json_schema();
    return kExitOk;
  }
  if (command == "schema" && rest.size() == 1 && rest[0] == "study") {
    std::cout << riser::study_json_schema();
    return kExitOk;
  }
  if (command == "presets" && rest.empty()) return list_presets();
  std::cerr << "riser: unknown command or arguments: " << command << "\n\n" << usage();
  return kExitUsage;
}
