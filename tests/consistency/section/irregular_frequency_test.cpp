// Irregular frequencies of the B/T = 2 rectangle: the unremedied spike, the lid, SMP's interpolation.
#include "engine/section/irregular_frequency.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/section/close_fit.hpp"
#include "engine/section/frequency_grid.hpp"
#include "engine/section/section_table.hpp"
#include "engine/section/standard_shapes.hpp"

namespace seasweep::engine {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.81;
constexpr double kBeam = 2.0, kDraft = 1.0, kHalfBeam = 1.0;

double omega_of(double kb) { return std::sqrt(kb * kG / kHalfBeam); }

// Kb of the largest deviation between `none` and `lid` on a fine scan, and of the largest condition number.
struct Spike {
  double deviation_at = 0.0;
  double condition_at = 0.0;
};

Spike scan(double from, double to, bool symmetric) {
  CloseFitOptions none, lid;
  none.irregular = IrregularFrequencyMode::none;
  lid.lid.omega_max = omega_of(4.0);
  Spike spike;
  double worst = 0.0, worst_condition = 0.0;
  for (double kb = from; kb <= to; kb += 0.002) {
    const SectionSolution a = solve_section(rectangle_contour(kBeam, kDraft), SectionKind::surface_piercing,
                                            omega_of(kb), kRho, kG, none);
    const SectionSolution b = solve_section(rectangle_contour(kBeam, kDraft), SectionKind::surface_piercing,
                                            omega_of(kb), kRho, kG, lid);
    const double deviation = symmetric ? std::abs(a.coefficients.a33 - b.coefficients.a33)
                                       : std::abs(a.coefficients.a22 - b.coefficients.a22);
    const double condition = symmetric ? a.condition_symmetric : a.condition_antisymmetric;
    if (deviation > worst) worst = deviation, spike.deviation_at = kb;
    if (condition > worst_condition) worst_condition = condition, spike.condition_at = kb;
  }
  return spike;
}

// The criterion; the scan step (0.002 in Kb) resolves 0.1 %.
constexpr double kLocationTolerance = 0.01;

TEST(IrregularFrequency, SpoilsHeaveWithoutRemedyAtTheRectangleFormulaFrequency) {
  const double expected = rectangle_irregular_wavenumber(kBeam, kDraft, 1) * kHalfBeam;  // Kb = 1.7127
  const Spike spike = scan(1.60, 1.85, true);
  EXPECT_NEAR(spike.deviation_at, expected, kLocationTolerance * expected);
  EXPECT_NEAR(spike.condition_at, expected, kLocationTolerance * expected);
}

TEST(IrregularFrequency, SpoilsSwayWithoutRemedyAtTheSecondRectangleFormulaFrequency) {
  const double expected = rectangle_irregular_wavenumber(kBeam, kDraft, 2) * kHalfBeam;  // Kb = 3.1533
  const Spike spike = scan(3.05, 3.25, false);
  EXPECT_NEAR(spike.deviation_at, expected, kLocationTolerance * expected);
  EXPECT_NEAR(spike.condition_at, expected, kLocationTolerance * expected);
}

TEST(IrregularFrequency, SpoilsTheSemicircleAtTheOwnComputedInteriorEigenvalue) {
  // semicircle_irregular_frequencies_own_computation.csv (Rayleigh-Ritz of the interior problem):
  // KR = 1.81816 for heave. Own computation, so a consistency check, not an authority.
  constexpr double kRitzHeaveKr = 1.81816;
  CloseFitOptions none;
  none.irregular = IrregularFrequencyMode::none;
  double worst = 0.0, at = 0.0;
  for (double kr = 1.76; kr <= 1.88; kr += 0.002) {
    const double c = solve_section(semicircle_contour(1.0, 32), SectionKind::surface_piercing,
                                   std::sqrt(kr * kG), kRho, kG, none)
                         .condition_symmetric;
    if (c > worst) worst = c, at = kr;
  }
  EXPECT_NEAR(at, kRitzHeaveKr, kLocationTolerance * kRitzHeaveKr);
}

TEST(IrregularFrequency, LeavesTheLidSolutionSmoothAcrossTheBand) {
  // Second differences on a step of 0.01 in Kb: a smooth curve with a'' = O(1) gives ~1e-4 (measured
  // 2e-5 with the lid); the unremedied spike gives 8e-2.
  constexpr double kSmoothSecondDifference = 2e-4;
  CloseFitOptions lid;
  lid.lid.omega_max = omega_of(4.0);
  const double scale = kRho * kBeam * kDraft;
  std::vector<double> a33, b33;
  for (double kb = 1.50; kb <= 1.95; kb += 0.01) {
    const SectionCoefficients c = solve_section(rectangle_contour(kBeam, kDraft),
                                                SectionKind::surface_piercing, omega_of(kb), kRho, kG, lid)
                                      .coefficients;
    a33.push_back(c.a33 / scale);
    b33.push_back(c.b33 / scale);
  }
  for (std::size_t i = 2; i < a33.size(); ++i) {
    EXPECT_LT(std::abs(a33[i] - 2.0 * a33[i - 1] + a33[i - 2]), kSmoothSecondDifference) << i;
    EXPECT_LT(std::abs(b33[i] - 2.0 * b33[i - 1] + b33[i - 2]), kSmoothSecondDifference) << i;
  }
}

TEST(IrregularFrequency, InterpolationAcrossTheBandStaysCloseToTheLidSolution) {
  SectionTableInput input;
  input.contours = {rectangle_contour(kBeam, kDraft)};
  input.kinds = {SectionKind::surface_piercing};
  input.omegas = default_frequency_grid(omega_of(0.2), omega_of(3.0));
  input.density = kRho;
  input.gravity = kG;
  input.options.irregular = IrregularFrequencyMode::interpolate;
  const SectionTable table = build_section_table(input);
  std::size_t skipped = 0;
  for (std::size_t f = 0; f < input.omegas.size(); ++f) skipped += table.interpolated(0, f) ? 1 : 0;
  EXPECT_GE(skipped, 2u);

  // The criterion, relative to the lid value; measured at most 2.5 % (b33, which is small here).
  constexpr double kInterpolationTolerance = 0.03;
  CloseFitOptions lid;
  lid.lid.omega_max = input.omegas.back();
  const auto compare = [&](double from, double to, bool heave) {
    for (double kb = from; kb <= to; kb += 0.05) {
      const SectionCoefficients expected =
          solve_section(input.contours[0], SectionKind::surface_piercing, omega_of(kb), kRho, kG, lid)
              .coefficients;
      const SectionCoefficients got = table.coefficients(0, omega_of(kb));
      if (heave) {
        EXPECT_NEAR(got.a33, expected.a33, kInterpolationTolerance * expected.a33) << "Kb " << kb;
        EXPECT_NEAR(got.b33, expected.b33, kInterpolationTolerance * expected.b33) << "Kb " << kb;
      } else {
        EXPECT_NEAR(got.a22, expected.a22, kInterpolationTolerance * expected.a22) << "Kb " << kb;
        EXPECT_NEAR(got.b22, expected.b22, kInterpolationTolerance * expected.b22) << "Kb " << kb;
        EXPECT_NEAR(got.a44, expected.a44, kInterpolationTolerance * expected.a44) << "Kb " << kb;
        EXPECT_NEAR(got.b44, expected.b44, kInterpolationTolerance * expected.b44) << "Kb " << kb;
      }
    }
  };
  compare(1.50, 1.95, true);
  compare(2.90, 3.40, false);
}

}  // namespace
}  // namespace seasweep::engine
