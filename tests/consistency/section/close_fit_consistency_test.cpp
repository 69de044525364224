// Consistency checks of the close-fit solver: energy, symmetry, reciprocity, analytic limits.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "engine/section/close_fit.hpp"
#include "engine/section/standard_shapes.hpp"

namespace seasweep::engine {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.81;

// docs/theory/frank-close-fit.md §5: b_jk = rho g^2 Re(A_j conj(A_k)) / omega^3.
double far_field_damping(std::complex<double> a, std::complex<double> b, double omega) {
  return kRho * kG * kG * (a * std::conj(b)).real() / std::pow(omega, 3);
}

// The pressure integral and the far-field amplitude are two discretisations of the same damping
// and differ by the first-order panel error: up to 0.44 % (rectangle b33) at the default 48
// panels, at most 0.12 % at 128 panels per half section (docs/validation-section.md).
constexpr double kEnergyTolerance = 0.005;
constexpr int kEnergyPanels = 128;

void expect_energy_balance(const HalfContour& contour, double half_beam, bool check_roll) {
  CloseFitOptions options;
  options.irregular =
      IrregularFrequencyMode::none;  // Kb below the first irregular frequency (1.71 for the rectangle)
  options.panels_per_segment = kEnergyPanels / static_cast<int>(contour.size() - 1);
  for (double kb : {0.3, 0.7, 1.0, 1.3}) {
    const double omega = std::sqrt(kb * kG / half_beam);
    const SectionSolution s = solve_section(contour, SectionKind::surface_piercing, omega, kRho, kG, options);
    const SectionCoefficients& c = s.coefficients;
    EXPECT_NEAR(c.b33, far_field_damping(s.wave_heave, s.wave_heave, omega), kEnergyTolerance * c.b33)
        << "Kb " << kb;
    EXPECT_NEAR(c.b22, far_field_damping(s.wave_sway, s.wave_sway, omega), kEnergyTolerance * c.b22)
        << "Kb " << kb;
    if (!check_roll) continue;
    EXPECT_NEAR(c.b44, far_field_damping(s.wave_roll, s.wave_roll, omega), kEnergyTolerance * c.b44)
        << "Kb " << kb;
    // The cross term is compared on the scale sqrt(b22 b44) of the Cauchy-Schwarz bound.
    EXPECT_NEAR(c.b24, far_field_damping(s.wave_sway, s.wave_roll, omega),
                kEnergyTolerance * std::sqrt(c.b22 * c.b44))
        << "Kb " << kb;
  }
}

TEST(EnergyBalance, HoldsForTheSemicircle) { expect_energy_balance(semicircle_contour(1.0, 32), 1.0, false); }
TEST(EnergyBalance, HoldsForTheRectangleOfBeamToDraftTwo) {
  expect_energy_balance(rectangle_contour(2.0, 1.0), 1.0, true);
}
TEST(EnergyBalance, HoldsForTheTriangle) { expect_energy_balance(triangle_contour(2.0, 1.0), 1.0, true); }

TEST(SemicircleRoll, ProducesNoRollMomentAboutTheWaterlinePoint) {
  // Every pressure force on a circle passes through its centre O (docs/theory/frank-close-fit.md §5.1). With
  // one panel per chord every panel normal passes through O, so the discrete roll terms vanish to round-off.
  CloseFitOptions options;
  options.panels_per_segment = 1;
  const double r = 1.0;
  for (double kr : {0.2, 1.0, 2.2}) {
    const SectionSolution s = solve_section(semicircle_contour(r, 64), SectionKind::surface_piercing,
                                            std::sqrt(kr * kG / r), kRho, kG, options);
    const SectionCoefficients& c = s.coefficients;
    const double scale = std::abs(c.a22) * r * r;
    constexpr double kRoundOff = 1e-8;  // the bound; observed about 1e-16
    EXPECT_LT(std::abs(c.a44), kRoundOff * scale);
    EXPECT_LT(std::abs(c.b44), kRoundOff * scale);
    EXPECT_LT(std::abs(c.a24) * r, kRoundOff * scale);
    EXPECT_LT(std::abs(c.b24) * r, kRoundOff * scale);
  }
}

TEST(Reciprocity, GivesEqualSwayRollCrossCoefficientsForTheRectangle) {
  // a24 = a42 and b24 = b42 hold exactly for the continuous problem; the discrete ones differ by the
  // panel error: measured 0.16 % at the default refinement, 0.03 % at 64 panels per side.
  constexpr double kReciprocityTolerance = 0.005;
  CloseFitOptions options;
  options.panels_per_segment = 64;
  for (double kb : {0.3, 1.0, 2.0}) {
    const SectionCoefficients c = solve_section(rectangle_contour(2.0, 1.0), SectionKind::surface_piercing,
                                                std::sqrt(kb * kG), kRho, kG, options)
                                      .coefficients;
    EXPECT_NEAR(c.a24, c.a42, kReciprocityTolerance * std::abs(c.a42)) << "Kb " << kb;
    EXPECT_NEAR(c.b24, c.b42, kReciprocityTolerance * std::abs(c.b42)) << "Kb " << kb;
  }
}

// Discretisation error of the default panelling on these shapes: +0.5 % (docs/validation-section.md).
constexpr double kLimitTolerance = 0.01;

TEST(HighFrequencyLimit, GivesHalfTheDisplacedMassForTheHeavingSemicircle) {
  const double r = 1.0;
  const double half_disc = kRho * std::numbers::pi * r * r / 2.0;
  const HalfContour c = semicircle_contour(r, 32);
  const SectionCoefficients limit =
      solve_section(c, SectionKind::surface_piercing, std::numeric_limits<double>::infinity(), kRho, kG)
          .coefficients;
  EXPECT_NEAR(limit.a33, half_disc, kLimitTolerance * half_disc);
  // A large finite frequency approaches the limit: KR = 200 differs from it by the O(1/KR) term.
  const SectionCoefficients high =
      solve_section(c, SectionKind::surface_piercing, std::sqrt(200.0 * kG / r), kRho, kG).coefficients;
  EXPECT_NEAR(high.a33, limit.a33, kLimitTolerance * half_disc);
  EXPECT_LT(high.b33, 0.01 * half_disc * std::sqrt(kG / r));
}

TEST(LowFrequencyLimit, GivesHalfTheDisplacedMassForTheSwayingSemicircle) {
  const double r = 1.0;
  const double half_disc = kRho * std::numbers::pi * r * r / 2.0;
  const SectionCoefficients c = solve_section(semicircle_contour(r, 32), SectionKind::surface_piercing,
                                              std::sqrt(1e-4 * kG / r), kRho, kG)
                                    .coefficients;
  EXPECT_NEAR(c.a22, half_disc, kLimitTolerance * half_disc);
}

TEST(SubmergedCircle, TendsToTheDisplacedMassInHeaveAndSwayFarBelowTheSurface) {
  // Deep circle: a = rho pi R^2 (1 + O((R/2h)^2)); at h = 10 R the free-surface term is 0.25 % and
  // the panel error of 64 chords about +0.5 %.
  const double r = 1.0, h = 10.0;
  const double disc = kRho * std::numbers::pi * r * r;
  for (double kr : {0.2, 1.0, 3.0}) {
    const SectionCoefficients c = solve_section(submerged_circle_contour(r, h, 64), SectionKind::submerged,
                                                std::sqrt(kr * kG / r), kRho, kG)
                                      .coefficients;
    EXPECT_NEAR(c.a33, disc, kLimitTolerance * disc) << "KR " << kr;
    EXPECT_NEAR(c.a22, disc, kLimitTolerance * disc) << "KR " << kr;
    EXPECT_NEAR(c.a33, c.a22, 1e-6 * disc) << "heave and sway of a submerged circle coincide (Ogilvie 1963)";
  }
}

}  // namespace
}  // namespace seasweep::engine
