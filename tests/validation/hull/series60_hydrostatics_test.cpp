// Series 60 CB 0.70 parent (Todd 1963) from the non-dimensional offsets: block coefficient.
// Data: tests/data/series60/ (README there).
#include <gtest/gtest.h>

#include "engine/hull/hydrostatics.hpp"
#include "io/config/hull_toml.hpp"

namespace seasweep::engine {
namespace {

// Issue #2 acceptance band; the table has only six waterlines below the design draft, so the
// bilge is two chords and a few tenths of a percent of the area are lost there.
constexpr double kBlockCoefficientTolerance = 0.005;

TEST(Series60Cb070, BlockCoefficientIsWithinHalfAPercentOfTheParent) {
  const ShipModel m = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/series60-cb070.toml");
  const Hydrostatics h = compute_hydrostatics(m.hull, m.mass);
  const double cb = h.volume / (m.hull.lpp() * m.hull.beam() * h.draft);
  std::printf("Series 60 CB 0.70: CB %.5f (%+.3f %%), LCB %+.3f %% Lpp fwd of midship\n", cb,
              100 * (cb / 0.70 - 1), 100 * (m.hull.lpp() / 2 - (h.lcb + h.origin_from_fp)) / m.hull.lpp());
  EXPECT_NEAR(cb, 0.70, kBlockCoefficientTolerance * 0.70);
}

}  // namespace
}  // namespace seasweep::engine
