#include "engine/roll/friction_damping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace seasweep::engine {
namespace {

constexpr double kRho = 1025.0, kNu = 1.15e-6;
// Ikeda's 0.787 and 0.787 x 0.00814 are the 3-digit roundings of Kato's (4/3pi) 1.328/sqrt(0.512)
// = 0.7877 and (4/3pi) 0.014 / 0.512^0.114 = 0.006413: the two forms agree to within 0.15 %.
constexpr double kKatoIkedaRounding = 1.5e-3;
// Closed-form identities evaluated in double precision.
constexpr double kRoundOff = 1e-12;

TEST(KatoFriction, TurbulentFormEqualsIkedasFormulaSoTheTurbulentConstantIs0014) {
  for (const double radius : {0.5, 3.0, 9.56}) {
    for (const double omega : {0.3, 1.0, 5.0}) {
      for (const double amplitude : {0.02, 0.0873, 0.3}) {
        const double kato =
            kato_friction_damping(100.0, radius, omega, amplitude, kNu, FlowRegime::turbulent, kRho);
        const double ikeda = ikeda_friction_damping(100.0, radius, omega, amplitude, kNu, kRho);
        EXPECT_NEAR(kato, ikeda, kKatoIkedaRounding * ikeda) << radius << " " << omega << " " << amplitude;
      }
    }
  }
}

TEST(KatoFriction, LaminarDampingIsIndependentOfTheAmplitudeAndTurbulentAddsKatosTerm) {
  const double s = 5404.0, r = 9.56, w = 0.314;
  const double laminar = kato_friction_damping(s, r, w, 0.0873, kNu, FlowRegime::laminar, kRho);
  EXPECT_NEAR(laminar, kato_friction_damping(s, r, w, 0.3, kNu, FlowRegime::laminar, kRho),
              kRoundOff * laminar);
  EXPECT_NEAR(laminar, kato_friction_damping(s, r, w, 0.0, kNu, FlowRegime::laminar, kRho),
              kRoundOff * laminar);
  const double turbulent = kato_friction_damping(s, r, w, 0.0873, kNu, FlowRegime::turbulent, kRho);
  const double rn = 0.512 * std::pow(r * 0.0873, 2) * w / kNu;
  const double addition =
      4.0 / (3.0 * std::numbers::pi) * kRho * s * std::pow(r, 3) * 0.0873 * w * 0.014 * std::pow(rn, -0.114);
  EXPECT_NEAR(turbulent - laminar, addition, kRoundOff * turbulent);
  EXPECT_GT(turbulent, laminar);
}

TEST(KatoFriction, CoefficientIsBlasiusInLaminarFlow) {
  const double rn = 0.512 * std::pow(2.0 * 0.1, 2) * 1.0 / kNu;
  EXPECT_NEAR(kato_friction_coefficient(2.0, 1.0, 0.1, kNu, FlowRegime::laminar), 1.328 / std::sqrt(rn),
              kRoundOff);
}

TEST(KatoFriction, RadiusAndSurfaceFollowKatosApproximation) {
  const double s = kato_wetted_surface(175.0, 25.4, 9.5, 0.58);
  EXPECT_NEAR(s, 175.0 * (1.7 * 9.5 + 0.58 * 25.4), kRoundOff * s);
  // G 0.02 m above the waterline (OG = -0.02 positive down) makes the radius 0.04/pi longer.
  const double r0 = kato_friction_radius({s, 175.0, 0.58, 0.0});
  EXPECT_NEAR(kato_friction_radius({s, 175.0, 0.58, -0.02}) - r0, 0.04 / std::numbers::pi, kRoundOff * r0);
}

TEST(IkedaFrictionSpeedFactor, GrowsLinearlyWithSpeedFromOne) {
  EXPECT_EQ(ikeda_friction_speed_factor(0.0, 0.5, 100.0), 1.0);
  EXPECT_NEAR(ikeda_friction_speed_factor(5.0, 0.5, 100.0), 1.0 + 4.1 * 5.0 / 50.0, kRoundOff);
  EXPECT_GT(ikeda_friction_speed_factor(6.0, 0.5, 100.0), ikeda_friction_speed_factor(5.0, 0.5, 100.0));
}

}  // namespace
}  // namespace seasweep::engine
