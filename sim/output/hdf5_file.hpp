#pragma once

// Internal to riser_output: included by its .cpp files and their tests, never by a public
// header, so that hdf5.h stays out of riser's interfaces. The HDF5 C API (docs/design.md
// section 4.4: the Debian build covers the C API only) behind handles that close themselves. Every
// failure throws OutputError naming the file and the object, with HDF5's innermost message.

#include <hdf5.h>

#include <concepts>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace riser::output::hdf5 {

// One HDF5 identifier, closed by its own close function (H5Fclose, H5Dclose, ...).
class Handle {
 public:
  using CloseFunction = herr_t (*)(hid_t);

  Handle() = default;
  Handle(hid_t id, CloseFunction close_function) noexcept : id_(id), close_(close_function) {}
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { close(); }

  hid_t get() const { return id_; }
  // Closes now; false when HDF5 reports a failure (closing a file is what completes it).
  bool close() noexcept;

 private:
  hid_t id_ = H5I_INVALID_HID;
  CloseFunction close_ = nullptr;
};

// While it lives, HDF5 prints nothing to stderr: its message goes into the OutputError instead.
class QuietErrors {
 public:
  QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  ~QuietErrors();

 private:
  H5E_auto2_t previous_function_ = nullptr;
  void* previous_data_ = nullptr;
};

// The element types of numeric datasets and attributes, stored little-endian as they are.
template <class T>
concept Element =
    std::same_as<T, double> || std::same_as<T, std::int32_t> || std::same_as<T, std::int64_t> ||
    std::same_as<T, std::uint64_t> || std::same_as<T, std::uint8_t>;

using Shape = std::vector<hsize_t>;

// Datasets larger than this many elements are chunked and compressed (shuffle + deflate);
// smaller ones stay contiguous, where a chunk index and filters would cost more than they save.
inline constexpr hsize_t kCompressionThreshold = 4096;

// A file being written, created or truncated. Objects are named by absolute paths ("/gas/u");
// a group must be created before what it holds. Groups remember the order of creation.
class Writer {
 public:
  explicit Writer(const std::filesystem::path& file);

  void create_group(const std::string& group);
  template <Element T>
  void write(const std::string& dataset, std::span<const T> values, const Shape& shape);
  void write_strings(const std::string& dataset, std::span<const std::string> values);  // 1-D
  void write_string(const std::string& dataset, const std::string& value);              // scalar
  template <Element T>
  void set_attribute(const std::string& object, const std::string& name, T value);
  void set_attribute(const std::string& object, const std::string& name, const std::string& value);

  // Closes the file so that it is complete on disk; throws if HDF5 cannot.
  void close();

 private:
  std::filesystem::path file_;
  QuietErrors quiet_;
  Handle id_;
};

// A file open for reading. Strings are variable-length UTF-8, as Writer stores them.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& file);

  bool exists(const std::string& object) const;
  Shape shape(const std::string& dataset) const;
  template <Element T>
  std::vector<T> read(const std::string& dataset) const;
  std::vector<std::string> read_strings(const std::string& dataset) const;
  std::string read_string(const std::string& dataset) const;
  template <Element T>
  T attribute(const std::string& object, const std::string& name) const;
  std::string string_attribute(const std::string& object, const std::string& name) const;
  std::vector<std::string> children(const std::string& group) const;  // in creation order

 private:
  std::filesystem::path file_;
  QuietErrors quiet_;
  Handle id_;
};

}  // namespace riser::output::hdf5
