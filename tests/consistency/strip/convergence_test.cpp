// Heave and pitch of Wigley I converge as the stations and the panels are refined.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

// Midpoint strips integrate smooth sectional data to second order in the station spacing (the
// change falls 4x per halving; at least 3x required), and constant-strength panels converge at
// first order in the panel size (docs/theory/frank-close-fit.md §7: 2x per halving; at least 1.5x required,
// for the pre-asymptotic range of coarse panels).
constexpr double kStationRatio = 3.0;
constexpr double kPanelRatio = 1.5;

struct HeavePitch {
  double heave, pitch;
};

HeavePitch solve(int stations, int offsets, int panels_per_segment) {
  CloseFitOptions options;
  options.panels_per_segment = panels_per_segment;
  const std::vector<double> ratios{1.25};
  const test::SolvedHull h = test::wigley_case({}, stations, offsets, {180.0}, {0.2}, ratios, 8, options);
  const ConditionResult r = solve_condition(h.prepared, {180.0, 0.2, 50.0}, ratios);
  return {std::abs(r.motion[2]), std::abs(r.motion[4])};
}

TEST(WigleyIConvergence, HeaveAndPitchConvergeAsStationsAreRefined) {
  const HeavePitch a = solve(11, 17, 0), b = solve(21, 17, 0), c = solve(41, 17, 0);
  const double heave_ratio = std::abs(b.heave - a.heave) / std::abs(c.heave - b.heave);
  const double pitch_ratio = std::abs(b.pitch - a.pitch) / std::abs(c.pitch - b.pitch);
  std::printf("stations 11/21/41: heave %.4f %.4f %.4f (ratio %.2f), pitch %.4f %.4f %.4f (ratio %.2f)\n",
              a.heave, b.heave, c.heave, heave_ratio, a.pitch, b.pitch, c.pitch, pitch_ratio);
  EXPECT_GT(heave_ratio, kStationRatio);
  EXPECT_GT(pitch_ratio, kStationRatio);
}

TEST(WigleyIConvergence, HeaveAndPitchConvergeAsPanelsAreRefined) {
  const HeavePitch a = solve(21, 9, 1), b = solve(21, 9, 2), c = solve(21, 9, 4);
  const double heave_ratio = std::abs(b.heave - a.heave) / std::abs(c.heave - b.heave);
  const double pitch_ratio = std::abs(b.pitch - a.pitch) / std::abs(c.pitch - b.pitch);
  std::printf(
      "panels per segment 1/2/4: heave %.4f %.4f %.4f (ratio %.2f), pitch %.4f %.4f %.4f (ratio %.2f)\n",
      a.heave, b.heave, c.heave, heave_ratio, a.pitch, b.pitch, c.pitch, pitch_ratio);
  EXPECT_GT(heave_ratio, kPanelRatio);
  EXPECT_GT(pitch_ratio, kPanelRatio);
}

}  // namespace
}  // namespace seasweep::engine
