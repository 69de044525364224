#include "engine/section/frequency_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

TEST(DefaultFrequencyGrid, CoversTheRequestedRangeWithMarginAndGeometricSpacing) {
  const std::vector<double> grid = default_frequency_grid(0.5, 4.0);
  ASSERT_EQ(grid.size(), static_cast<std::size_t>(kDefaultFrequencyCount));
  EXPECT_NEAR(grid.front(), 0.5 / kDefaultFrequencyMargin, 1e-12);
  EXPECT_NEAR(grid.back(), 4.0 * kDefaultFrequencyMargin, 1e-12);
  for (std::size_t i = 2; i < grid.size(); ++i) EXPECT_NEAR(grid[i] / grid[i - 1], grid[1] / grid[0], 1e-12);
}

TEST(DefaultFrequencyGrid, StopsAtAFloorWhenEncounterFrequenciesReachZero) {
  const std::vector<double> grid = default_frequency_grid(0.0, 5.0);
  EXPECT_NEAR(grid.front(), kLowestFrequencyFraction * 5.0 * kDefaultFrequencyMargin, 1e-12);
  EXPECT_THROW(default_frequency_grid(2.0, 1.0), ModelError);
}

TEST(HullFrequencyGrid, SpansTheFixedNondimensionalRangeGeometrically) {
  const double lpp = 121.92, g = 9.80665;
  const std::vector<double> grid = hull_frequency_grid(lpp, g);
  ASSERT_EQ(grid.size(), static_cast<std::size_t>(kDefaultFrequencyCount));
  EXPECT_NEAR(grid.front() * std::sqrt(lpp / g), kLowestNondimensionalFrequency, 1e-12);
  EXPECT_NEAR(grid.back() * std::sqrt(lpp / g), kHighestNondimensionalFrequency, 1e-12);
  for (std::size_t i = 2; i < grid.size(); ++i) EXPECT_NEAR(grid[i] / grid[i - 1], grid[1] / grid[0], 1e-12);
  EXPECT_THROW(hull_frequency_grid(lpp, g, 3), ModelError);
  EXPECT_THROW(hull_frequency_grid(0.0, g), ModelError);
}

TEST(HullFrequencyGrid, CoversHeadSeasAtLambdaOverLOfTwoTenthsAndFroudeNumberPointFourFive) {
  // omega_e' = omega' + Fn omega'^2 with omega'^2 = 2 pi L / lambda.
  const double w = std::sqrt(2.0 * std::numbers::pi / 0.2);
  EXPECT_LE(w + 0.45 * w * w, kHighestNondimensionalFrequency);
}

TEST(Card21FrequencyGrid, IsUniformInTheNondimensionalFrequency) {
  const double lpp = 100.0, g = 9.81;
  const std::vector<double> grid = frequency_grid_from_card21(21, 1.0, 5.0, lpp, g);
  ASSERT_EQ(grid.size(), 21u);
  EXPECT_NEAR(grid.front() * std::sqrt(lpp / g), 1.0, 1e-12);
  EXPECT_NEAR(grid.back() * std::sqrt(lpp / g), 5.0, 1e-12);
  EXPECT_NEAR(grid[1] - grid[0], grid[20] - grid[19], 1e-12);
  // SMP's NFR <= 40 is lifted, like its other size limits.
  EXPECT_EQ(frequency_grid_from_card21(60, 1.0, 5.0, lpp, g).size(), 60u);
  EXPECT_THROW(frequency_grid_from_card21(10, 5.0, 1.0, lpp, g), ModelError);
}

TEST(Card21FrequencyGrid, SuppliesUndefinedFieldsFromTheHullGridRule) {
  const double lpp = 100.0, g = 9.81;
  EXPECT_EQ(frequency_grid_from_card21(0, 0.0, 0.0, lpp, g), hull_frequency_grid(lpp, g));
  EXPECT_EQ(frequency_grid_from_card21(30, 0.0, 0.0, lpp, g), hull_frequency_grid(lpp, g, 30));
  const std::vector<double> upper = frequency_grid_from_card21(0, 1.0, 0.0, lpp, g);
  EXPECT_EQ(upper.size(), static_cast<std::size_t>(kDefaultFrequencyCount));
  EXPECT_NEAR(upper.back() * std::sqrt(lpp / g), kHighestNondimensionalFrequency, 1e-12);
  const std::vector<double> lower = frequency_grid_from_card21(12, 0.0, 4.0, lpp, g);
  EXPECT_NEAR(lower.front() * std::sqrt(lpp / g), kLowestNondimensionalFrequency, 1e-12);
}

}  // namespace
}  // namespace seasweep::engine
