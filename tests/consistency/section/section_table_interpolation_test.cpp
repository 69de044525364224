// PCHIP interpolation of the SectionTable against direct solves at off-grid frequencies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "engine/section/frequency_grid.hpp"
#include "engine/section/section_table.hpp"
#include "engine/section/standard_shapes.hpp"

namespace seasweep::engine {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.81;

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
  // The default grid for encounter frequencies 2..12 rad/s of a 3 m model covers KR 0.04..1.8 of the
  // Wigley section; the semicircle gets KR 0.3..18 (only KR <= 4 is compared below).
  input.omegas = default_frequency_grid(2.0, 12.0);
  const SectionTable table = build_section_table(input);
  CloseFitOptions direct;
  direct.lid.omega_max = input.omegas.back();

  // PCHIP is third-order in the grid step (40 points, ratio 1.07): measured 0.1 % of each coefficient's
  // largest value (semicircle, steep low-frequency end) and 0.09 % for the offset potentials.
  constexpr double kInterpolationTolerance = 0.002;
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
    for (std::size_t f = 0; f + 1 < input.omegas.size(); f += 3) {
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

}  // namespace
}  // namespace seasweep::engine
