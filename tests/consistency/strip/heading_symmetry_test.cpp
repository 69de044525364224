// Headings mu and 360 - mu mirror the wave about the centreplane: the vertical motions are the
// same and sway, roll and yaw change sign (docs/theory/strip-theory.md §1).
#include <gtest/gtest.h>

#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

// Mirrored problems use the same numbers in a different order of summation: round-off only,
// relative to the largest response.
constexpr double kMirror = 1e-9;

TEST(HeadingSymmetry, MirroredHeadingsGiveEqualVerticalAndOppositeLateralMotions) {
  const std::vector<double> ratios{0.6, 1.0, 1.5, 3.0};
  const test::SolvedHull h = test::wigley_case({}, 15, 9, {135.0, 225.0, 30.0, 330.0}, {0.25}, ratios, 16);
  for (double mu : {135.0, 30.0}) {
    const ConditionResult a = solve_condition(h.prepared, {mu, 0.25, 50.0}, ratios);
    const ConditionResult b = solve_condition(h.prepared, {360.0 - mu, 0.25, 50.0}, ratios);
    ASSERT_EQ(a.status, ConditionStatus::ok) << a.message;
    double largest = 0.0;
    for (const auto& x : a.motion) largest = std::max(largest, std::abs(x));
    for (std::size_t w = 0; w < ratios.size(); ++w) {
      for (int j = 0; j < kDegreesOfFreedom; ++j) {
        const double sign = (j == 1 || j == 3 || j == 5) ? -1.0 : 1.0;
        EXPECT_LT(std::abs(b.motion[w * 6 + j] - sign * a.motion[w * 6 + j]), kMirror * largest)
            << "mu " << mu << " lambda/L " << ratios[w] << " mode " << j + 1;
      }
    }
  }
}

}  // namespace
}  // namespace seasweep::engine
