#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace riser::output {

// A file that could not be written or read. The message names the file and, where there is
// one, the object inside it (an HDF5 path such as /gas/porosity): "file: object: problem".
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::filesystem::path& file, std::string_view object, std::string_view problem);

  const std::filesystem::path& file() const { return file_; }
  const std::string& object() const { return object_; }

 private:
  std::filesystem::path file_;
  std::string object_;
};

}  // namespace riser::output
