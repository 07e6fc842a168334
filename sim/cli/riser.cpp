// riser: the command-line tool. Validates and resolves case files, prints the case schema and
// lists the presets; a CASE argument is a file path or preset:NAME.

#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitInvalid = 2;

constexpr std::string_view kUsage = R"(usage: riser COMMAND [OPTIONS]

commands:
  validate [LIMITS] CASE...   check cases; exit 0 if all are valid, 2 otherwise, printing every
                              error with its JSON pointer
  resolve [LIMITS] CASE [--set JSON]
                              print the case with every default filled in; --set applies a JSON
                              merge patch (RFC 7396) first, e.g. --set '{"time":{"end_s":0.1}}'
  schema                      print the JSON Schema of a case file
  presets                     list the preset cases
  help                        print this text

CASE is a path to a JSON file, or preset:NAME for a preset (see `riser presets`).
LIMITS bound what a case may ask for:
  --max-cells N  --max-particles N  --max-end-time SECONDS  --max-steps N  --max-snapshots N
)";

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
  std::ifstream file{std::string(argument), std::ios::binary};
  if (!file) {
    source.read_error = "cannot open the file";
    return source;
  }
  std::ostringstream buffer;
  buffer << file.rdbuf();
  source.text = buffer.str();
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

int resolve(std::vector<std::string_view> args) {
  riser::CaseLimits limits;
  if (!take_limits(args, limits)) return kExitUsage;
  std::optional<std::string_view> patch;
  std::vector<std::string_view> cases;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--set" && i + 1 < args.size()) {
      patch = args[++i];
    } else {
      cases.push_back(args[i]);
    }
  }
  if (cases.size() != 1) {
    std::cerr << "riser resolve: give exactly one CASE\n";
    return kExitUsage;
  }
  const CaseSource source = load_case(cases.front());
  if (!source.text) {
    std::cerr << source.label << ": " << source.read_error << "\n";
    return kExitInvalid;
  }
  std::string text = *source.text;
  if (patch) {
    try {
      text = riser::merge_patch(text, *patch);
    } catch (const std::invalid_argument& error) {
      std::cerr << source.label << ": " << error.what() << "\n";
      return kExitInvalid;
    }
  }
  const riser::CaseParseResult result = riser::parse_case(text, limits);
  if (!result.ok()) {
    print_errors(source.label, result.errors);
    return kExitInvalid;
  }
  std::cout << riser::write_case_json(*result.value);
  return kExitOk;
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
    std::cout << kUsage;
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::string_view command = args.front();
  const std::vector<std::string_view> rest(args.begin() + 1, args.end());
  if (command == "validate") return validate(rest);
  if (command == "resolve") return resolve(rest);
  if (command == "schema" && rest.empty()) {
    std::cout << riser::case_json_schema();
    return kExitOk;
  }
  if (command == "presets" && rest.empty()) return list_presets();
  std::cerr << "riser: unknown command or arguments: " << command << "\n\n" << kUsage;
  return kExitUsage;
}
