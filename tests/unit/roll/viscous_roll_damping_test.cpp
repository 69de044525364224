#include "engine/roll/viscous_roll_damping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "engine/errors.hpp"
#include "engine/roll/equivalent_linearisation.hpp"

namespace seasweep::engine {
namespace {

// Sums of a few dozen positive terms: round-off only.
constexpr double kSumRoundOff = 1e-12;
// The local linear/quadratic split uses a central difference of relative step 1e-4.
constexpr double kSplitDifference = 1e-6;

// A ship-like hull: rounded-bilge sections (B 16 m, d 6 m, R 2 m amidships) whose breadth
// narrows as 1 - 0.6 xi^2 towards the ends, 11 stations over 100 m.
Hull test_hull() {
  const double length = 100.0, half_beam = 8.0, draft = 6.0, radius = 2.0;
  std::vector<Station> stations;
  for (int i = 0; i <= 10; ++i) {
    Station s;
    s.x_from_fp = length * i / 10.0;
    if (i > 0 && i < 10) {
      const double xi = (i - 5) / 5.0, scale = 1.0 - 0.6 * xi * xi;
      s.offsets.push_back({scale * half_beam, 0.0});
      for (int j = 0; j <= 8; ++j) {
        const double t = 0.5 * std::numbers::pi * j / 8.0;
        s.offsets.push_back(
            {scale * (half_beam - radius + radius * std::cos(t)), -(draft - radius + radius * std::sin(t))});
      }
      s.offsets.push_back({0.0, -draft});
    }
    stations.push_back(s);
  }
  return Hull("rounded", length, 2.0 * half_beam, stations);
}

RollDampingInput keel_input(RollDampingModel model) {
  RollDampingInput in;
  in.model = model;
  in.submerged_length = 100.0;
  in.bilge_radius.assign(9, 2.0);
  in.eddy_shape_class.assign(9, 2);
  in.bilge_keels = true;
  in.bilge_keel_length = 40.0;
  in.bilge_keel_width = 0.4;
  in.bilge_keel_sections.assign(9, BilgeKeelSection{});
  for (int k = 3; k <= 5; ++k) in.bilge_keel_sections[k].length_on_section = 0.4;
  return in;
}

void expect_sums_consistent(const ViscousRollDamping& d) {
  double total = 0.0;
  for (const auto& c : d.components) {
    EXPECT_NEAR(std::accumulate(c.per_strip.begin(), c.per_strip.end(), 0.0), c.total,
                kSumRoundOff * std::abs(c.total))
        << c.name;
    total += c.total;
  }
  EXPECT_NEAR(total, d.total, kSumRoundOff * std::abs(d.total));
  EXPECT_NEAR(std::accumulate(d.per_strip.begin(), d.per_strip.end(), 0.0), d.total,
              kSumRoundOff * std::abs(d.total));
  EXPECT_NEAR(std::accumulate(d.linear_per_strip.begin(), d.linear_per_strip.end(), 0.0), d.linear,
              kSumRoundOff * std::abs(d.total));
}

const RollDampingCondition kCondition{5.0, 0.6, 0.1, 0};

TEST(ViscousRollDamping, SectionalValuesSumToTheTotalsForEveryModel) {
  const Hull hull = test_hull();
  RollDampingInput option2 = keel_input(RollDampingModel::smp_option2);
  option2.totals_per_froude = {{1.0e6, 2.0e7}};
  for (const int method : {1, 2}) {
    option2.option2_method = method;
    option2.percentages.assign(9, {RollDampingPair{100.0 / 9.0, 100.0 / 9.0}});
    expect_sums_consistent(ViscousRollDampingModel(hull, option2, 1.0).evaluate(kCondition));
  }
  for (const RollDampingModel m : {RollDampingModel::smp_option1, RollDampingModel::ikeda}) {
    const ViscousRollDamping d = ViscousRollDampingModel(hull, keel_input(m), 1.0).evaluate(kCondition);
    EXPECT_GT(d.total, 0.0);
    expect_sums_consistent(d);
  }
  RollDampingInput potential_only;
  potential_only.model = RollDampingModel::none;
  const ViscousRollDamping none = ViscousRollDampingModel(hull, potential_only, 1.0).evaluate(kCondition);
  EXPECT_EQ(none.total, 0.0);
  EXPECT_EQ(none.per_strip.size(), hull.strips().size());
}

TEST(ViscousRollDamping, LinearPlusLinearisedQuadraticPartIsTheEquivalentDamping) {
  const Hull hull = test_hull();
  for (const RollDampingModel m : {RollDampingModel::smp_option1, RollDampingModel::ikeda}) {
    const ViscousRollDamping d = ViscousRollDampingModel(hull, keel_input(m), 1.0).evaluate(kCondition);
    const double rebuilt =
        equivalent_linear_damping({d.linear, d.quadratic, 0.0}, kCondition.omega, kCondition.amplitude);
    EXPECT_NEAR(rebuilt, d.total, kSumRoundOff * d.total);
  }
}

TEST(ViscousRollDamping, Option1SplitsLaminarFrictionAsLinearAndEddyAsQuadratic) {
  RollDampingInput in = keel_input(RollDampingModel::smp_option1);
  in.bilge_keels = false;
  in.flow = FlowRegime::laminar;
  const ViscousRollDamping d = ViscousRollDampingModel(test_hull(), in, 1.0).evaluate(kCondition);
  ASSERT_EQ(d.components.size(), 2u);
  const double friction = d.components[0].total, eddy = d.components[1].total;
  EXPECT_NEAR(d.linear, friction, kSplitDifference * d.total);
  EXPECT_NEAR(d.quadratic * kQuadraticEquivalenceFactor * kCondition.omega * kCondition.amplitude, eddy,
              kSplitDifference * d.total);
}

TEST(ViscousRollDamping, Option2WithoutQuadraticPartIsExactlyTheLinearTotal) {
  RollDampingInput in;
  in.model = RollDampingModel::smp_option2;
  in.option2_method = 1;
  in.totals_per_froude = {{3.0e6, 0.0}, {4.0e6, 0.0}};
  in.percentages.assign(9, {RollDampingPair{10.0, 0.0}, RollDampingPair{10.0, 0.0}});
  in.percentages[4] = {RollDampingPair{20.0, 0.0}, RollDampingPair{20.0, 0.0}};
  const ViscousRollDampingModel model(test_hull(), in, 1.0);
  for (const double omega : {0.2, 0.7, 1.5}) {
    for (const double amplitude : {0.0, 0.1, 0.5}) {
      const ViscousRollDamping d = model.evaluate({3.0, omega, amplitude, 1});
      EXPECT_NEAR(d.total, 4.0e6, kSumRoundOff * 4.0e6);
      EXPECT_EQ(d.quadratic, 0.0);
      EXPECT_NEAR(d.per_strip[4], 0.2 * 4.0e6, kSumRoundOff * 4.0e6);
      EXPECT_NEAR(d.per_strip[0], 0.1 * 4.0e6, kSumRoundOff * 4.0e6);
    }
  }
}

TEST(ViscousRollDamping, Option2AddsTheLinearisedQuadraticTotal) {
  RollDampingInput in;
  in.model = RollDampingModel::smp_option2;
  in.option2_method = 1;
  in.totals_per_froude = {{3.0e6, 5.0e7}};
  in.percentages.assign(9, {RollDampingPair{100.0 / 9.0, 100.0 / 9.0}});
  const ViscousRollDamping d = ViscousRollDampingModel(test_hull(), in, 1.0).evaluate({0.0, 0.5, 0.2, 0});
  const double expected = equivalent_linear_damping({3.0e6, 5.0e7, 0.0}, 0.5, 0.2);
  EXPECT_NEAR(d.total, expected, kSumRoundOff * expected);
  EXPECT_NEAR(d.linear, 3.0e6, kSumRoundOff * expected);
  EXPECT_NEAR(d.quadratic, 5.0e7, kSumRoundOff * 5.0e7);
}

TEST(ViscousRollDamping, Option2Method2SpreadsTheTotalsLikeOption1) {
  const Hull hull = test_hull();
  RollDampingInput in = keel_input(RollDampingModel::smp_option2);
  in.option2_method = 2;
  in.totals_per_froude = {{2.0e6, 1.0e7}};
  const ViscousRollDamping d = ViscousRollDampingModel(hull, in, 1.0).evaluate(kCondition);
  const ViscousRollDamping o1 =
      ViscousRollDampingModel(hull, keel_input(RollDampingModel::smp_option1), 1.0).evaluate(kCondition);
  const double total = equivalent_linear_damping({2.0e6, 1.0e7, 0.0}, kCondition.omega, kCondition.amplitude);
  EXPECT_NEAR(d.total, total, kSumRoundOff * total);
  for (std::size_t k = 0; k < d.per_strip.size(); ++k) {
    EXPECT_NEAR(d.per_strip[k] / d.total, o1.per_strip[k] / o1.total, kSumRoundOff) << k;
  }
}

TEST(ViscousRollDamping, Option2RejectsPercentagesThatDoNotSumToOneHundred) {
  RollDampingInput in;
  in.model = RollDampingModel::smp_option2;
  in.option2_method = 1;
  in.totals_per_froude = {{3.0e6, 0.0}};
  in.percentages.assign(9, {RollDampingPair{10.0, 0.0}});
  EXPECT_THROW(ViscousRollDampingModel(test_hull(), in, 1.0), ModelError);
}

TEST(ViscousRollDamping, BilgeKeelsAddDamping) {
  const Hull hull = test_hull();
  for (const RollDampingModel m : {RollDampingModel::smp_option1, RollDampingModel::ikeda}) {
    RollDampingInput bare = keel_input(m);
    bare.bilge_keels = false;
    const double with = ViscousRollDampingModel(hull, keel_input(m), 1.0).evaluate(kCondition).total;
    const double without = ViscousRollDampingModel(hull, bare, 1.0).evaluate(kCondition).total;
    EXPECT_GT(with, without);
  }
}

TEST(ViscousRollDamping, KeelWithoutSet28RowsIsCentredOnTheFullestSectionWithItsLength) {
  RollDampingInput in = keel_input(RollDampingModel::ikeda);
  in.bilge_keel_sections.clear();
  const ViscousRollDampingModel model(test_hull(), in, 1.0);
  double length = 0.0;
  for (const RollSection& s : model.sections()) length += s.keel_length;
  EXPECT_NEAR(length, 40.0, kSumRoundOff * 40.0);
  EXPECT_GT(model.sections()[4].keel_length, 0.0);
  EXPECT_EQ(model.sections()[0].keel_length, 0.0);
}

TEST(IkedaRollDamping, FrictionGrowsAndEddyFallsWithSpeed) {
  const ViscousRollDampingModel model(test_hull(), keel_input(RollDampingModel::ikeda), 1.0);
  const ViscousRollDamping slow = model.evaluate({1.0, 0.6, 0.1, 0});
  const ViscousRollDamping fast = model.evaluate({8.0, 0.6, 0.1, 0});
  EXPECT_GT(fast.components[0].total, slow.components[0].total);  // friction
  EXPECT_LT(fast.components[1].total, slow.components[1].total);  // eddy
  EXPECT_GT(fast.components[2].total, slow.components[2].total);  // hull lift
  EXPECT_EQ(model.evaluate({0.0, 0.6, 0.1, 0}).components[2].total, 0.0);
}

TEST(Option1RollDamping, TurbulentFrictionExceedsLaminar) {
  RollDampingInput in = keel_input(RollDampingModel::smp_option1);
  in.flow = FlowRegime::laminar;
  const double laminar =
      ViscousRollDampingModel(test_hull(), in, 1.0).evaluate(kCondition).components[0].total;
  in.flow = FlowRegime::turbulent;
  const double turbulent =
      ViscousRollDampingModel(test_hull(), in, 1.0).evaluate(kCondition).components[0].total;
  EXPECT_GT(turbulent, laminar);
}

TEST(ViscousRollDamping, RejectsPerStationInputsOfTheWrongCount) {
  RollDampingInput in = keel_input(RollDampingModel::smp_option1);
  in.bilge_radius.assign(5, 1.0);
  EXPECT_THROW(ViscousRollDampingModel(test_hull(), in, 1.0), ModelError);
  in = keel_input(RollDampingModel::smp_option1);
  in.eddy_shape_class[2] = 7;
  EXPECT_THROW(ViscousRollDampingModel(test_hull(), in, 1.0), ModelError);
}

}  // namespace
}  // namespace seasweep::engine
