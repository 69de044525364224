#include "engine/sweep/sweep_graph.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <map>
#include <mutex>

#include "tests/support/sample_hulls.hpp"

namespace seasweep::engine {
namespace {

// Stores what the sweep writes and records whether two writes ever overlapped (the sink must be
// called serially). The counter detects the overlap; the mutex keeps the maps intact if it happens.
class MemorySink : public ResultSink {
 public:
  void write(std::size_t hull, const ConditionResult& r) override {
    if (writes_in_flight_.fetch_add(1) != 0) concurrent_ = true;
    {
      const std::lock_guard<std::mutex> lock(maps_);
      results[r.condition_id] = r;
      hulls[r.condition_id] = hull;
    }
    writes_in_flight_.fetch_sub(1);
  }
  std::map<std::size_t, ConditionResult> results;
  std::map<std::size_t, std::size_t> hulls;
  std::atomic<bool> concurrent_{false};

 private:
  std::atomic<int> writes_in_flight_{0};
  std::mutex maps_;
};

ShipModel wigley_ship(int stations, bool bad_transom = false) {
  Hull hull = test::wigley_hull({}, stations, 9, 1025.0);
  const Buoyancy b = compute_buoyancy(hull);
  AnalysisOptions options;
  options.end_terms = bad_transom;
  options.transom_section = bad_transom ? 999 : 0;
  options.frequency_grid.count = 12;  // a coarse grid keeps the test fast; accuracy is not under test here
  return ShipModel{"w", hull, WholeShipMass{1025.0 * b.volume, 0.105, 0.75, 0.75, 0.0, b.zb, std::nullopt},
                   {},  {},   options,
                   {},  {}};
}

SweepControl threads(int n) {
  SweepControl c;
  c.threads = n;
  return c;
}

SweepPlan plan_for(const std::vector<const ShipModel*>& hulls) {
  SweepPlan p;
  p.hulls = hulls;
  p.matrix = {{180.0, 135.0, 90.0}, {0.0, 0.2}, {30.0, 60.0}, {0.5, 1.0, 1.5, 2.5}};
  for (std::size_t id = 0; id < p.grid().size(); ++id) p.conditions.push_back(id);
  return p;
}

bool bitwise_equal(const ConditionResult& a, const ConditionResult& b) {
  return a.status == b.status && a.motion.size() == b.motion.size() &&
         std::memcmp(a.motion.data(), b.motion.data(), a.motion.size() * sizeof(a.motion[0])) == 0 &&
         std::memcmp(a.encounter_frequency.data(), b.encounter_frequency.data(),
                     a.encounter_frequency.size() * sizeof(double)) == 0;
}

TEST(SweepGraph, ResultsAreBitIdenticalForOneAndTwoThreads) {
  const ShipModel a = wigley_ship(11), b = wigley_ship(13);
  const SweepPlan plan = plan_for({&a, &b});
  MemorySink one, two;
  run_sweep(plan, one, threads(1));
  const SweepSummary s = run_sweep(plan, two, threads(2));
  ASSERT_EQ(one.results.size(), plan.conditions.size());
  ASSERT_EQ(two.results.size(), plan.conditions.size());
  for (const auto& [id, r] : one.results)
    EXPECT_TRUE(bitwise_equal(r, two.results.at(id))) << "condition " << id;
  EXPECT_EQ(s.written, plan.conditions.size());
  EXPECT_FALSE(one.concurrent_ || two.concurrent_);
  EXPECT_FALSE(s.interrupted);
}

TEST(SweepGraph, ComputesOnlyTheScheduledConditionsAndTagsThemWithTheirIdsAndHulls) {
  const ShipModel a = wigley_ship(11), b = wigley_ship(13);
  SweepPlan plan = plan_for({&a, &b});
  plan.conditions = {1, 5, 13, 22};
  MemorySink sink;
  run_sweep(plan, sink, threads(2));
  ASSERT_EQ(sink.results.size(), 4u);
  const ConditionGrid grid = plan.grid();
  for (std::size_t id : plan.conditions) {
    const ConditionIndex i = grid.index(id);
    EXPECT_EQ(sink.hulls.at(id), i.hull);
    EXPECT_EQ(sink.results.at(id).condition.heading_deg, plan.matrix.headings_deg[i.heading]);
    EXPECT_EQ(sink.results.at(id).condition.wave_steepness, plan.matrix.wave_steepness[i.steepness]);
  }
}

TEST(SweepGraph, AFailingHullBecomesFailedConditionsAndTheSweepGoesOn) {
  const ShipModel good = wigley_ship(11), bad = wigley_ship(11, true);
  const SweepPlan plan = plan_for({&bad, &good});
  MemorySink sink;
  const SweepSummary s = run_sweep(plan, sink, threads(2));
  EXPECT_EQ(s.written, plan.conditions.size());
  EXPECT_EQ(s.failed, plan.grid().per_hull());
  ASSERT_EQ(s.failures.size(), 1u);
  EXPECT_NE(s.failures.begin()->first.find("IXAST = 999"), std::string::npos) << s.failures.begin()->first;
  for (const auto& [id, r] : sink.results) {
    EXPECT_EQ(static_cast<int>(r.status) < 0, sink.hulls.at(id) == 0) << id;
  }
}

TEST(SweepGraph, StopRequestFinishesTheWorkInFlightAndWritesNothingAfterIt) {
  const ShipModel a = wigley_ship(11);
  const SweepPlan plan = plan_for({&a});
  MemorySink sink;
  std::atomic<bool> stop{false};
  SweepControl control = threads(2);
  control.results_in_flight = 2;
  control.stop_requested = &stop;
  control.progress = [&](std::size_t written, std::size_t) {
    if (written == 3) stop = true;
  };
  const SweepSummary s = run_sweep(plan, sink, control);
  EXPECT_TRUE(s.interrupted);
  EXPECT_GE(s.written, 3u);
  EXPECT_LT(s.written, plan.conditions.size());
  EXPECT_EQ(sink.results.size(), s.written);
}

class FailingSink : public ResultSink {
 public:
  void write(std::size_t, const ConditionResult&) override {
    if (++calls == 2) throw std::runtime_error("disk full");
  }
  int calls = 0;
};

TEST(SweepGraph, AnExceptionFromTheSinkStopsTheSweepAndIsRethrown) {
  const ShipModel a = wigley_ship(11);
  FailingSink sink;
  EXPECT_THROW(run_sweep(plan_for({&a}), sink, threads(2)), std::runtime_error);
  EXPECT_EQ(sink.calls, 2);
}

}  // namespace
}  // namespace seasweep::engine
