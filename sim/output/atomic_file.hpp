#pragma once

// Files that appear complete or not at all: a killed run must keep every file it finished and
// leave no half-written one under a final name (docs/design.md section 4.1).

#include <filesystem>
#include <functional>
#include <string_view>

namespace riser::output {

// Where `file` is written until it is complete: "<file>.part".
std::filesystem::path part_path(const std::filesystem::path& file);

// Calls `write(part_path(file))`, which must create and close that file, then fsyncs it,
// renames it over `file` and fsyncs the directory. If anything throws, the .part file is
// removed and `file` is left as it was. Failures of the file system throw OutputError.
void publish_atomically(const std::filesystem::path& file,
                        const std::function<void(const std::filesystem::path& part)>& write);

// publish_atomically for a text file.
void write_text_atomically(const std::filesystem::path& file, std::string_view text);

}  // namespace riser::output
