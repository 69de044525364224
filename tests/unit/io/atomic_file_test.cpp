#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "io/errors.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::io {
namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

TEST(AtomicFile, ReplacesTheTargetOnlyOnCommit) {
  testing::TempDir dir;
  const std::string path = dir.file("out.txt");
  write_file_atomically(path, "old\n");
  {
    AtomicFile f(path);
    f.stream() << "new\n";
    EXPECT_EQ(contents(path), "old\n");  // the target is untouched until commit
    f.commit();
  }
  EXPECT_EQ(contents(path), "new\n");
  EXPECT_EQ(entries(dir.path()), 1u);  // no temporary file left
}

TEST(AtomicFile, RemovesItsTemporaryFileWhenNotCommitted) {
  testing::TempDir dir;
  const std::string path = dir.file("out.txt");
  {
    AtomicFile f(path);
    f.stream() << "half a file";
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(entries(dir.path()), 0u);
}

TEST(AtomicFile, NamesThePathWhenTheDirectoryDoesNotExist) {
  testing::TempDir dir;
  const std::string path = dir.file("missing/out.txt");
  try {
    AtomicFile f(path);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seasweep::io
