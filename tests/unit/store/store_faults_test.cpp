// Faults the store must survive or report (issue #13): a store held by another process is never
// replaced, creation is atomic, a flipped byte is a StoreError naming the variable and the
// condition, a resume leaves a record, and merge says what differs between shards.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/store/history.hpp"
#include "io/store/layout.hpp"
#include "io/store/merge.hpp"
#include "io/store/reader.hpp"
#include "io/store/store_file.hpp"
#include "io/store/writer.hpp"
#include "tests/store_fixture/store_test_support.hpp"
#include "tests/store_fixture/synthetic_store.hpp"

namespace seasweep::io {
namespace {

using testing::synthetic_result;
using testing::synthetic_spec;

std::string whole_store(const testing::TempDir& dir, const std::string& name, const StoreSpec& spec) {
  const std::string path = dir.file(name);
  StoreWriter w = StoreWriter::create(path, spec);
  for (std::size_t id = 0; id < spec.grid().size(); ++id)
    w.write(spec.grid().index(id).hull, synthetic_result(spec, id));
  HullTable t;
  t.group = "sections";
  t.dims.push_back({"section", 3, {}, "", ""});
  t.arrays.push_back({"a33", {"section"}, "kg m-1", "heave added mass", {1.5, 2.5, 3.5}});
  w.add_hull_table(0, t);
  w.close();
  return path;
}

template <typename F>
std::string store_error(F&& f) {
  try {
    f();
  } catch (const StoreError& e) {
    return e.what();
  }
  return "(no StoreError)";
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A child process that holds `path` open through HDF5 (so locked, as a reader or a running
// sweep holds its store) until the returned pipe is closed.
struct Holder {
  pid_t pid = -1;
  int release = -1;
  explicit Holder(const std::string& path) {
    int ready[2], done[2];
    if (::pipe(ready) != 0 || ::pipe(done) != 0) return;
    pid = ::fork();
    if (pid == 0) {
      ::close(done[1]);  // else the child never sees the end of the pipe
      ::close(ready[0]);
      const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);  // a shared lock, like a reader
      char c = f >= 0 ? 'y' : 'n';
      (void)!::write(ready[1], &c, 1);
      (void)!::read(done[0], &c, 1);
      ::_exit(0);
    }
    ::close(done[0]);
    ::close(ready[1]);
    char c = 0;
    (void)!::read(ready[0], &c, 1);
    ::close(ready[0]);
    if (c != 'y') pid = -1;
    release = done[1];
  }
  ~Holder() {
    if (release >= 0) ::close(release);
    if (pid > 0) ::waitpid(pid, nullptr, 0);
  }
};

TEST(StoreInUse, AnOverwriteOrAMergeNeverReplacesAStoreThatAnotherProcessHolds) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = whole_store(dir, "held.h5", spec);
  const std::string shard = whole_store(dir, "shard.h5", spec);
  const std::string before = file_text(path);
  {
    Holder holder(path);
    ASSERT_GT(holder.pid, 0);
    const std::string expected = "the store is in use by process " + std::to_string(holder.pid);
    const std::string create = store_error([&] { StoreWriter::create(path, spec, true); });
    EXPECT_NE(create.find(expected), std::string::npos) << create;
    const std::string merge =
        store_error([&] { merge_stores({shard}, path, MergeMode::materialised, true); });
    EXPECT_NE(merge.find(expected), std::string::npos) << merge;
    const std::string resume = store_error([&] { StoreWriter::resume(path, {}); });
    EXPECT_NE(resume.find(expected), std::string::npos) << resume;
  }
  EXPECT_TRUE(file_text(path) == before) << "the store in use was changed";
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".creating-"), std::string::npos) << e.path();
  StoreWriter::create(path, spec, true).close();  // once released, the overwrite goes ahead
  EXPECT_EQ(StoreReader(path).summary().done, 0u);
}

TEST(AtomicCreation, NothingIsAtThePathUntilTheStoreIsCompleteAndStaleTemporariesGo) {
  testing::TempDir dir;
  const std::string path = dir.file("new.h5");
  const std::string stale = dir.file(".new.h5.creating-999999-0");
  std::ofstream(stale) << "left by a killed creation";
  {
    detail::OpenStore s = detail::OpenStore::create(path, synthetic_spec(), false);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(stale));
  }
  EXPECT_FALSE(std::filesystem::exists(path));  // unpublished: removed with its temporary
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 0);
  detail::OpenStore s = detail::OpenStore::create(path, synthetic_spec(), false);
  s.publish();
  EXPECT_TRUE(std::filesystem::exists(path));
}

TEST(AtomicCreation, StubsHoldNoStoreButTheSmallestCompleteStoreAndOtherFilesDo) {
  testing::TempDir dir;
  StoreSpec tiny = synthetic_spec();
  tiny.hulls.resize(1);
  tiny.headings_deg = {180.0};
  tiny.froude_numbers = {0.0};
  tiny.wave_steepness = {50.0};
  tiny.wavelength_ratios = {1.0};
  tiny.loads = tiny.pressures = false;
  tiny.hulls[0].station_x = {0.0, 1.0};
  const std::string smallest = dir.file("smallest.h5");
  StoreWriter::create(smallest, tiny).close();
  EXPECT_GT(static_cast<long long>(std::filesystem::file_size(smallest)), detail::kMinStoreBytes);
  EXPECT_FALSE(holds_no_store(smallest));
  const std::string superblock = file_text(smallest).substr(0, 48);
  std::ofstream(dir.file("stub48.h5"), std::ios::binary) << superblock;
  std::ofstream(dir.file("empty.h5"));
  std::ofstream(dir.file("config.toml")) << "[sweep]\n";
  EXPECT_TRUE(holds_no_store(dir.file("stub48.h5")));
  EXPECT_TRUE(holds_no_store(dir.file("empty.h5")));
  EXPECT_TRUE(holds_no_store(dir.file("missing.h5")));
  EXPECT_FALSE(holds_no_store(dir.file("config.toml")));
  EXPECT_FALSE(holds_no_store(dir.path().string()));
}

// Flips one byte in the middle of the stored chunk that holds element `coordinate`.
void flip_byte(const std::string& path, const std::string& dataset, const std::vector<hsize_t>& coordinate) {
  haddr_t offset = 0;
  hsize_t size = 0;
  {
    h5::File f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    h5::Dataset d(H5Dopen2(f.get(), dataset.c_str(), H5P_DEFAULT));
    unsigned mask = 0;
    ASSERT_GE(H5Dget_chunk_info_by_coord(d.get(), coordinate.data(), &mask, &offset, &size), 0) << dataset;
    ASSERT_GT(size, 0u) << dataset;
  }
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  file.seekg(static_cast<std::streamoff>(offset + size / 2));
  char c = 0;
  file.get(c);
  file.seekp(static_cast<std::streamoff>(offset + size / 2));
  file.put(static_cast<char>(c ^ 0x5A));
}

TEST(Corruption, AFlippedByteInAnyKindOfChunkIsAStoreErrorNamingTheVariableAndTheCondition) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string clean = whole_store(dir, "clean.h5", spec);
  EXPECT_TRUE(StoreReader(clean).verify().empty());
  // Condition 7 is (hull 0, heading 1, Fn 1, steepness 1).
  const std::string label = "condition 7 (hull 'wigley_I', heading 135, Fn 0.2, steepness 100)";
  struct Case {
    const char* dataset;
    std::vector<hsize_t> coordinate;
    const char* variable;  // as the reader names it
  };
  const Case cases[] = {
      {"/motion", {0, 1, 1, 1, 0, 0, 0}, "motion"},                                 // f64, shuffle + deflate
      {"/roll_amplitude", {0, 1, 1, 1}, "roll_amplitude"},                          // f64, unfiltered
      {"/status", {0, 1, 1, 1}, "status"},                                          // i8
      {"/roll_converged", {0, 1, 1, 1}, "roll_converged"},                          // u8
      {"/roll_iterations", {0, 1, 1, 1}, "roll_iterations"},                        // i32
      {"/done", {0, 1, 1, 1}, "done"},                                              // the commit marker
      {"/hulls/wigley_I/sectional_load", {1, 1, 1, 0, 0, 0, 0}, "sectional_load"},  // a hull-group variable
  };
  for (const Case& c : cases) {
    const std::string path = dir.file("flipped.h5");
    std::filesystem::copy_file(clean, path, std::filesystem::copy_options::overwrite_existing);
    flip_byte(path, c.dataset, c.coordinate);
    StoreReader reader(path);
    const std::string m = store_error([&] { reader.condition(7); });
    EXPECT_NE(m.find(std::string("variable '") + c.variable + "' of " + label), std::string::npos) << m;
    EXPECT_NE(m.find("Fletcher32"), std::string::npos) << m;
    EXPECT_NO_THROW(reader.condition(6)) << c.dataset << ": another condition's chunk is intact";
    const std::vector<std::string> problems = reader.verify();
    ASSERT_FALSE(problems.empty()) << c.dataset;
    EXPECT_NE(problems.front().find(c.variable), std::string::npos) << problems.front();
  }
  // A per-hull table (`sections`) is read when the store opens: the store does not open.
  const std::string path = dir.file("table.h5");
  std::filesystem::copy_file(clean, path, std::filesystem::copy_options::overwrite_existing);
  flip_byte(path, "/hulls/wigley_I/sections/a33", {0});
  const std::string m = store_error([&] { StoreReader r(path); });
  EXPECT_NE(m.find("/hulls/wigley_I/sections/a33"), std::string::npos) << m;
  EXPECT_NE(m.find("Fletcher32"), std::string::npos) << m;
}

TEST(ResumeHistory, AForcedResumeRecordsItsConfigVersionAndConditions) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = dir.file("half.h5");
  {
    StoreWriter w = StoreWriter::create(path, spec);
    for (std::size_t id = 0; id < 20; ++id) w.write(spec.grid().index(id).hull, synthetic_result(spec, id));
  }
  ResumeExpectation e;
  e.config_sha256 = synthetic_spec(3).config_sha256;
  e.force = true;
  e.seasweep_version = "9.9.9";
  {
    StoreWriter w = StoreWriter::resume(path, e);
    ASSERT_EQ(w.warnings().size(), 1u);
    EXPECT_NE(w.warnings()[0].find("written by SeaSweep 0.1.0-test and is resumed by 9.9.9"),
              std::string::npos);
    for (std::size_t id : w.pending()) w.write(spec.grid().index(id).hull, synthetic_result(spec, id));
  }
  StoreReader r(path);
  const std::vector<std::string> history = r.history();
  ASSERT_EQ(history.size(), 1u);
  const std::optional<ResumeRecord> record = parse_record(history[0]);
  ASSERT_TRUE(record);
  EXPECT_TRUE(record->force);
  EXPECT_EQ(record->seasweep_version, "9.9.9");
  EXPECT_EQ(record->config_sha256, e.config_sha256);
  EXPECT_EQ(record->computed, std::optional<std::size_t>(4));
  EXPECT_EQ(record->conditions, "20-23");
  const std::vector<std::string> warnings = history_warnings(r.spec(), history);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("mixes SeaSweep versions"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("mixes sweep configs"), std::string::npos) << warnings[1];
  EXPECT_EQ(r.spec().config_sha256, spec.config_sha256);  // the stored config is the first run's
}

TEST(ResumeHistory, IdRangesAreCompact) {
  EXPECT_EQ(id_ranges({}), "");
  EXPECT_EQ(id_ranges({3}), "3");
  EXPECT_EQ(id_ranges({1, 2, 3, 5, 7, 8}), "1-3,5,7-8");
}

TEST(MergeShards, ComparesHullsByContentNotPathAndSaysWhatDiffers) {
  testing::TempDir dir;
  StoreSpec a = synthetic_spec(), b = synthetic_spec();
  a.shard_index = 0;
  a.shard_count = 2;
  b.shard_index = 1;
  b.shard_count = 2;
  for (HullInfo& h : b.hulls) h.input_file = "../elsewhere/" + h.input_file;  // another working directory
  auto shard = [&](const StoreSpec& spec, const std::string& name, std::size_t k) {
    const std::string path = dir.file(name);
    StoreWriter w = StoreWriter::create(path, spec);
    for (std::size_t id = k; id < spec.grid().size(); id += 2)
      w.write(spec.grid().index(id).hull, synthetic_result(spec, id));
    w.close();
    return path;
  };
  const std::string sa = shard(a, "a.h5", 0), sb = shard(b, "b.h5", 1);
  const std::string out = dir.file("merged.h5");
  EXPECT_EQ(merge_stores({sa, sb}, out, MergeMode::materialised).conditions, 24u);
  EXPECT_EQ(StoreReader(out).spec().shard_count, 0u);
  EXPECT_EQ(StoreReader(sb).spec().shard_index, 1u);

  StoreSpec c = b;
  c.hulls[1].attributes[5].value = 9.5;  // GM
  const std::string sc = shard(c, "c.h5", 1);
  const std::string m = store_error([&] {
    merge_stores({sa, sc}, dir.file("bad.h5"), MergeMode::materialised);
  });
  EXPECT_NE(m.find("hull 'box barge' attribute GM 2.25 m vs 9.5 m"), std::string::npos) << m;
}

}  // namespace
}  // namespace seasweep::io
