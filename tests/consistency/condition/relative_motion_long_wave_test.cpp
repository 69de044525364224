// The long-wave limit of the motions at points from a strip-theory solve of Wigley I
// (docs/theory/point-motion.md §4): the ship follows the wave, so the relative motion vanishes and the points
// move with the water surface.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/condition/point_motion.hpp"
#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

constexpr double kLongRatio = 20.0;
// At lambda/L = 20 heave and pitch depart from wave following by O(k T) = 2 % (long_wave_limits_test)
// and the wave's curvature over the half length adds (k L/2)^2 / 2 = 1.2 %: 5 % of the wave
// amplitude bounds the relative motion at the ends.
constexpr double kRelativeTolerance = 0.05;
// The departure is O(k) or smaller: doubling lambda must at least nearly halve it.
constexpr double kConvergenceFactor = 0.6;

const test::SolvedHull& hull() {
  static const test::SolvedHull h =
      test::wigley_case({}, 21, 9, {180.0, 150.0}, {0.0, 0.3}, {kLongRatio, 2 * kLongRatio});
  return h;
}

// Bow and stern on the deck edge, a bridge wing above midship, a point at the keel.
const ShipPoint kPoints[] = {{-1.45, 0.0, 0.1}, {1.45, 0.05, 0.1}, {-0.5, 0.15, 0.25}, {0.0, 0.0, -0.1875}};

class LongWaves : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(LongWaves, RelativeMotionTendsToZeroAtEveryPoint) {
  const auto [heading, fn] = GetParam();
  const std::vector<double> ratios{kLongRatio, 2 * kLongRatio};
  const ConditionResult r = solve_condition(hull().prepared, {heading, fn, 50.0}, ratios);
  ASSERT_EQ(r.status, ConditionStatus::ok) << r.message;
  const double mu = heading * std::numbers::pi / 180.0;
  for (const ShipPoint& p : kPoints) {
    double relative[2];
    for (std::size_t w = 0; w < 2; ++w) {
      IncidentWave wave;
      wave.wavenumber = r.wavenumber[w];
      wave.kx = -wave.wavenumber * std::cos(mu);
      wave.ky = -wave.wavenumber * std::sin(mu);
      const Vector6cd eta =
          motions_from_stored(Eigen::Map<const Vector6cd>(&r.motion[w * kDegreesOfFreedom]), wave.wavenumber);
      relative[w] = std::abs(relative_motion(eta, wave, p));
      // The point's vertical motion then matches the local wave in amplitude too.
      EXPECT_NEAR(std::abs(point_motion(eta, r.encounter_frequency[w], p).displacement(2)), 1.0,
                  kRelativeTolerance);
    }
    EXPECT_LT(relative[0], kRelativeTolerance) << "x = " << p.x << ", y = " << p.y;
    EXPECT_LT(relative[1], kConvergenceFactor * relative[0]) << "x = " << p.x << ", y = " << p.y;
  }
}

INSTANTIATE_TEST_SUITE_P(HeadAndBowSeas, LongWaves,
                         ::testing::Combine(::testing::Values(180.0, 150.0), ::testing::Values(0.0, 0.3)));

}  // namespace
}  // namespace seasweep::engine
