// Wigley I hydrostatics against Journee (1992) and against the exact integrals of the hull formula.
// Data: tests/data/wigley/ (README there).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/hull/hydrostatics.hpp"
#include "io/config/hull_toml.hpp"
#include "tests/support/sample_hulls.hpp"

namespace seasweep::engine {
namespace {

// Issue #2 acceptance bands: volume within 0.1 % of the exact value, KB and BM within 0.5 % of
// the published values (which are themselves given to 3-4 digits).
constexpr double kVolumeTolerance = 0.001;
constexpr double kPublishedTolerance = 0.005;
// Midpoint strips and straight chords between offsets are both second-order rules, so the volume
// error should fall by 4 per halving of the spacing; 1.8 allows for the pre-asymptotic range.
constexpr double kExpectedOrder = 2.0;
constexpr double kMinimumOrder = 1.8;

constexpr double kExactVolume = 0.094623;  // issue #2 (Journee's 0.0946, to more digits from the formula)

TEST(WigleyIHydrostatics, The81By33ModelMatchesTheExactVolumeAndPublishedValues) {
  const ShipModel m = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/wigley-1.toml");
  const Hydrostatics h = compute_hydrostatics(m.hull, m.mass);
  ASSERT_EQ(m.hull.stations().size(), 81u);
  ASSERT_EQ(m.hull.stations()[1].offsets.size(), 33u);
  EXPECT_NEAR(h.volume, kExactVolume, kVolumeTolerance * kExactVolume);
  EXPECT_NEAR(h.kb, 0.1069, kPublishedTolerance * 0.1069);
  EXPECT_NEAR(h.bm_t, 0.0349, kPublishedTolerance * 0.0349);
  EXPECT_NEAR(h.bm_l, 3.098, kPublishedTolerance * 3.098);
  RecordProperty("volume_relative_error", std::to_string(h.volume / kExactVolume - 1.0));
  std::printf(
      "Wigley I 81x33: V %.6f (%+.4f %%), KB %.5f (%+.3f %%), BM_T %.5f (%+.3f %%), BM_L %.4f (%+.3f %%)\n",
      h.volume, 100 * (h.volume / kExactVolume - 1), h.kb, 100 * (h.kb / 0.1069 - 1), h.bm_t,
      100 * (h.bm_t / 0.0349 - 1), h.bm_l, 100 * (h.bm_l / 3.098 - 1));
}

TEST(WigleyIHydrostatics, FormulaVolumeAgreesWithThePublishedExactValue) {
  EXPECT_NEAR(test::wigley_exact_volume({}), kExactVolume, 5e-7);
}

TEST(WigleyIHydrostatics, VolumeErrorFallsAtSecondOrderAsStationsAndOffsetsIncrease) {
  const test::WigleyParticulars w;
  const double exact = test::wigley_exact_volume(w);
  std::vector<double> errors;
  for (int k = 0; k < 4; ++k) {
    const int stations = 20 * (1 << k) + 1, offsets = 8 * (1 << k) + 1;
    const Hull hull = test::wigley_hull(w, stations, offsets);
    errors.push_back(std::abs(compute_buoyancy(hull).volume - exact) / exact);
  }
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
    const double order = std::log2(errors[k] / errors[k + 1]);
    EXPECT_GT(order, kMinimumOrder) << "refinement " << k << ": errors " << errors[k] << " -> "
                                    << errors[k + 1] << " (expected order " << kExpectedOrder << ")";
  }
}

TEST(WigleyIHydrostatics, KbAndBmConvergeTowardsTheirFineModelValues) {
  const test::WigleyParticulars w;
  const WholeShipMass mass{1.0, 0.1, 0.75, 0.75, 0.0, -0.08, std::nullopt};
  const Hydrostatics fine = compute_hydrostatics(test::wigley_hull(w, 641, 257), mass);
  double previous_error = 1.0;
  for (int k = 0; k < 3; ++k) {
    const Hydrostatics h =
        compute_hydrostatics(test::wigley_hull(w, 20 * (1 << k) + 1, 8 * (1 << k) + 1), mass);
    const double error = std::max(
        {std::abs(h.kb / fine.kb - 1), std::abs(h.bm_t / fine.bm_t - 1), std::abs(h.bm_l / fine.bm_l - 1)});
    EXPECT_LT(error, previous_error / 3.0) << "refinement " << k;  // second order: about 4x per halving
    previous_error = error;
  }
}

}  // namespace
}  // namespace seasweep::engine
