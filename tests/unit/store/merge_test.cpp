#include "io/store/merge.hpp"

#include <gtest/gtest.h>

#include "io/store/reader.hpp"
#include "io/store/writer.hpp"
#include "tests/store_fixture/store_test_support.hpp"
#include "tests/store_fixture/synthetic_store.hpp"

namespace seasweep::io {
namespace {

using testing::synthetic_result;
using testing::synthetic_spec;

// Writes the conditions with id % n == k (and any in `extra`, and none in `skip`).
std::string shard(const testing::TempDir& dir, const StoreSpec& spec, std::size_t k, std::size_t n,
                  std::vector<std::size_t> extra = {}, std::vector<std::size_t> skip = {}) {
  const std::string path = dir.file("shard" + std::to_string(k) + ".h5");
  StoreWriter w = StoreWriter::create(path, spec, true);
  for (std::size_t id = 0; id < spec.grid().size(); ++id) {
    const bool mine = (id % n == k || std::find(extra.begin(), extra.end(), id) != extra.end()) &&
                      std::find(skip.begin(), skip.end(), id) == skip.end();
    if (mine) w.write(spec.grid().index(id).hull, synthetic_result(spec, id));
  }
  w.close();
  return path;
}

void expect_equal_stores(const std::string& a, const std::string& b) {
  StoreReader ra(a), rb(b);
  EXPECT_EQ(ra.spec(), rb.spec());
  EXPECT_EQ(ra.done(), rb.done());
  EXPECT_EQ(ra.status(), rb.status());
  for (std::size_t id = 0; id < ra.grid().size(); ++id) {
    for (const VariableDescriptor& v : condition_variables()) {
      if (!v.is_enabled(ra.spec())) continue;
      if (!stored_for_hull(ra.spec(), v, ra.grid().index(id).hull)) continue;  // a hull without [[points]]
      if (v.type == h5::ElementType::text) {
        EXPECT_EQ(ra.text(v.name, id), rb.text(v.name, id)) << v.name << " " << id;
      } else {
        EXPECT_EQ(ra.values(v.name, id), rb.values(v.name, id)) << v.name << " " << id;
      }
    }
  }
}

class Merge : public ::testing::TestWithParam<MergeMode> {};

TEST_P(Merge, OfThreeDisjointShardsEqualsTheStoreWrittenWhole) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string whole = dir.file("whole.h5");
  {
    StoreWriter w = StoreWriter::create(whole, spec);
    for (std::size_t id = 0; id < spec.grid().size(); ++id)
      w.write(spec.grid().index(id).hull, synthetic_result(spec, id));
  }
  const std::vector<std::string> shards = {shard(dir, spec, 0, 3), shard(dir, spec, 1, 3),
                                           shard(dir, spec, 2, 3)};
  const std::string out = dir.file("merged.h5");
  const MergeResult result = merge_stores(shards, out, GetParam());
  EXPECT_EQ(result.conditions, 24u);
  EXPECT_EQ(result.conditions_per_shard, (std::vector<std::size_t>{8, 8, 8}));
  expect_equal_stores(whole, out);
}

INSTANTIATE_TEST_SUITE_P(BothModes, Merge,
                         ::testing::Values(MergeMode::materialised, MergeMode::virtual_master));

std::string merge_error(const std::vector<std::string>& shards, const std::string& out) {
  try {
    merge_stores(shards, out, MergeMode::materialised);
  } catch (const StoreError& e) {
    return e.what();
  }
  return "";
}

HullTable small_table(double scale) {
  HullTable t;
  t.group = "sections";
  t.dims = {{"section", 2, {}, "", ""}};
  t.arrays = {{"a33", {"section"}, "kg m-1", "heave added mass", {scale, 2 * scale}}};
  return t;
}

TEST(Merge, TakesEachHullTableFromTheShardThatWroteIt) {
  // A shard with none of a hull's conditions builds no section table for it.
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string a = shard(dir, spec, 0, 2), b = shard(dir, spec, 1, 2);
  {
    StoreWriter w = StoreWriter::resume(b, {spec.config_sha256, {}, true, ""});
    w.add_hull_table(1, small_table(1.0));
  }
  const std::string out = dir.file("merged.h5");
  merge_stores({a, b}, out, MergeMode::materialised);
  StoreReader r(out);
  ASSERT_EQ(r.spec().hulls[1].tables.size(), 1u);
  EXPECT_EQ(r.spec().hulls[1].tables[0], small_table(1.0));
  EXPECT_TRUE(r.spec().hulls[0].tables.empty());
}

TEST(MergeErrors, RefuseShardsWhoseTablesDiffer) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string a = shard(dir, spec, 0, 2), b = shard(dir, spec, 1, 2);
  for (const auto& [path, scale] : {std::pair{a, 1.0}, std::pair{b, 2.0}}) {
    StoreWriter w = StoreWriter::resume(path, {spec.config_sha256, {}, true, ""});
    w.add_hull_table(0, small_table(scale));
  }
  try {
    merge_stores({a, b}, dir.file("merged.h5"), MergeMode::materialised);
    FAIL() << "expected a StoreError";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("table 'sections'"), std::string::npos) << e.what();
  }
}

TEST(MergeErrors, ListAMissingCondition) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::vector<std::string> shards = {shard(dir, spec, 0, 3), shard(dir, spec, 1, 3, {}, {4}),
                                           shard(dir, spec, 2, 3)};
  const std::string out = dir.file("merged.h5");
  const std::string m = merge_error(shards, out);
  EXPECT_NE(m.find("missing (1)"), std::string::npos) << m;
  EXPECT_NE(m.find("condition 4 (hull 'wigley_I', heading 135, Fn 0, steepness 50) is done in no shard"),
            std::string::npos)
      << m;
  EXPECT_EQ(m.find("duplicated"), std::string::npos) << m;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(MergeErrors, ListADuplicatedConditionWithBothShards) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::vector<std::string> shards = {shard(dir, spec, 0, 3, {7}), shard(dir, spec, 1, 3),
                                           shard(dir, spec, 2, 3)};
  const std::string m = merge_error(shards, dir.file("merged.h5"));
  EXPECT_NE(m.find("duplicated (1)"), std::string::npos) << m;
  EXPECT_NE(m.find("condition 7 (hull 'wigley_I', heading 135, Fn 0.2, steepness 100) is done in " +
                   shards[0] + " and in " + shards[1]),
            std::string::npos)
      << m;
}

TEST(MergeErrors, RefuseShardsFromAnotherConfig) {
  testing::TempDir dir;
  const std::string a = shard(dir, synthetic_spec(0), 0, 2);
  const std::string b = dir.file("other.h5");
  {
    const StoreSpec other = synthetic_spec(3);
    StoreWriter w = StoreWriter::create(b, other);
    for (std::size_t id = 1; id < 24; id += 2)
      w.write(other.grid().index(id).hull, synthetic_result(other, id));
  }
  const std::string m = merge_error({a, b}, dir.file("merged.h5"));
  EXPECT_NE(m.find("do not come from one sweep config"), std::string::npos) << m;
  EXPECT_NE(m.find("config_sha256"), std::string::npos) << m;
}

TEST(MergeErrors, NameAShardThatDoesNotExist) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string m = merge_error({shard(dir, spec, 0, 1), dir.file("nowhere.h5")}, dir.file("merged.h5"));
  EXPECT_NE(m.find(dir.file("nowhere.h5") + ": the store does not exist"), std::string::npos) << m;
}

}  // namespace
}  // namespace seasweep::io
