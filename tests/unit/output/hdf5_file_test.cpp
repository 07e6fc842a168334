// The HDF5 C API behind handles (sim/output/hdf5_file.hpp): types, storage choices, order of
// children, and errors that name the file and the object without HDF5 printing anything.

#include "sim/output/hdf5_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/output/output_error.hpp"
#include "tests/unit/output/output_test_support.hpp"

namespace riser::output::hdf5 {
namespace {

using test::TempDir;
using testing::HasSubstr;

// The number of filters on a dataset, and whether it is chunked.
struct Storage {
  int filters = 0;
  bool chunked = false;
};

Storage storage_of(const std::filesystem::path& file, const char* dataset) {
  const Handle opened_file(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  const Handle opened(H5Dopen2(opened_file.get(), dataset, H5P_DEFAULT), H5Dclose);
  const Handle properties(H5Dget_create_plist(opened.get()), H5Pclose);
  return {.filters = H5Pget_nfilters(properties.get()),
          .chunked = H5Pget_layout(properties.get()) == H5D_CHUNKED};
}

TEST(Hdf5File, EveryElementTypeRoundTrips) {
  const TempDir dir;
  const std::vector<double> doubles{-0.0, 1.5, 1e-310};
  const std::vector<std::int32_t> int32s{-7, 0, 2'147'483'647};
  const std::vector<std::int64_t> int64s{-9'000'000'000'000'000'000, 5};
  const std::vector<std::uint64_t> uint64s{18'446'744'073'709'551'615ULL, 0};
  const std::vector<std::uint8_t> uint8s{0, 255, 7, 1};
  Writer writer(dir / "f.h5");
  writer.write<double>("/doubles", doubles, {3});
  writer.write<std::int32_t>("/int32s", int32s, {3});
  writer.write<std::int64_t>("/int64s", int64s, {2});
  writer.write<std::uint64_t>("/uint64s", uint64s, {2});
  writer.write<std::uint8_t>("/uint8s", uint8s, {2, 2});
  writer.write_strings("/strings", std::vector<std::string>{"a", "", "\xce\xb1"});
  writer.write_string("/string", "one");
  writer.set_attribute("/doubles", "unit", std::string("m"));
  writer.set_attribute<std::int64_t>("/", "step", -3);
  writer.close();

  const Reader reader(dir / "f.h5");
  EXPECT_EQ(test::bits(reader.read<double>("/doubles")), test::bits(doubles));
  EXPECT_EQ(reader.read<std::int32_t>("/int32s"), int32s);
  EXPECT_EQ(reader.read<std::int64_t>("/int64s"), int64s);
  EXPECT_EQ(reader.read<std::uint64_t>("/uint64s"), uint64s);
  EXPECT_EQ(reader.read<std::uint8_t>("/uint8s"), uint8s);
  EXPECT_EQ(reader.shape("/uint8s"), (Shape{2, 2}));
  EXPECT_EQ(reader.read_strings("/strings"), (std::vector<std::string>{"a", "", "\xce\xb1"}));
  EXPECT_EQ(reader.read_string("/string"), "one");
  EXPECT_EQ(reader.string_attribute("/doubles", "unit"), "m");
  EXPECT_EQ(reader.attribute<std::int64_t>("/", "step"), -3);
}

TEST(Hdf5File, OnlyDatasetsAboveTheThresholdAreChunkedAndCompressed) {
  const TempDir dir;
  const std::vector<double> small(kCompressionThreshold, 1.0);
  const std::vector<double> large(3 * (kCompressionThreshold + 1), 1.0);
  Writer writer(dir / "f.h5");
  writer.write<double>("/small", small, {kCompressionThreshold});
  writer.write<double>("/large", large, {kCompressionThreshold + 1, 3});
  writer.write<double>("/empty", {}, {0, 2});
  writer.close();

  EXPECT_EQ(storage_of(dir / "f.h5", "/small").filters, 0);
  EXPECT_FALSE(storage_of(dir / "f.h5", "/small").chunked);
  EXPECT_EQ(storage_of(dir / "f.h5", "/large").filters, 2);  // shuffle, deflate
  EXPECT_TRUE(storage_of(dir / "f.h5", "/large").chunked);
  EXPECT_EQ(Reader(dir / "f.h5").read<double>("/large"), large);
  EXPECT_TRUE(Reader(dir / "f.h5").read<double>("/empty").empty());
}

TEST(Hdf5File, ChildrenComeInTheOrderOfCreation) {
  const TempDir dir;
  Writer writer(dir / "f.h5");
  writer.create_group("/gas");
  for (const char* name : {"/gas/zeta", "/gas/alpha", "/gas/mid"}) {
    writer.write<double>(name, std::vector<double>{1.0}, {1});
  }
  writer.close();
  const Reader reader(dir / "f.h5");
  EXPECT_EQ(reader.children("/gas"), (std::vector<std::string>{"zeta", "alpha", "mid"}));
  EXPECT_TRUE(reader.exists("/gas/alpha"));
  EXPECT_FALSE(reader.exists("/gas/beta"));
  EXPECT_FALSE(reader.exists("/grid/x_edges"));
}

TEST(Hdf5File, ErrorsNameFileAndObjectAndPrintNothing) {
  const TempDir dir;
  Writer writer(dir / "f.h5");
  writer.write<double>("/x", std::vector<double>{1.0}, {1});
  writer.close();
  const Reader reader(dir / "f.h5");

  testing::internal::CaptureStderr();
  try {
    reader.read<double>("/gas/porosity");
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    EXPECT_THAT(error.what(), HasSubstr((dir / "f.h5").string() + ": /gas/porosity: "));
    EXPECT_THAT(error.what(), HasSubstr("(HDF5: "));
  }
  EXPECT_THROW(reader.string_attribute("/x", "unit"), OutputError);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Hdf5File, ValuesThatDoNotFillTheShapeAreRefused) {
  const TempDir dir;
  Writer writer(dir / "f.h5");
  EXPECT_THROW(writer.write<double>("/x", std::vector<double>{1.0, 2.0}, {3}), OutputError);
}

}  // namespace
}  // namespace riser::output::hdf5
