#include "sim/output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "sim/output/output_error.hpp"

namespace riser::output {
namespace {

[[noreturn]] void throw_errno(const std::filesystem::path& file, std::string_view action) {
  const int error = errno;
  throw OutputError(file, "", std::string(action) + ": " + std::strerror(error));
}

// A POSIX file descriptor that closes itself; close() reports the failure that a deferred
// write error would otherwise hide.
class FileDescriptor {
 public:
  FileDescriptor(const std::filesystem::path& file, int flags, mode_t mode = 0)
      : file_(file), fd_(::open(file.c_str(), flags | O_CLOEXEC, mode)) {
    if (fd_ < 0) throw_errno(file_, "cannot open");
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }

  void write_all(std::string_view text) {
    while (!text.empty()) {
      const ssize_t written = ::write(fd_, text.data(), text.size());
      if (written < 0 && errno == EINTR) continue;
      if (written < 0) throw_errno(file_, "cannot write");
      text.remove_prefix(static_cast<std::size_t>(written));
    }
  }
  void sync() {
    if (::fsync(fd_) != 0) throw_errno(file_, "cannot fsync");
  }
  void close() {
    const int result = ::close(fd_);
    fd_ = -1;
    if (result != 0) throw_errno(file_, "cannot close");
  }

 private:
  std::filesystem::path file_;
  int fd_;
};

void sync_file(const std::filesystem::path& file) {
  FileDescriptor descriptor(file, O_RDONLY);
  descriptor.sync();
  descriptor.close();
}

// The rename is durable only once the directory entry is on disk.
void sync_directory_of(const std::filesystem::path& file) {
  const std::filesystem::path directory = file.has_parent_path() ? file.parent_path() : ".";
  FileDescriptor descriptor(directory, O_RDONLY | O_DIRECTORY);
  descriptor.sync();
  descriptor.close();
}

void rename_into_place(const std::filesystem::path& part, const std::filesystem::path& file) {
  std::error_code error;
  std::filesystem::rename(part, file, error);
  if (error) throw OutputError(file, "", "cannot rename " + part.string() + ": " + error.message());
}

}  // namespace

std::filesystem::path part_path(const std::filesystem::path& file) {
  std::filesystem::path part = file;
  part += ".part";
  return part;
}

void publish_atomically(const std::filesystem::path& file,
                        const std::function<void(const std::filesystem::path& part)>& write) {
  const std::filesystem::path part = part_path(file);
  try {
    write(part);
    sync_file(part);
    rename_into_place(part, file);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(part, ignored);
    throw;
  }
  sync_directory_of(file);
}

void write_text_atomically(const std::filesystem::path& file, std::string_view text) {
  publish_atomically(file, [text](const std::filesystem::path& part) {
    FileDescriptor descriptor(part, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    descriptor.write_all(text);
    descriptor.close();
  });
}

}  // namespace riser::output
