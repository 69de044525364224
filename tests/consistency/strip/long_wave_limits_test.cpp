// Long-wave limits of the motions (docs/theory/strip-theory.md §8.4-8.5): the ship follows the wave.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

// At lambda/L = 20 the Wigley hull has k T = 0.02 and omega/omega_n = 0.2 in heave and roll: the
// departures from wave following are O(k T) for heave and pitch (2 %) and O((omega/omega_n)^2)
// for sway and roll (about 4 %, the roll natural frequency being the lower one).
constexpr double kLongRatio = 20.0;
constexpr double kVerticalTolerance = 0.02;
constexpr double kLateralTolerance = 0.05;
constexpr double kPhaseToleranceDeg = 2.0;

// Exact wave following needs the Froude-Krylov pitch moment of the surge pressure, a model switch
// that is off by default (STF70 eq. 19); model_switches_test.cpp measures what it does.
engine::ModelOptions wave_following_model() {
  engine::ModelOptions m;
  m.surge_pressure_pitch_moment = true;
  return m;
}

const test::SolvedHull& hull() {
  static const test::SolvedHull h =
      test::wigley_case({}, 21, 9, {180.0, 90.0}, {0.0, 0.3}, {kLongRatio, 2 * kLongRatio}, 30, {}, false,
                        wave_following_model());
  return h;
}

std::complex<double> mode(const ConditionResult& r, std::size_t w, int j) {
  return r.motion[w * kDegreesOfFreedom + j];
}
double lag_deg(std::complex<double> x) { return -std::arg(x) * 180.0 / std::numbers::pi; }

class HeadSeas : public ::testing::TestWithParam<double> {};

TEST_P(HeadSeas, HeaveTendsToOneInPhaseAndPitchToOneLeadingByNinetyDegrees) {
  const ConditionResult r =
      solve_condition(hull().prepared, {180.0, GetParam(), 50.0}, {kLongRatio, 2 * kLongRatio});
  ASSERT_EQ(r.status, ConditionStatus::ok) << r.message;
  EXPECT_NEAR(std::abs(mode(r, 0, 2)), 1.0, kVerticalTolerance);
  EXPECT_NEAR(lag_deg(mode(r, 0, 2)), 0.0, kPhaseToleranceDeg);
  // P-frame pitch (bow up) leads the crest at the origin: eta5 -> +i k zeta_a, lag -90 deg.
  EXPECT_NEAR(std::abs(mode(r, 0, 4)), 1.0, kVerticalTolerance);
  EXPECT_NEAR(lag_deg(mode(r, 0, 4)), -90.0, kPhaseToleranceDeg);
  EXPECT_LT(std::abs(std::abs(mode(r, 1, 2)) - 1.0), std::abs(std::abs(mode(r, 0, 2)) - 1.0) + 1e-3)
      << "heave converges";
  for (int j : {1, 3, 5}) EXPECT_LT(std::abs(mode(r, 0, j)), 1e-9) << "no lateral motion in head seas";
}

INSTANTIATE_TEST_SUITE_P(FroudeNumbers, HeadSeas, ::testing::Values(0.0, 0.3));

TEST(BeamSeasAtZeroSpeed, RollPerWaveSlopeAndSwayTendToOne) {
  const ConditionResult r = solve_condition(hull().prepared, {90.0, 0.0, 50.0}, {kLongRatio, 2 * kLongRatio});
  ASSERT_EQ(r.status, ConditionStatus::ok) << r.message;
  // Waves from starboard: the starboard side rises first, eta4 -> +i k zeta_a; sway follows the
  // orbital displacement towards port, eta2 -> +i zeta_a (lag -90 deg).
  EXPECT_NEAR(std::abs(mode(r, 0, 3)), 1.0, kLateralTolerance);
  EXPECT_NEAR(lag_deg(mode(r, 0, 3)), -90.0, kPhaseToleranceDeg);
  EXPECT_NEAR(std::abs(mode(r, 0, 1)), 1.0, kLateralTolerance);
  EXPECT_NEAR(lag_deg(mode(r, 0, 1)), -90.0, kPhaseToleranceDeg);
  EXPECT_NEAR(std::abs(mode(r, 0, 2)), 1.0, kVerticalTolerance);
  // The error is O(omega^2): doubling lambda should about halve it.
  const double e20 = std::abs(std::abs(mode(r, 0, 3)) - 1.0), e40 = std::abs(std::abs(mode(r, 1, 3)) - 1.0);
  EXPECT_LT(e40, 0.7 * e20);
}

}  // namespace
}  // namespace seasweep::engine
