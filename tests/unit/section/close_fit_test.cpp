#include "engine/section/close_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "engine/errors.hpp"
#include "engine/section/standard_shapes.hpp"

namespace seasweep::engine {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.81;

int sum(const std::vector<int>& v) {
  int total = 0;
  for (int n : v) total += n;
  return total;
}

TEST(EffectivePanelsPerSegment, SharesTheDefaultPanelCountOverTheSegmentsWithAtLeastOneEach) {
  CloseFitOptions o;
  const SectionKind kind = SectionKind::surface_piercing;
  // 8 equal chords share kDefaultHullPanels equally; 32 and 64 equal chords get 1 or 2 each, alternating.
  EXPECT_EQ(effective_panels_per_segment(semicircle_contour(1.0, 8), kind, o),
            std::vector<int>(8, kDefaultHullPanels / 8));
  const std::vector<int> c32 = effective_panels_per_segment(semicircle_contour(1.0, 32), kind, o);
  EXPECT_EQ(sum(c32), kDefaultHullPanels);
  EXPECT_EQ(*std::min_element(c32.begin(), c32.end()), kDefaultHullPanels / 32);
  EXPECT_LE(*std::max_element(c32.begin(), c32.end()), kDefaultHullPanels / 32 + 1);
  const std::vector<int> c64 = effective_panels_per_segment(semicircle_contour(1.0, 64), kind, o);
  EXPECT_EQ(c64, std::vector<int>(64, 1));  // more segments than the target: one each
  o.hull_panel_target = 20;
  EXPECT_EQ(sum(effective_panels_per_segment(semicircle_contour(1.0, 8), kind, o)), 20);
  o.panels_per_segment = 3;
  EXPECT_EQ(effective_panels_per_segment(semicircle_contour(1.0, 64), kind, o), std::vector<int>(64, 3));
}

TEST(EffectivePanelsPerSegment, GivesTheRemainderToLongerSegmentsAndDroppedSegmentsNone) {
  // Rectangle B/T = 6: a side of 1 m and a bottom of 3 m. 8 panels divide evenly (4 + 4, as the rule
  // before issue #17); of 5, the one left over after 2 + 2 goes to the bottom. A repeated last point (a
  // zero-length segment) gets none.
  const HalfContour c = {{3.0, 0.0}, {3.0, -1.0}, {0.0, -1.0}};
  const SectionKind kind = SectionKind::surface_piercing;
  CloseFitOptions o;
  o.hull_panel_target = 8;
  EXPECT_EQ(effective_panels_per_segment(c, kind, o), (std::vector<int>{4, 4}));
  o.hull_panel_target = 5;
  EXPECT_EQ(effective_panels_per_segment(c, kind, o), (std::vector<int>{2, 3}));
  const HalfContour with_dropped = {{3.0, 0.0}, {3.0, -1.0}, {0.0, -1.0}, {0.0, -1.0}};
  EXPECT_EQ(effective_panels_per_segment(with_dropped, kind, o), (std::vector<int>{2, 3, 0}));
}

TEST(SolveSection, ReturnsPotentialsAndSourcesForEveryPanel) {
  // omega = 5 rad/s exceeds the first irregular frequency of a 2 m beam (pi g / B < omega^2): a lid.
  const SectionSolution s =
      solve_section(semicircle_contour(1.0, 16), SectionKind::surface_piercing, 5.0, kRho, kG);
  const Eigen::Index n = static_cast<Eigen::Index>(s.panels.size());
  EXPECT_EQ(s.psi_heave.size(), n);
  EXPECT_EQ(s.psi_sway.size(), n);
  EXPECT_EQ(s.psi_roll.size(), n);
  EXPECT_EQ(s.sigma_heave.size(), n + static_cast<Eigen::Index>(s.lid.size()));
  EXPECT_GT(s.lid.size(), 0u);
  EXPECT_GT(s.condition(), 1.0);
  EXPECT_TRUE(std::isfinite(s.condition()));
}

TEST(SolveSection, EvaluatesThePotentialAnywhereConsistentlyWithThePanelValues) {
  // potential_at sums the same panel integrals as the solver's potential matrix: equal to round-off.
  const SectionSolution s =
      solve_section(rectangle_contour(2.0, 1.0), SectionKind::surface_piercing, 2.5, kRho, kG);
  for (std::size_t i : {0u, 7u, 30u}) {
    const ModePotentials p = s.potential_at(s.panels[i].mid);
    const Eigen::Index ii = static_cast<Eigen::Index>(i);
    EXPECT_LT(std::abs(p.heave - s.psi_heave[ii]), 1e-12 * std::abs(s.psi_heave[ii]));
    EXPECT_LT(std::abs(p.sway - s.psi_sway[ii]), 1e-12 * std::abs(s.psi_sway[ii]));
    EXPECT_LT(std::abs(p.roll - s.psi_roll[ii]), 1e-12 * std::abs(s.psi_roll[ii]));
  }
  // Port side: psi(M p) = eps psi(p).
  const Point2 p{0.4, -1.3}, port{-0.4, -1.3};
  EXPECT_LT(std::abs(s.potential_at(port).heave - s.potential_at(p).heave), 1e-12);
  EXPECT_LT(std::abs(s.potential_at(port).sway + s.potential_at(p).sway), 1e-12);
}

TEST(SolveSection, StaysFiniteAsTheFrequencyTendsToZeroAndRejectsZero) {
  const HalfContour c = semicircle_contour(1.0, 16);
  const SectionSolution s = solve_section(c, SectionKind::surface_piercing, std::sqrt(1e-8 * kG), kRho, kG);
  const SectionCoefficients& k = s.coefficients;
  for (double v : {k.a22, k.a33, k.a44, k.a24, k.b22, k.b33, k.b44, k.b24}) EXPECT_TRUE(std::isfinite(v));
  EXPECT_THROW(solve_section(c, SectionKind::surface_piercing, 0.0, kRho, kG), ModelError);
  EXPECT_THROW(solve_section(c, SectionKind::surface_piercing, -1.0, kRho, kG), ModelError);
}

TEST(SolveSection, GivesTheHighFrequencyLimitWithoutDampingAtInfiniteFrequency) {
  const SectionSolution s = solve_section(semicircle_contour(1.0, 16), SectionKind::surface_piercing,
                                          std::numeric_limits<double>::infinity(), kRho, kG);
  EXPECT_EQ(s.coefficients.b33, 0.0);
  EXPECT_EQ(s.coefficients.b22, 0.0);
  EXPECT_EQ(std::abs(s.wave_heave), 0.0);
  EXPECT_TRUE(s.lid.empty());
  EXPECT_GT(s.coefficients.a33, 0.0);
}

TEST(SolveSection, UsesNoLidForSubmergedSectionsOrWithoutRemedy) {
  const SectionSolution sub =
      solve_section(submerged_circle_contour(1.0, 3.0, 16), SectionKind::submerged, 3.0, kRho, kG);
  EXPECT_TRUE(sub.lid.empty());
  CloseFitOptions none;
  none.irregular = IrregularFrequencyMode::none;
  EXPECT_TRUE(solve_section(semicircle_contour(1.0, 16), SectionKind::surface_piercing, 5.0, kRho, kG, none)
                  .lid.empty());
}

TEST(SolveSection, PlacesNoLidWhenNoIrregularFrequencyLiesBelowTheHighestFrequency) {
  // pi g / B >= omega_max^2: the first irregular frequency of any section of this beam lies above.
  CloseFitOptions o;
  o.lid.omega_max = 0.9 * std::sqrt(std::numbers::pi * kG / 2.0);
  EXPECT_TRUE(solve_section(semicircle_contour(1.0, 16), SectionKind::surface_piercing, 1.0, kRho, kG, o)
                  .lid.empty());
}

TEST(ShiftRollAxis, MovesTheRollAxisByTheParallelAxisRule) {
  SectionCoefficients c;
  c.a22 = 2.0, c.a24 = 0.5, c.a42 = 0.5, c.a44 = 0.3, c.b22 = 1.0, c.b24 = 0.2, c.b42 = 0.2, c.b44 = 0.1;
  const SectionCoefficients s = shift_roll_axis(c, -0.4);
  EXPECT_DOUBLE_EQ(s.a24, 0.5 - 0.8);
  EXPECT_DOUBLE_EQ(s.a44, 0.3 - 0.4 + 0.32);
  EXPECT_DOUBLE_EQ(s.b44, 0.1 - 0.16 + 0.16);
  EXPECT_DOUBLE_EQ(s.a22, 2.0);
}

TEST(ShiftRollAxis, AgreesWithSolvingForRollAboutTheShiftedAxis) {
  // Roll about (0, zr) has normal n4 + zr n2 and potential psi4 + zr psi2 (linearity): check the
  // helper against the solver's own potentials.
  const SectionSolution s =
      solve_section(rectangle_contour(2.0, 1.0), SectionKind::surface_piercing, 2.0, kRho, kG);
  const double zr = -0.35;
  std::complex<double> i44 = 0.0;
  for (std::size_t i = 0; i < s.panels.size(); ++i) {
    const Panel& p = s.panels[i];
    const double n4 = p.mid.y * p.normal.z - (p.mid.z - zr) * p.normal.y;
    const Eigen::Index ii = static_cast<Eigen::Index>(i);
    i44 += 2.0 * p.length * (s.psi_roll[ii] + zr * s.psi_sway[ii]) * n4;
  }
  const SectionCoefficients shifted = shift_roll_axis(s.coefficients, zr);
  EXPECT_NEAR(shifted.a44, -kRho * i44.real(), 1e-9 * std::abs(shifted.a44));
  EXPECT_NEAR(shifted.b44, kRho * 2.0 * i44.imag(), 1e-9 * std::abs(shifted.b44) + 1e-9);
}

}  // namespace
}  // namespace seasweep::engine
