// io's one rule for matching a value to a condition axis (io/axis_match.hpp).
#include "io/axis_match.hpp"

#include <gtest/gtest.h>

namespace seasweep::io {
namespace {

TEST(AxisMatch, AValueWithinTheRelativeToleranceMatchesAndOneJustOutsideDoesNot) {
  EXPECT_TRUE(same_axis_value(180.0 * (1.0 + 0.5 * kAxisTolerance), 180.0));
  EXPECT_FALSE(same_axis_value(180.0 * (1.0 + 2.0 * kAxisTolerance), 180.0));
}

TEST(AxisMatch, BelowOneTheToleranceIsAbsoluteSoFroudeZeroMatchesItsRoundOff) {
  EXPECT_TRUE(same_axis_value(0.5 * kAxisTolerance, 0.0));
  EXPECT_FALSE(same_axis_value(2.0 * kAxisTolerance, 0.0));
}

TEST(AxisMatch, AFroudeNumberConvertedFromKnotsFindsTheDecimalOneOnTheAxis) {
  // 0.1 + 0.2 is 0.30000000000000004: the same written value reached by arithmetic.
  const std::vector<double> axis = {0.0, 0.15, 0.3};
  ASSERT_NE(0.1 + 0.2, 0.3);
  EXPECT_EQ(axis_position(axis, 0.1 + 0.2), std::optional<std::size_t>(2));
  EXPECT_EQ(axis_position(axis, 0.25), std::nullopt);
}

}  // namespace
}  // namespace seasweep::io
