#include "engine/section/panel_geometry.hpp"

#include <gtest/gtest.h>

#include "engine/errors.hpp"
#include "engine/section/standard_shapes.hpp"

namespace seasweep::engine {
namespace {

TEST(HullPanels, SplitsEverySegmentAndPointsNormalsIntoTheFluid) {
  const HalfContour c = semicircle_contour(2.0, 8);
  const std::vector<Panel> panels = hull_panels(c, SectionKind::surface_piercing, 3);
  ASSERT_EQ(panels.size(), 24u);
  for (const Panel& p : panels)
    EXPECT_GT(p.normal.y * p.mid.y + p.normal.z * p.mid.z, 0.0);  // outward from O
}

TEST(HullPanels, PointsNormalsOutOfASubmergedCircle) {
  const double depth = 3.0;
  const std::vector<Panel> panels =
      hull_panels(submerged_circle_contour(1.0, depth, 16), SectionKind::submerged, 1);
  for (const Panel& p : panels) EXPECT_GT(p.normal.y * p.mid.y + p.normal.z * (p.mid.z + depth), 0.0);
}

TEST(HullPanels, CosineSpacingShrinksPanelsTowardsTheOffsets) {
  const std::vector<Panel> panels =
      hull_panels(rectangle_contour(2.0, 1.0), SectionKind::surface_piercing, 8, PanelSpacing::cosine);
  ASSERT_EQ(panels.size(), 16u);
  EXPECT_LT(panels[0].length, panels[3].length);
  EXPECT_LT(panels[7].length, panels[4].length);
}

TEST(HullPanels, DropsSegmentsOnTheCentreplaneAndInTheFreeSurface) {
  const HalfContour c{{1.0, 0.0}, {0.5, 0.0}, {0.5, -1.0}, {0.0, -1.0}, {0.0, -1.5}};
  EXPECT_EQ(hull_panels(c, SectionKind::surface_piercing, 1).size(), 2u);
}

TEST(ContourParticulars, RejectsContoursThatBreakTheManualOrder) {
  EXPECT_THROW(contour_particulars({{1.0, 0.0}}, SectionKind::surface_piercing), ModelError);
  EXPECT_THROW(contour_particulars({{1.0, 0.1}, {0.0, -1.0}}, SectionKind::surface_piercing), ModelError);
  EXPECT_THROW(contour_particulars({{1.0, -0.2}, {0.0, -1.0}}, SectionKind::surface_piercing), ModelError);
  EXPECT_THROW(contour_particulars({{1.0, 0.0}, {0.5, -1.0}}, SectionKind::surface_piercing), ModelError);
  EXPECT_THROW(contour_particulars({{0.0, -1.0}, {1.0, -2.0}, {0.0, 0.0}}, SectionKind::submerged),
               ModelError);
  const ContourParticulars p =
      contour_particulars(rectangle_contour(3.0, 1.2), SectionKind::surface_piercing);
  EXPECT_DOUBLE_EQ(p.waterline_half_beam, 1.5);
  EXPECT_DOUBLE_EQ(p.draft, 1.2);
}

TEST(LidPanels, SpanTheInteriorWaterplaneAtTheLidDepth) {
  const std::vector<Panel> lid = lid_panels(triangle_contour(2.0, 1.0), 0.25, 5);
  ASSERT_EQ(lid.size(), 5u);
  EXPECT_DOUBLE_EQ(lid.front().start.y, 0.0);
  EXPECT_NEAR(lid.back().end.y, 0.75 * (1.0 - kLidGapFraction), 1e-14);
  for (const Panel& p : lid) {
    EXPECT_DOUBLE_EQ(p.mid.z, -0.25);
    EXPECT_DOUBLE_EQ(p.normal.z, -1.0);
  }
  EXPECT_THROW(lid_panels(triangle_contour(2.0, 1.0), 1.5, 5), ModelError);
}

}  // namespace
}  // namespace seasweep::engine
