#include "engine/section/irregular_frequency.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace seasweep::engine {
namespace {

TEST(RectangleIrregularWavenumber, GivesTheValuesOfTheTheoryNoteForBeamToDraftTwo) {
  // docs/theory/frank-close-fit.md §6: Kb = 1.7127, 3.1533, 4.7131 for B/T = 2 (b = B/2 = 1).
  EXPECT_NEAR(rectangle_irregular_wavenumber(2.0, 1.0, 1), 1.7127, 1e-4);
  EXPECT_NEAR(rectangle_irregular_wavenumber(2.0, 1.0, 2), 3.1533, 1e-4);
  EXPECT_NEAR(rectangle_irregular_wavenumber(2.0, 1.0, 3), 4.7131, 1e-4);
}

TEST(AutomaticLidDepth, InvertsTheRectangleFormulaForTheThinLayerWithCapytainesSafetyFactor) {
  const double beam = 2.0, g = 9.81, omega_max = 5.0;
  const double depth = automatic_lid_depth(beam, omega_max, g);
  // The layer of depth d/0.9 has its first irregular frequency exactly at omega_max.
  EXPECT_NEAR(g * rectangle_irregular_wavenumber(beam, depth / 0.9, 1), omega_max * omega_max, 1e-9);
  EXPECT_EQ(automatic_lid_depth(beam, 0.9 * std::sqrt(std::numbers::pi * g / beam), g),
            std::numeric_limits<double>::infinity());
}

TEST(IrregularBands, CentresOnTheConditioningPeakNearTheEstimate) {
  const double beam = 2.0, draft = 1.0;
  std::vector<double> k, sym, anti;
  for (int i = 0; i < 60; ++i) {
    k.push_back(0.1 + 0.06 * i);
    sym.push_back(std::abs(k.back() - 1.84) < 0.031 ? 500.0 : 10.0);  // a peak at K = 1.84
    anti.push_back(10.0);
  }
  const std::vector<IrregularBand> bands = irregular_bands(beam, draft, k.back(), k, sym, anti);
  ASSERT_GE(bands.size(), 2u);
  EXPECT_TRUE(bands[0].symmetric);
  EXPECT_LT(bands[0].k_low, 1.84);
  EXPECT_GT(bands[0].k_high, 1.84);
  EXPECT_NEAR(0.5 * (bands[0].k_low / 0.95 + bands[0].k_high / 1.10), 1.84, 1e-12);
  EXPECT_FALSE(bands[1].symmetric);  // no peak: centred on the estimate 3.1533
  EXPECT_NEAR(bands[1].k_low / 0.95, rectangle_irregular_wavenumber(beam, draft, 2), 1e-12);
}

}  // namespace
}  // namespace seasweep::engine
