// Interpolation of the SectionTable against direct solves at off-grid frequencies, and its
// extrapolation below the grid against direct solves there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>

#include "engine/section/frequency_grid.hpp"
#include "engine/section/section_table.hpp"
#include "engine/section/standard_shapes.hpp"

namespace seasweep::engine {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.81;
constexpr double kLpp = 3.0;  // the Wigley I model the midship section belongs to

// A Wigley-I-like midship section (B = 0.3 m, T = 0.1875 m), 17 offsets.
HalfContour wigley_midship() {
  HalfContour c;
  for (int k = 0; k <= 16; ++k) {
    const double zeta = k / 16.0;
    c.push_back({0.15 * (1 - zeta * zeta) + 0.15 * zeta * zeta * (1 - std::pow(zeta, 8)), -0.1875 * zeta});
  }
  c.back().y = 0.0;
  return c;
}

TEST(SectionTableInterpolation, MatchesDirectSolvesBetweenGridFrequencies) {
  SectionTableInput input;
  input.contours = {semicircle_contour(1.0, 16), wigley_midship()};
  input.kinds = {SectionKind::surface_piercing, SectionKind::surface_piercing};
  input.density = kRho;
  input.gravity = kG;
  // The hull grid of a 3 m model (omega' 0.2..20, 0.36..36 rad/s) covers Kb 0.002..20 of the Wigley
  // section; the semicircle gets Kb 0.013..134 (only Kb <= 4 is compared below).
  input.omegas = hull_frequency_grid(kLpp, kG);
  const SectionTable table = build_section_table(input);
  CloseFitOptions direct;
  direct.lid.omega_max = input.omegas.back();

  // Cubic Hermite in ln omega with three-point slopes (50 points, ratio 1.1): measured 0.085 % of each
  // coefficient's largest value (Wigley) and 0.0064 % for the offset potentials (deterministic).
  constexpr double kInterpolationTolerance = 0.001;
  for (std::size_t s = 0; s < 2; ++s) {
    const double half_beam = input.contours[s].front().y;
    SectionCoefficients scale;
    for (std::size_t f = 0; f < input.omegas.size(); ++f) {
      const SectionCoefficients& c = table.cell(s, f).solution.coefficients;
      scale.a33 = std::max(scale.a33, std::abs(c.a33)), scale.b33 = std::max(scale.b33, std::abs(c.b33));
      scale.a22 = std::max(scale.a22, std::abs(c.a22)), scale.b22 = std::max(scale.b22, std::abs(c.b22));
      scale.a44 = std::max(scale.a44, std::abs(c.a44)), scale.b44 = std::max(scale.b44, std::abs(c.b44));
    }
    double worst = 0.0, worst_potential = 0.0;
    for (std::size_t f = 0; f + 1 < input.omegas.size(); ++f) {
      const double omega = std::sqrt(input.omegas[f] * input.omegas[f + 1]);
      if (omega * omega * half_beam / kG > 4.0) break;
      const SectionSolution exact =
          solve_section(input.contours[s], SectionKind::surface_piercing, omega, kRho, kG, direct);
      const SectionState got = table.at(s, omega);
      const SectionCoefficients& e = exact.coefficients;
      const SectionCoefficients& c = got.coefficients;
      for (auto [v, ref, sc] : {std::tuple{c.a33, e.a33, scale.a33}, std::tuple{c.b33, e.b33, scale.b33},
                                std::tuple{c.a22, e.a22, scale.a22}, std::tuple{c.b22, e.b22, scale.b22},
                                std::tuple{c.a44, e.a44, scale.a44}, std::tuple{c.b44, e.b44, scale.b44}}) {
        EXPECT_NEAR(v, ref, kInterpolationTolerance * sc) << "section " << s << " omega " << omega;
        worst = std::max(worst, std::abs(v - ref) / sc);
      }
      // Potentials at the offset points: compare on the scale of the largest value of the mode.
      const double heave_scale = exact.psi_heave.cwiseAbs().maxCoeff();
      for (std::size_t k = 0; k < input.contours[s].size(); ++k) {
        const ModePotentials p = exact.potential_at(input.contours[s][k]);
        EXPECT_LT(std::abs(got.offset_potentials[k].heave - p.heave), kInterpolationTolerance * heave_scale);
        worst_potential =
            std::max(worst_potential, std::abs(got.offset_potentials[k].heave - p.heave) / heave_scale);
      }
    }
    std::printf("section %zu: worst coefficient error %.2e, worst heave potential error %.2e (of scale)\n", s,
                worst, worst_potential);
  }
}

// Below the grid the table uses the omega -> 0 forms of docs/theory/frank-close-fit.md §9. Direct solves at
// omega' = 0.1, 0.03, 0.01 and 0.003 (below the hull grid's 0.2) check them for the Wigley midship
// section and a submerged circle (whose heave has no logarithm).
TEST(SectionTableExtrapolation, MatchesDirectSolvesBelowTheGrid) {
  SectionTableInput input;
  HalfContour circle;  // radius 0.1 m, centre 0.3 m deep, from top to bottom on the centreplane
  for (int k = 0; k <= 16; ++k) {
    const double t = std::numbers::pi * k / 16.0;
    circle.push_back({0.1 * std::sin(t), -0.3 + 0.1 * std::cos(t)});
  }
  circle.front().y = circle.back().y = 0.0;
  input.contours = {wigley_midship(), circle};
  input.kinds = {SectionKind::surface_piercing, SectionKind::submerged};
  input.density = kRho;
  input.gravity = kG;
  input.omegas = hull_frequency_grid(kLpp, kG);
  const SectionTable table = build_section_table(input);
  CloseFitOptions direct;
  direct.lid.omega_max = input.omegas.back();
  // a22, a44 (finite limits) within 0.5 %; damping and wave amplitudes, which follow pure powers,
  // within 2 % of their own value (measured local exponents 1.00 and 5.00 +- 0.01).
  constexpr double kAddedMassTolerance = 0.005;
  constexpr double kDampingTolerance = 0.02;
  // Surface-piercing a33 and Re psi3 ~ ln(1/omega): the table continues with the local slope at the
  // grid's bottom (-2.09 rho B^2/pi for this section), the solves' slope drifts towards the leading-order
  // -2 rho B^2/pi (-2.03 at Kb = 1e-4). So the error is bounded by the slope difference times
  // ln(omega0/omega); 10 % on that bound, plus kAddedMassTolerance for the O(K) terms.
  constexpr double kSlopeBoundMargin = 1.1;
  const double u0 = std::log(input.omegas[0]), u1 = std::log(input.omegas[1]);
  for (std::size_t s = 0; s < 2; ++s) {
    // The two lowest grid cells, as the table gives them (its cells keep no potentials).
    const SectionState c0 = table.at(s, input.omegas[0]);
    const SectionState c1 = table.at(s, input.omegas[1]);
    const double beam = 2.0 * input.contours[s].front().y;
    const bool piercing = input.kinds[s] == SectionKind::surface_piercing;
    const double a33_slope_gap = piercing ? std::abs((c1.coefficients.a33 - c0.coefficients.a33) / (u1 - u0) +
                                                     2.0 * kRho * beam * beam / std::numbers::pi)
                                          : 0.0;
    for (double nondimensional : {0.1, 0.03, 0.01, 0.003}) {
      const double omega = nondimensional * std::sqrt(kG / kLpp);
      const double below = u0 - std::log(omega);
      const SectionSolution exact = solve_section(input.contours[s], input.kinds[s], omega, kRho, kG, direct);
      const SectionState got = table.at(s, omega);
      const SectionCoefficients& e = exact.coefficients;
      const SectionCoefficients& c = got.coefficients;
      const std::string where = "section " + std::to_string(s) + " omega' " + std::to_string(nondimensional);
      EXPECT_NEAR(c.a33, e.a33,
                  kSlopeBoundMargin * a33_slope_gap * below + kAddedMassTolerance * std::abs(e.a33))
          << where;
      for (auto [v, ref] : {std::pair{c.a22, e.a22}, std::pair{c.a44, e.a44}})
        EXPECT_NEAR(v, ref, kAddedMassTolerance * std::abs(ref)) << where;
      for (auto [v, ref] : {std::pair{c.b33, e.b33}, std::pair{c.b22, e.b22}, std::pair{c.b44, e.b44},
                            std::pair{std::abs(got.wave_heave), std::abs(exact.wave_heave)},
                            std::pair{std::abs(got.wave_sway), std::abs(exact.wave_sway)}})
        EXPECT_NEAR(v, ref, kDampingTolerance * std::abs(ref)) << where;
      const double heave_scale = exact.psi_heave.cwiseAbs().maxCoeff();
      for (Eigen::Index k = 0; k < exact.psi_heave.size(); ++k) {
        const double gap = piercing ? std::abs((c1.psi_heave[k].real() - c0.psi_heave[k].real()) / (u1 - u0) +
                                               2.0 * beam / std::numbers::pi)
                                    : 0.0;
        EXPECT_LT(std::abs(got.psi_heave[k] - exact.psi_heave[k]),
                  kSlopeBoundMargin * gap * below + kAddedMassTolerance * heave_scale)
            << where << " panel " << k;
      }
    }
  }
}

}  // namespace
}  // namespace seasweep::engine
