// A sweep hands each condition what the hull's file gives for it (io/config/condition_inputs.hpp
// through SweepPlan::condition_inputs): the Set 32 B2, B3 of its Froude number (Option 2) and its
// THMD estimate (Set 31), as solve_condition would be given them by hand.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "engine/condition/solve_condition.hpp"
#include "engine/sweep/sweep_graph.hpp"
#include "io/config/condition_inputs.hpp"
#include "io/config/hull_toml.hpp"

namespace seasweep::io {
namespace {

class MemorySink : public engine::ResultSink {
 public:
  void write(std::size_t, const engine::ConditionResult& r) override { results[r.condition_id] = r; }
  std::map<std::size_t, engine::ConditionResult> results;
};

const std::vector<double> kRatios = {1.0, 1.5, 2.0, 3.0};

// Series 60 in beam seas at its own Fn 0 and 0.2, Option 2 with a quadratic part (so that the roll
// iteration's start shows in the result's bits) that differs between the Froude numbers, and a
// THMD estimate far from the converged amplitude at Fn 0.2.
LoadedShip series60() {
  LoadedShip s = load_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/series60-cb070.toml");
  s.model.options.frequency_grid = {20, 1.1, 3.4};  // accuracy of the 2-D data is not under test
  s.model.conditions = {{90.0}, {0.0, 0.2}, {50.0}, kRatios};
  s.model.roll_damping.model = engine::RollDampingModel::smp_option2;
  s.model.roll_damping.option2_method = 0;
  s.model.roll_damping.totals_per_froude = {{2.0e7, 4.0e8}, {4.0e7, 8.0e8}};
  s.roll_amplitude_estimates = {0.02, 0.6};
  return s;
}

const engine::PreparedHull& prepared() {
  static const engine::PreparedHull hull = engine::prepare_hull(series60().model);
  return hull;
}

TEST(ConditionInputsSweep, EachConditionGetsItsOwnFroudeEntryAndThmdAsIfGivenByHand) {
  const LoadedShip ship = series60();
  engine::SweepPlan plan;
  plan.hulls = {&ship.model};
  plan.matrix = ship.model.conditions;
  plan.condition_inputs = {condition_inputs(ship, plan.matrix)};
  plan.conditions = {0, 1};
  MemorySink sink;
  engine::run_sweep(plan, sink);
  ASSERT_EQ(sink.results.size(), 2u);

  const engine::PreparedHull& hull = prepared();
  engine::ConditionInputs fn0, fn02, wrong;
  fn0.roll_amplitude_estimate = 0.02;
  fn0.roll_damping_entry = 0;
  fn02.roll_amplitude_estimate = 0.6;
  fn02.roll_damping_entry = 1;
  wrong.roll_amplitude_estimate = 0.02;
  wrong.roll_damping_entry = 0;
  const engine::ConditionResult a = engine::solve_condition(hull, {90.0, 0.0, 50.0}, kRatios, {}, fn0);
  const engine::ConditionResult b = engine::solve_condition(hull, {90.0, 0.2, 50.0}, kRatios, {}, fn02);
  const engine::ConditionResult c = engine::solve_condition(hull, {90.0, 0.2, 50.0}, kRatios, {}, wrong);
  ASSERT_EQ(b.status, engine::ConditionStatus::ok) << b.message;
  EXPECT_EQ(sink.results.at(0).motion, a.motion);
  EXPECT_EQ(sink.results.at(0).roll.iterations, a.roll.iterations);
  EXPECT_EQ(sink.results.at(1).motion, b.motion);
  EXPECT_EQ(sink.results.at(1).roll.iterations, b.roll.iterations);
  // The check can fail: another entry and start give other motions.
  EXPECT_NE(c.motion, b.motion);
}

TEST(ConditionInputsSweep, WithoutAnOptionTwoEntryTheConditionIsRefusedAsInvalidInput) {
  const LoadedShip ship = series60();
  const engine::ConditionResult r = engine::solve_condition(prepared(), {90.0, 0.3, 50.0}, kRatios, {},
                                                            condition_inputs(ship, {90.0, 0.3, 50.0}));
  EXPECT_EQ(r.status, engine::ConditionStatus::invalid_input);
  EXPECT_NE(r.message.find("Fn = 0.3 is not one of them"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace seasweep::io
