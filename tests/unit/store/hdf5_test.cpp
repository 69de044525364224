#include "io/store/hdf5.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/store/schema.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::io {
namespace {

TEST(Hdf5Handles, AreMoveOnlyAndCloseOnce) {
  h5::silence_error_printing();
  h5::Dataspace a = h5::scalar_space({});
  const hid_t id = a.get();
  ASSERT_GT(H5Iis_valid(id), 0);
  h5::Dataspace b = std::move(a);
  EXPECT_FALSE(a.valid());
  EXPECT_EQ(b.get(), id);
  b.reset();
  EXPECT_LE(H5Iis_valid(id), 0);
  static_assert(!std::is_copy_constructible_v<h5::File>);
  static_assert(std::is_nothrow_move_constructible_v<h5::Dataset>);
}

TEST(Hdf5Errors, NameTheFileThePathAndTheHdf5Stack) {
  h5::silence_error_printing();
  testing::TempDir dir;
  const std::string path = dir.file("x.h5");
  h5::PropertyList fcpl = h5::file_create_plist({path, "/"});
  h5::PropertyList fapl = h5::file_access_plist({path, "/"});
  h5::File f(
      h5::check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), {path, "/"}, "create"));
  try {
    // A second group of the same name fails inside HDF5.
    h5::Group g1 = h5::create_group(f.get(), "g", {path, "/g"});
    h5::Group g2 = h5::create_group(f.get(), "g", {path, "/g"});
    FAIL() << "expected a StoreError";
  } catch (const StoreError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":/g"), std::string::npos) << what;
    EXPECT_NE(what.find("H5Gcreate2"), std::string::npos) << what;
    EXPECT_NE(what.find("[HDF5: "), std::string::npos) << what;
  }
}

TEST(Hdf5Attributes, RoundTripTextAndNumbers) {
  h5::silence_error_printing();
  testing::TempDir dir;
  const std::string path = dir.file("a.h5");
  const h5::Where w{path, "/"};
  h5::PropertyList fcpl = h5::file_create_plist(w);
  h5::PropertyList fapl = h5::file_access_plist(w);
  h5::File f(h5::check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), w, "create"));
  h5::Group root = h5::open_group(f.get(), "/", w);
  const std::string big(100000, 'x');  // larger than the 64 KiB compact attribute limit
  h5::write_attribute(root.get(), "text", std::string("hello"), w);
  h5::write_attribute(root.get(), "empty", std::string(), w);
  h5::write_attribute(root.get(), "big", big, w);
  h5::write_attribute(root.get(), "x", 2.5, w);
  h5::write_attribute(root.get(), "n", std::int64_t{7}, w);
  EXPECT_EQ(h5::read_text_attribute(root.get(), "text", w), "hello");
  EXPECT_EQ(h5::read_text_attribute(root.get(), "empty", w), "");
  EXPECT_EQ(h5::read_text_attribute(root.get(), "big", w), big);
  EXPECT_EQ(h5::read_double_attribute(root.get(), "x", w), 2.5);
  EXPECT_EQ(h5::read_int_attribute(root.get(), "n", w), 7);
  EXPECT_THROW(h5::read_text_attribute(root.get(), "missing", w), StoreError);
}

TEST(ChunkShape, IsOneConditionAndAtMostOneMebibyte) {
  EXPECT_EQ(chunk_shape({2, 3, 4, 5, 40, 6, 2}, 4, 8), (std::vector<hsize_t>{1, 1, 1, 1, 40, 6, 2}));
  // 100 000 wavelengths x 6 x 2 doubles = 9.6 MB per condition: split along the wavelengths.
  const std::vector<hsize_t> big = chunk_shape({1, 1, 1, 1, 100000, 6, 2}, 4, 8);
  EXPECT_EQ(big[4], kMaxChunkBytes / (6 * 2 * 8));
  std::size_t bytes = 8;
  for (hsize_t c : big) bytes *= c;
  EXPECT_LE(bytes, kMaxChunkBytes);
}

}  // namespace
}  // namespace seasweep::io
