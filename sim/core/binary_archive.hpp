#pragma once

// A flat binary image of plain values and vectors of them, for checkpoints: the exact bits of
// every double, so a restored run continues bit for bit. Native byte order; a checkpoint is read
// back by the same build on the same kind of machine (the header records the layout version).

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace riser {

class BinaryWriter {
 public:
  // Into memory (bytes()).
  BinaryWriter() = default;
  // Straight into a stream, so that a checkpoint costs no image of itself in memory; the caller
  // checks the stream when done.
  explicit BinaryWriter(std::ostream& sink) : sink_(&sink) {}

  template <typename T>
  requires std::is_trivially_copyable_v<T>
  void value(const T& v) { append(&v, sizeof(T)); }

  template <typename T>
  requires std::is_trivially_copyable_v<T>
  void values(const std::vector<T>& v) {
    value(static_cast<std::uint64_t>(v.size()));
    append(v.data(), v.size() * sizeof(T));
  }

  void text(const std::string& s) {
    value(static_cast<std::uint64_t>(s.size()));
    append(s.data(), s.size());
  }

  const std::vector<std::byte>& bytes() const { return bytes_; }

 private:
  void append(const void* data, std::size_t size) {
    if (size == 0) return;
    if (sink_ != nullptr) {
      sink_->write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
      return;
    }
    const std::size_t end = bytes_.size();
    bytes_.resize(end + size);
    std::memcpy(bytes_.data() + end, data, size);
  }

  std::ostream* sink_ = nullptr;
  std::vector<std::byte> bytes_;
};

// Reads what a BinaryWriter wrote, in the same order; a short or inconsistent image throws.
class BinaryReader {
 public:
  explicit BinaryReader(std::span<const std::byte> bytes) : bytes_(bytes) {}

  template <typename T>
  requires std::is_trivially_copyable_v<T>
  void value(T& v) { take(&v, sizeof(T)); }

  template <typename T>
  requires std::is_trivially_copyable_v<T> T value() {
    T v{};
    take(&v, sizeof(T));
    return v;
  }

  template <typename T>
  requires std::is_trivially_copyable_v<T>
  void values(std::vector<T>& v) {
    const auto count = value<std::uint64_t>();
    if (count > (bytes_.size() - offset_) / std::max<std::size_t>(sizeof(T), 1))
      throw std::runtime_error("checkpoint: an array runs past the end of the image");
    v.resize(static_cast<std::size_t>(count));
    take(v.data(), v.size() * sizeof(T));
  }

  void text(std::string& s) {
    const auto count = value<std::uint64_t>();
    if (count > bytes_.size() - offset_)
      throw std::runtime_error("checkpoint: a string runs past the end of the image");
    s.resize(static_cast<std::size_t>(count));
    take(s.data(), s.size());
  }

  bool at_end() const { return offset_ == bytes_.size(); }

 private:
  void take(void* data, std::size_t size) {
    if (size > bytes_.size() - offset_)
      throw std::runtime_error("checkpoint: the image ends early");
    if (size > 0) std::memcpy(data, bytes_.data() + offset_, size);
    offset_ += size;
  }

  std::span<const std::byte> bytes_;
  std::size_t offset_ = 0;
};

}  // namespace riser
