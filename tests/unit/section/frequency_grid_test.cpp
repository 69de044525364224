#include "engine/section/frequency_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(Card21FrequencyGrid, IsUniformInTheNondimensionalFrequency) {
  const double lpp = 100.0, g = 9.81;
  const std::vector<double> grid = frequency_grid_from_card21(21, 1.0, 5.0, lpp, g, 0.1, 1.0);
  ASSERT_EQ(grid.size(), 21u);
  EXPECT_NEAR(grid.front() * std::sqrt(lpp / g), 1.0, 1e-12);
  EXPECT_NEAR(grid.back() * std::sqrt(lpp / g), 5.0, 1e-12);
  EXPECT_NEAR(grid[1] - grid[0], grid[20] - grid[19], 1e-12);
  // SMP's NFR <= 40 is lifted, like its other size limits.
  EXPECT_EQ(frequency_grid_from_card21(60, 1.0, 5.0, lpp, g, 0.1, 1.0).size(), 60u);
}

TEST(Card21FrequencyGrid, SuppliesUndefinedFieldsFromTheDefaultRule) {
  const std::vector<double> grid = frequency_grid_from_card21(0, 0.0, 0.0, 100.0, 9.81, 0.3, 1.2);
  const std::vector<double> fallback = default_frequency_grid(0.3, 1.2);
  EXPECT_EQ(grid.size(), static_cast<std::size_t>(kDefaultFrequencyCount));
  EXPECT_NEAR(grid.front(), fallback.front(), 1e-12);
  EXPECT_NEAR(grid.back(), fallback.back(), 1e-12);
}

}  // namespace
}  // namespace seasweep::engine
