#include "engine/roll/eddy_damping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace seasweep::engine {
namespace {

// Closed-form identities evaluated in double precision.
constexpr double kRoundOff = 1e-12;

TEST(LewisForm, IsTheCircleForUnitBeamDraftRatioAndQuarterPiFullness) {
  const LewisForm f = lewis_form(1.0, std::numbers::pi / 4.0);
  EXPECT_NEAR(f.a1, 0.0, kRoundOff);
  EXPECT_NEAR(f.a3, 0.0, kRoundOff);
}

TEST(LewisForm, ReproducesTheBeamDraftRatioAndFullnessItWasBuiltFrom) {
  for (const double h0 : {0.6, 1.0, 1.34, 2.5}) {
    for (const double sigma : {0.6, 0.8, 0.95}) {
      const LewisForm f = lewis_form(h0, sigma);
      // Lewis (1929): b = M (1 + a1 + a3), d = M (1 - a1 + a3), A = (pi/2) M^2 (1 - a1^2 - 3 a3^2).
      const double b = 1.0 + f.a1 + f.a3, d = 1.0 - f.a1 + f.a3;
      const double area = 0.5 * std::numbers::pi * (1.0 - f.a1 * f.a1 - 3.0 * f.a3 * f.a3);
      EXPECT_NEAR(b / d, h0, 1e-10) << h0 << " " << sigma;
      EXPECT_NEAR(area / (2.0 * b * d), sigma, 1e-10) << h0 << " " << sigma;
    }
  }
}

TEST(IkedaEstimatedBilgeRadius, IsTheRadiusOfACircleAndZeroForARectangle) {
  EXPECT_NEAR(ikeda_estimated_bilge_radius(2.0, 1.0, std::numbers::pi / 4.0), 1.0, kRoundOff);
  EXPECT_NEAR(ikeda_estimated_bilge_radius(3.0, 1.0, 1.0), 0.0, kRoundOff);
  // An over-full square-ish section is limited by the draft.
  EXPECT_LE(ikeda_estimated_bilge_radius(4.0, 1.0, 0.2), 1.0);
}

TEST(IkedaEddyDamping, IsProportionalToFrequencyTimesAmplitude) {
  const RollSectionShape s{25.4, 9.5, 0.95, 3.0};
  const double b = ikeda_eddy_damping_per_length(s, -0.02, 0.3, 0.05, 1025.0);
  EXPECT_GT(b, 0.0);
  EXPECT_NEAR(ikeda_eddy_damping_per_length(s, -0.02, 0.6, 0.1, 1025.0), 4.0 * b, kRoundOff * b);
}

TEST(IkedaEddyDamping, FallsAsTheBilgeRadiusGrows) {
  const double sharp = ikeda_eddy_coefficient({25.4, 9.5, 0.98, 0.5}, 0.0);
  const double round = ikeda_eddy_coefficient({25.4, 9.5, 0.98, 3.0}, 0.0);
  EXPECT_GT(sharp, round);
}

TEST(IkedaEddySpeedFactor, IsOneAtRestAndFallsTowardZeroWithSpeed) {
  EXPECT_EQ(ikeda_eddy_speed_factor(0.0, 0.4, 175.0), 1.0);
  double previous = 1.0;
  for (const double v : {1.0, 3.0, 6.0, 12.0}) {
    const double f = ikeda_eddy_speed_factor(v, 0.4, 175.0);
    EXPECT_LT(f, previous);
    previous = f;
  }
  const double k = 0.04 * 0.4 * 175.0 / 6.0;
  EXPECT_NEAR(ikeda_eddy_speed_factor(6.0, 0.4, 175.0), k * k / (1.0 + k * k), kRoundOff);
}

}  // namespace
}  // namespace seasweep::engine
