// The per-condition inputs io gives the engine from a ship's file (io/config/condition_inputs.hpp):
// THMD (Data Card Set 31) and the Option 2 entry of Set 32, by the file's own condition axes.
#include "io/config/condition_inputs.hpp"

#include <gtest/gtest.h>

#include "io/config/hull_toml.hpp"

namespace seasweep::io {
namespace {

// The Series 60 hull with 2 headings x 2 Froude numbers x 2 steepnesses of its own and a THMD value
// per own condition that says where it belongs: 100 h + 10 f + s (radians only in name).
LoadedShip ship_with_thmd(engine::RollDampingModel model) {
  LoadedShip s = load_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/series60-cb070.toml");
  s.model.conditions.headings_deg = {180.0, 90.0};
  s.model.conditions.froude_numbers = {0.0, 0.2};
  s.model.conditions.wave_steepness = {50.0, 30.0};
  s.model.roll_damping.model = model;
  s.roll_amplitude_estimates.clear();
  for (int h = 0; h < 2; ++h) {
    for (int f = 0; f < 2; ++f) {
      for (int st = 0; st < 2; ++st) s.roll_amplitude_estimates.push_back(100.0 * h + 10.0 * f + st);
    }
  }
  return s;
}

TEST(ConditionInputs, EachOwnConditionGetsItsThmdEntryWithTheSteepnessVaryingFastest) {
  const LoadedShip s = ship_with_thmd(engine::RollDampingModel::ikeda);
  const auto& own = s.model.conditions;
  for (int h = 0; h < 2; ++h) {
    for (int f = 0; f < 2; ++f) {
      for (int st = 0; st < 2; ++st) {
        const engine::ConditionInputs in =
            condition_inputs(s, {own.headings_deg[h], own.froude_numbers[f], own.wave_steepness[st]});
        ASSERT_TRUE(in.roll_amplitude_estimate.has_value());
        EXPECT_EQ(*in.roll_amplitude_estimate, 100.0 * h + 10.0 * f + st);
        EXPECT_FALSE(in.roll_damping_entry.has_value());  // not Option 2
      }
    }
  }
}

TEST(ConditionInputs, AConditionThatIsNotOneOfTheFilesOwnHasNoEstimate) {
  const LoadedShip s = ship_with_thmd(engine::RollDampingModel::ikeda);
  EXPECT_FALSE(condition_inputs(s, {135.0, 0.2, 50.0}).roll_amplitude_estimate.has_value());
  EXPECT_FALSE(condition_inputs(s, {90.0, 0.25, 50.0}).roll_amplitude_estimate.has_value());
  EXPECT_FALSE(condition_inputs(s, {90.0, 0.2, 40.0}).roll_amplitude_estimate.has_value());
}

TEST(ConditionInputs, AComputedFroudeNumberFindsItsDecimalTwinByTheAxisRule) {
  const LoadedShip s = ship_with_thmd(engine::RollDampingModel::smp_option2);
  const double computed = 0.3 - 0.1;  // 0.19999999999999998: equal to 0.2 by io/axis_match.hpp only
  ASSERT_NE(computed, 0.2);
  const engine::ConditionInputs in = condition_inputs(s, {90.0, computed, 30.0});
  ASSERT_TRUE(in.roll_amplitude_estimate.has_value());
  EXPECT_EQ(*in.roll_amplitude_estimate, 111.0);
  EXPECT_EQ(in.roll_damping_entry, std::optional<std::size_t>(1));
}

TEST(ConditionInputs, OptionTwoGetsTheSet32EntryOfItsFroudeNumberAndNoneForAnother) {
  LoadedShip s = ship_with_thmd(engine::RollDampingModel::smp_option2);
  s.roll_amplitude_estimates.clear();
  EXPECT_EQ(condition_inputs(s, {180.0, 0.0, 50.0}).roll_damping_entry, std::optional<std::size_t>(0));
  EXPECT_EQ(condition_inputs(s, {135.0, 0.2, 40.0}).roll_damping_entry, std::optional<std::size_t>(1));
  EXPECT_FALSE(condition_inputs(s, {180.0, 0.3, 50.0}).roll_damping_entry.has_value());
}

TEST(ConditionInputs, OverASweepTheyFollowTheConditionGridWithinTheHull) {
  const LoadedShip s = ship_with_thmd(engine::RollDampingModel::smp_option2);
  const engine::ConditionMatrix sweep{{90.0, 135.0}, {0.2, 0.0, 0.3}, {30.0}, {1.0}};
  const engine::HullConditionInputs in = condition_inputs(s, sweep);
  ASSERT_EQ(in.size(), 2u * 3u * 1u);
  EXPECT_EQ(in[0], condition_inputs(s, {90.0, 0.2, 30.0}));
  EXPECT_EQ(in[1], condition_inputs(s, {90.0, 0.0, 30.0}));
  EXPECT_EQ(in[2], condition_inputs(s, {90.0, 0.3, 30.0}));
  EXPECT_EQ(in[3], condition_inputs(s, {135.0, 0.2, 30.0}));
  EXPECT_EQ(*in[1].roll_amplitude_estimate, 101.0);
  EXPECT_FALSE(in[3].roll_amplitude_estimate.has_value());
}

TEST(ConditionInputs, AShipWithoutThmdOrOptionTwoGivesNothingPerCondition) {
  LoadedShip s = ship_with_thmd(engine::RollDampingModel::ikeda);
  s.roll_amplitude_estimates.assign(8, std::nullopt);
  EXPECT_TRUE(condition_inputs(s, s.model.conditions).empty());
}

}  // namespace
}  // namespace seasweep::io
