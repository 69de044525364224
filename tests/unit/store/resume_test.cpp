#include <gtest/gtest.h>

#include "io/store/reader.hpp"
#include "io/store/writer.hpp"
#include "tests/store_fixture/store_test_support.hpp"
#include "tests/store_fixture/synthetic_store.hpp"

namespace seasweep::io {
namespace {

using testing::synthetic_result;
using testing::synthetic_spec;

ResumeExpectation expect_spec(const StoreSpec& spec) {
  ResumeExpectation e;
  e.config_sha256 = spec.config_sha256;
  for (const HullInfo& h : spec.hulls) e.hull_sha256.emplace_back(h.name, h.input_sha256);
  return e;
}

// A store with the even condition ids committed.
std::string half_done_store(const testing::TempDir& dir, const StoreSpec& spec) {
  const std::string path = dir.file("half.h5");
  StoreWriter w = StoreWriter::create(path, spec);
  for (std::size_t id = 0; id < spec.grid().size(); id += 2)
    w.write(spec.grid().index(id).hull, synthetic_result(spec, id));
  w.close();
  return path;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const StoreError& e) {
    return e.what();
  }
  return "";
}

TEST(Resume, KeepsTheDoneFlagsAndSchedulesOnlyThePendingConditions) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = half_done_store(dir, spec);
  {
    StoreWriter w = StoreWriter::resume(path, expect_spec(spec));
    for (std::size_t id = 0; id < spec.grid().size(); ++id) EXPECT_EQ(w.done()[id], id % 2 == 0 ? 1 : 0);
    const std::vector<std::size_t> pending = w.pending();
    ASSERT_EQ(pending.size(), 12u);
    EXPECT_EQ(pending.front(), 1u);
    EXPECT_EQ(w.status()[0], static_cast<std::int8_t>(engine::ConditionStatus::ok));
    for (std::size_t id : pending) w.write(spec.grid().index(id).hull, synthetic_result(spec, id));
    w.close();
  }
  StoreReader r(path);
  EXPECT_EQ(r.summary().done, 24u);
  for (std::size_t id = 0; id < 24; ++id)
    EXPECT_EQ(r.condition(id).motion, synthetic_result(spec, id).motion);
}

TEST(Resume, RefusesAStoreMadeFromAnotherConfig) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = half_done_store(dir, spec);
  ResumeExpectation e = expect_spec(spec);
  e.config_sha256 = synthetic_spec(1).config_sha256;
  const std::string m = message_of([&] { StoreWriter::resume(path, e); });
  EXPECT_NE(m.find("refusing to resume"), std::string::npos) << m;
  EXPECT_NE(m.find("sweep config differs"), std::string::npos) << m;
  EXPECT_NE(m.find(spec.config_sha256), std::string::npos) << m;
  EXPECT_NE(m.find("--force"), std::string::npos) << m;
}

TEST(Resume, RefusesAChangedHullFileAndNamesIt) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = half_done_store(dir, spec);
  ResumeExpectation e = expect_spec(spec);
  e.hull_sha256[1].second = std::string(64, 'f');
  const std::string m = message_of([&] { StoreWriter::resume(path, e); });
  EXPECT_NE(m.find("hull 'box barge'"), std::string::npos) << m;
  EXPECT_NE(m.find("configs/hulls/box barge.toml changed"), std::string::npos) << m;
  EXPECT_NE(m.find("--force"), std::string::npos) << m;
  EXPECT_EQ(m.find("wigley_I"), std::string::npos) << m;
}

TEST(Resume, ForceAcceptsMismatchesAndReportsThem) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = half_done_store(dir, spec);
  ResumeExpectation e = expect_spec(spec);
  e.config_sha256 = synthetic_spec(2).config_sha256;
  e.hull_sha256[0].second = std::string(64, 'f');
  e.force = true;
  StoreWriter w = StoreWriter::resume(path, e);
  EXPECT_EQ(w.forced_mismatches().size(), 2u);
  EXPECT_EQ(w.pending().size(), 12u);
  EXPECT_EQ(w.spec().config_sha256, spec.config_sha256);  // the store keeps its own
}

ResumeAxes axes_of(const StoreSpec& spec) {
  return {spec.headings_deg, spec.froude_numbers, spec.wave_steepness, spec.wavelength_ratios};
}

TEST(Resume, RefusesOtherAxesEvenWithForceAndDoesNotAdviseIt) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = half_done_store(dir, spec);
  ResumeExpectation e = expect_spec(spec);
  e.axes = axes_of(spec);
  e.axes->froude_numbers.back() += 0.05;
  e.config_sha256 = synthetic_spec(1).config_sha256;  // a changed axis changes the config too
  const std::string m = message_of([&] { StoreWriter::resume(path, e); });
  EXPECT_NE(m.find("the Froude numbers differ"), std::string::npos) << m;
  EXPECT_NE(m.find("not even with --force"), std::string::npos) << m;
  EXPECT_EQ(m.find("--force resumes anyway"), std::string::npos) << m;
  e.force = true;
  EXPECT_NE(message_of([&] { StoreWriter::resume(path, e); }).find("the Froude numbers differ"),
            std::string::npos);
}

// Every refusal's advice holds: where it offers --force, --force resumes; where it does not, --force is
// refused too.
TEST(Resume, TheAdviceOfEveryRefusalIsWhatTheNextResumeDoes) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = half_done_store(dir, spec);
  std::vector<ResumeExpectation> cases;
  ResumeExpectation base = expect_spec(spec);
  base.axes = axes_of(spec);
  base.config_sha256 = synthetic_spec(1).config_sha256;
  cases.push_back(base);  // config changed, same axes
  ResumeExpectation hull_file = base;
  hull_file.hull_sha256[0].second = std::string(64, 'f');
  cases.push_back(hull_file);
  ResumeExpectation headings = base;
  headings.axes->headings_deg.push_back(200.0);
  cases.push_back(headings);
  ResumeExpectation hulls = base;
  std::swap(hulls.hull_sha256[0], hulls.hull_sha256[1]);
  cases.push_back(hulls);
  ResumeExpectation missing = base;
  missing.hull_sha256.pop_back();
  cases.push_back(missing);
  int offered = 0, withheld = 0;
  for (ResumeExpectation e : cases) {
    const std::string advice = message_of([&] { StoreWriter::resume(path, e); });
    ASSERT_NE(advice.find("refusing to resume"), std::string::npos) << advice;
    e.force = true;
    const std::string forced = message_of([&] { StoreWriter::resume(path, e).close(); });
    if (advice.find("--force resumes anyway") != std::string::npos) {
      ++offered;
      EXPECT_EQ(forced, "") << advice;
    } else {
      ++withheld;
      EXPECT_NE(advice.find("start a new store"), std::string::npos) << advice;
      EXPECT_NE(forced.find("refusing to resume"), std::string::npos) << advice;
    }
  }
  EXPECT_EQ(offered, 2);
  EXPECT_EQ(withheld, 3);
}

}  // namespace
}  // namespace seasweep::io
