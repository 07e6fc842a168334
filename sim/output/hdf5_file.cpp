#include "sim/output/hdf5_file.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <string_view>
#include <utility>

#include "sim/output/output_error.hpp"

namespace riser::output::hdf5 {
namespace {

// A chunk of a compressed dataset holds about this many elements (512 KiB of doubles), whole
// rows of the trailing dimensions, so that a chunk fits HDF5's default 1 MiB chunk cache.
constexpr hsize_t kChunkElements = 65536;
// Measured on a snapshot of 10^6 particles: level 1 writes 35 MB instead of 58 MB in 1.1 s
// (0.2 s uncompressed); level 4 saves 1% more in 1.3 s, level 6 in 1.5 s.
constexpr unsigned kDeflateLevel = 1;

// The most specific message of HDF5's error stack, e.g. "unable to open file: name = ...,
// errno = 2, error message = 'No such file or directory'"; empty if there is none.
std::string innermost_hdf5_message() {
  std::string message;
  const H5E_walk2_t keep_first = [](unsigned position, const H5E_error2_t* error,
                                    void* data) -> herr_t {
    if (position == 0 && error->desc != nullptr) *static_cast<std::string*>(data) = error->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_first, &message);
  return message;
}

[[noreturn]] void fail(const std::filesystem::path& file, std::string_view object,
                       std::string_view problem) {
  std::string text(problem);
  const std::string detail = innermost_hdf5_message();
  if (!detail.empty()) text += " (HDF5: " + detail + ")";
  throw OutputError(file, object, text);
}

void check(herr_t status, const std::filesystem::path& file, std::string_view object,
           std::string_view problem) {
  if (status < 0) fail(file, object, problem);
}

Handle make_handle(hid_t id, Handle::CloseFunction close, const std::filesystem::path& file,
                   std::string_view object, std::string_view problem) {
  if (id < 0) fail(file, object, problem);
  return Handle(id, close);
}

void close_checked(Handle& handle, const std::filesystem::path& file, std::string_view object) {
  if (!handle.close()) fail(file, object, "cannot close");
}

std::string attribute_object(const std::string& object, const std::string& name) {
  return object + " attribute " + name;
}

template <Element T>
hid_t memory_type() {
  if constexpr (std::same_as<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::same_as<T, std::int32_t>) return H5T_NATIVE_INT32;
  if constexpr (std::same_as<T, std::int64_t>) return H5T_NATIVE_INT64;
  if constexpr (std::same_as<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  if constexpr (std::same_as<T, std::uint8_t>) return H5T_NATIVE_UINT8;
}

template <Element T>
hid_t file_type() {
  if constexpr (std::same_as<T, double>) return H5T_IEEE_F64LE;
  if constexpr (std::same_as<T, std::int32_t>) return H5T_STD_I32LE;
  if constexpr (std::same_as<T, std::int64_t>) return H5T_STD_I64LE;
  if constexpr (std::same_as<T, std::uint64_t>) return H5T_STD_U64LE;
  if constexpr (std::same_as<T, std::uint8_t>) return H5T_STD_U8LE;
}

hsize_t element_count(const Shape& shape) {
  return std::accumulate(shape.begin(), shape.end(), hsize_t{1}, std::multiplies<>());
}

Handle variable_string_type(const std::filesystem::path& file, std::string_view object) {
  Handle type = make_handle(H5Tcopy(H5T_C_S1), H5Tclose, file, object, "cannot copy string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), file, object, "cannot make a string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), file, object, "cannot make a string type");
  return type;
}

// Chunked with shuffle + deflate above kCompressionThreshold elements, contiguous below.
Handle dataset_creation_properties(const Shape& shape, const std::filesystem::path& file,
                                   std::string_view object) {
  Handle properties = make_handle(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, file, object,
                                  "cannot create dataset properties");
  if (element_count(shape) <= kCompressionThreshold) return properties;
  Shape chunk = shape;
  const hsize_t row_elements =
      std::accumulate(shape.begin() + 1, shape.end(), hsize_t{1}, std::multiplies<>());
  chunk[0] = std::clamp(kChunkElements / row_elements, hsize_t{1}, shape[0]);
  check(H5Pset_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data()), file, object,
        "cannot set chunks");
  check(H5Pset_shuffle(properties.get()), file, object, "cannot set the shuffle filter");
  check(H5Pset_deflate(properties.get(), kDeflateLevel), file, object,
        "cannot set the deflate filter");
  return properties;
}

// Closing a file fails rather than leaving it open while one of its objects is still open, so
// that a file that closed without error is complete.
Handle file_access_properties(const std::filesystem::path& file) {
  Handle properties = make_handle(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, file, "",
                                  "cannot create file access properties");
  check(H5Pset_fclose_degree(properties.get(), H5F_CLOSE_SEMI), file, "",
        "cannot set the close degree");
  return properties;
}

Handle group_creation_properties(const std::filesystem::path& file, std::string_view group) {
  Handle properties = make_handle(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, file, group,
                                  "cannot create group properties");
  check(H5Pset_link_creation_order(properties.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        file, group, "cannot track the creation order");
  return properties;
}

void require_variable_string(hid_t type, const std::filesystem::path& file,
                             std::string_view object) {
  const htri_t is_variable = H5Tis_variable_str(type);
  check(is_variable, file, object, "cannot inspect the type");
  if (is_variable == 0) throw OutputError(file, object, "is not a variable-length string");
}

// Strings that HDF5 allocated for a read; freed with HDF5's allocator.
class ReadStrings {
 public:
  explicit ReadStrings(std::size_t count) : pointers_(count, nullptr) {}
  ReadStrings(const ReadStrings&) = delete;
  ReadStrings& operator=(const ReadStrings&) = delete;
  ~ReadStrings() {
    for (char* pointer : pointers_)
      H5free_memory(pointer);
  }
  char** data() { return pointers_.data(); }
  std::vector<std::string> strings() const {
    std::vector<std::string> result;
    result.reserve(pointers_.size());
    for (const char* pointer : pointers_)
      result.emplace_back(pointer == nullptr ? "" : pointer);
    return result;
  }

 private:
  std::vector<char*> pointers_;
};

}  // namespace

Handle::Handle(Handle&& other) noexcept
    : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    close();
    id_ = std::exchange(other.id_, H5I_INVALID_HID);
    close_ = other.close_;
  }
  return *this;
}

bool Handle::close() noexcept {
  if (id_ < 0) return true;
  const herr_t status = close_(std::exchange(id_, H5I_INVALID_HID));
  return status >= 0;
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &previous_function_, &previous_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() {
  H5Eset_auto2(H5E_DEFAULT, previous_function_, previous_data_);
}

Writer::Writer(const std::filesystem::path& file) : file_(file) {
  const Handle access = file_access_properties(file_);
  id_ = make_handle(H5Fcreate(file_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose,
                    file_, "", "cannot create file");
}

void Writer::create_group(const std::string& group) {
  const Handle properties = group_creation_properties(file_, group);
  Handle created =
      make_handle(H5Gcreate2(id_.get(), group.c_str(), H5P_DEFAULT, properties.get(), H5P_DEFAULT),
                  H5Gclose, file_, group, "cannot create group");
  close_checked(created, file_, group);
}

template <Element T>
void Writer::write(const std::string& dataset, std::span<const T> values, const Shape& shape) {
  if (element_count(shape) != values.size()) {
    throw OutputError(file_, dataset, "the values do not fill the dataset's shape");
  }
  const Handle space =
      make_handle(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose,
                  file_, dataset, "cannot create dataspace");
  const Handle properties = dataset_creation_properties(shape, file_, dataset);
  Handle created = make_handle(H5Dcreate2(id_.get(), dataset.c_str(), file_type<T>(), space.get(),
                                          H5P_DEFAULT, properties.get(), H5P_DEFAULT),
                               H5Dclose, file_, dataset, "cannot create dataset");
  if (!values.empty()) {
    check(H5Dwrite(created.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          file_, dataset, "cannot write dataset");
  }
  close_checked(created, file_, dataset);
}

void Writer::write_strings(const std::string& dataset, std::span<const std::string> values) {
  const Handle type = variable_string_type(file_, dataset);
  const hsize_t count = values.size();
  const Handle space = make_handle(H5Screate_simple(1, &count, nullptr), H5Sclose, file_, dataset,
                                   "cannot create dataspace");
  Handle created = make_handle(H5Dcreate2(id_.get(), dataset.c_str(), type.get(), space.get(),
                                          H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                               H5Dclose, file_, dataset, "cannot create dataset");
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const std::string& value : values)
    pointers.push_back(value.c_str());
  if (!pointers.empty()) {
    check(H5Dwrite(created.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()),
          file_, dataset, "cannot write dataset");
  }
  close_checked(created, file_, dataset);
}

void Writer::write_string(const std::string& dataset, const std::string& value) {
  const Handle type = variable_string_type(file_, dataset);
  const Handle space =
      make_handle(H5Screate(H5S_SCALAR), H5Sclose, file_, dataset, "cannot create dataspace");
  Handle created = make_handle(H5Dcreate2(id_.get(), dataset.c_str(), type.get(), space.get(),
                                          H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                               H5Dclose, file_, dataset, "cannot create dataset");
  const char* pointer = value.c_str();
  check(H5Dwrite(created.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer), file_,
        dataset, "cannot write dataset");
  close_checked(created, file_, dataset);
}

template <Element T>
void Writer::set_attribute(const std::string& object, const std::string& name, T value) {
  const std::string where = attribute_object(object, name);
  const Handle space =
      make_handle(H5Screate(H5S_SCALAR), H5Sclose, file_, where, "cannot create dataspace");
  Handle created =
      make_handle(H5Acreate_by_name(id_.get(), object.c_str(), name.c_str(), file_type<T>(),
                                    space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  H5Aclose, file_, where, "cannot create attribute");
  check(H5Awrite(created.get(), memory_type<T>(), &value), file_, where, "cannot write attribute");
  close_checked(created, file_, where);
}

void Writer::set_attribute(const std::string& object, const std::string& name,
                           const std::string& value) {
  const std::string where = attribute_object(object, name);
  const Handle type = variable_string_type(file_, where);
  const Handle space =
      make_handle(H5Screate(H5S_SCALAR), H5Sclose, file_, where, "cannot create dataspace");
  Handle created =
      make_handle(H5Acreate_by_name(id_.get(), object.c_str(), name.c_str(), type.get(),
                                    space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  H5Aclose, file_, where, "cannot create attribute");
  const char* pointer = value.c_str();
  check(H5Awrite(created.get(), type.get(), &pointer), file_, where, "cannot write attribute");
  close_checked(created, file_, where);
}

void Writer::close() {
  close_checked(id_, file_, "");
}

Reader::Reader(const std::filesystem::path& file) : file_(file) {
  const Handle access = file_access_properties(file_);
  id_ = make_handle(H5Fopen(file_.c_str(), H5F_ACC_RDONLY, access.get()), H5Fclose, file_, "",
                    "cannot open file");
}

// H5Lexists fails on a path whose parent is missing, so each prefix is asked in turn.
bool Reader::exists(const std::string& object) const {
  std::string::size_type end = 0;
  while (end != std::string::npos) {
    end = object.find('/', end + 1);
    const std::string prefix = object.substr(0, end);
    const htri_t found = H5Lexists(id_.get(), prefix.c_str(), H5P_DEFAULT);
    check(found, file_, prefix, "cannot look up");
    if (found == 0) return false;
  }
  return true;
}

Shape Reader::shape(const std::string& dataset) const {
  const Handle opened = make_handle(H5Dopen2(id_.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose,
                                    file_, dataset, "cannot open dataset");
  const Handle space =
      make_handle(H5Dget_space(opened.get()), H5Sclose, file_, dataset, "cannot get the dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  check(rank, file_, dataset, "cannot get the rank");
  Shape dimensions(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dimensions.data(), nullptr), file_, dataset,
        "cannot get the dimensions");
  return dimensions;
}

template <Element T>
std::vector<T> Reader::read(const std::string& dataset) const {
  std::vector<T> values(element_count(shape(dataset)));
  const Handle opened = make_handle(H5Dopen2(id_.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose,
                                    file_, dataset, "cannot open dataset");
  if (!values.empty()) {
    check(H5Dread(opened.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          file_, dataset, "cannot read dataset");
  }
  return values;
}

std::vector<std::string> Reader::read_strings(const std::string& dataset) const {
  ReadStrings read(element_count(shape(dataset)));
  const Handle opened = make_handle(H5Dopen2(id_.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose,
                                    file_, dataset, "cannot open dataset");
  const Handle stored =
      make_handle(H5Dget_type(opened.get()), H5Tclose, file_, dataset, "cannot get the type");
  require_variable_string(stored.get(), file_, dataset);
  const Handle type = variable_string_type(file_, dataset);
  check(H5Dread(opened.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, read.data()), file_,
        dataset, "cannot read dataset");
  return read.strings();
}

std::string Reader::read_string(const std::string& dataset) const {
  const std::vector<std::string> strings = read_strings(dataset);
  if (strings.size() != 1) throw OutputError(file_, dataset, "is not one string");
  return strings.front();
}

template <Element T>
T Reader::attribute(const std::string& object, const std::string& name) const {
  const std::string where = attribute_object(object, name);
  const Handle opened = make_handle(
      H5Aopen_by_name(id_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
      file_, where, "cannot open attribute");
  T value{};
  check(H5Aread(opened.get(), memory_type<T>(), &value), file_, where, "cannot read attribute");
  return value;
}

std::string Reader::string_attribute(const std::string& object, const std::string& name) const {
  const std::string where = attribute_object(object, name);
  const Handle opened = make_handle(
      H5Aopen_by_name(id_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
      file_, where, "cannot open attribute");
  const Handle stored =
      make_handle(H5Aget_type(opened.get()), H5Tclose, file_, where, "cannot get the type");
  require_variable_string(stored.get(), file_, where);
  const Handle type = variable_string_type(file_, where);
  ReadStrings read(1);
  check(H5Aread(opened.get(), type.get(), read.data()), file_, where, "cannot read attribute");
  return read.strings().front();
}

std::vector<std::string> Reader::children(const std::string& group) const {
  const Handle opened = make_handle(H5Gopen2(id_.get(), group.c_str(), H5P_DEFAULT), H5Gclose,
                                    file_, group, "cannot open group");
  std::vector<std::string> names;
  const H5L_iterate_t collect = [](hid_t, const char* name, const H5L_info_t*,
                                   void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  check(H5Literate(opened.get(), H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr, collect, &names), file_,
        group, "cannot list the group");
  return names;
}

#define RISER_OUTPUT_INSTANTIATE(T)                                                     \
  template void Writer::write<T>(const std::string&, std::span<const T>, const Shape&); \
  template void Writer::set_attribute<T>(const std::string&, const std::string&, T);    \
  template std::vector<T> Reader::read<T>(const std::string&) const;                    \
  template T Reader::attribute<T>(const std::string&, const std::string&) const;
RISER_OUTPUT_INSTANTIATE(double)
RISER_OUTPUT_INSTANTIATE(std::int32_t)
RISER_OUTPUT_INSTANTIATE(std::int64_t)
RISER_OUTPUT_INSTANTIATE(std::uint64_t)
RISER_OUTPUT_INSTANTIATE(std::uint8_t)
#undef RISER_OUTPUT_INSTANTIATE

}  // namespace riser::output::hdf5
