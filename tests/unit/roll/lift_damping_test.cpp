#include "engine/roll/lift_damping.hpp"

#include <gtest/gtest.h>

#include "engine/roll/wave_damping_speed.hpp"

namespace seasweep::engine {
namespace {

// Closed-form identities evaluated in double precision.
constexpr double kRoundOff = 1e-12;

TEST(IkedaHullLift, VanishesAtRestAndGrowsLinearlyWithSpeed) {
  const LiftParticulars p{175.0, 25.4, 9.5, 0.95, -0.02};
  EXPECT_EQ(ikeda_hull_lift_damping(p, 0.0, 1025.0), 0.0);
  const double one = ikeda_hull_lift_damping(p, 1.0, 1025.0);
  EXPECT_GT(one, 0.0);
  EXPECT_NEAR(ikeda_hull_lift_damping(p, 7.0, 1025.0), 7.0 * one, kRoundOff * one);
}

TEST(IkedaLiftKappa, StepsWithTheMidshipCoefficient) {
  EXPECT_EQ(ikeda_lift_kappa(0.90), 0.0);
  EXPECT_EQ(ikeda_lift_kappa(0.95), 0.1);
  EXPECT_EQ(ikeda_lift_kappa(0.98), 0.3);
}

TEST(IkedaWaveSpeedFactor, IsOneAtRest) {
  // At tau = 0 the tanh is tanh(-6) = -1 + 1.2e-5 and the peak term exp(-9.375) = 8.5e-5 times
  // (2 A1 - A2 - 1), which is about 20 for the S-175 at T = 20 s.
  constexpr double kRestResidual = 2e-3;
  EXPECT_NEAR(ikeda_wave_speed_factor(0.314, 0.0, 9.5, 9.81), 1.0, kRestResidual);
  EXPECT_NEAR(ikeda_wave_speed_factor(1.0, 0.0, 9.5, 9.81), 1.0, kRestResidual);
}

}  // namespace
}  // namespace seasweep::engine
