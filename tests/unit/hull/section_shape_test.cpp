#include "engine/hull/section_shape.hpp"

#include <gtest/gtest.h>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

// Polygon integrals of straight-sided shapes are exact: only round-off remains.
constexpr double kRoundOff = 1e-14;

TEST(SectionProperties, RectangleHasExactAreaAndCentroid) {
  const HalfContour c{{2.0, 0.0}, {2.0, -1.5}, {2.0, -3.0}, {1.0, -3.0}, {0.0, -3.0}};
  const SectionProperties p = section_properties(c, SectionKind::surface_piercing);
  EXPECT_NEAR(p.area, 12.0, 12.0 * kRoundOff);
  EXPECT_NEAR(p.centroid_z, -1.5, 1.5 * kRoundOff);
  EXPECT_DOUBLE_EQ(p.half_beam, 2.0);
  EXPECT_DOUBLE_EQ(p.lowest_z, -3.0);
}

TEST(SectionProperties, TriangleCentroidLiesAtOneThirdOfTheDraft) {
  const HalfContour c{{1.0, 0.0}, {0.5, -1.0}, {0.0, -2.0}};
  const SectionProperties p = section_properties(c, SectionKind::surface_piercing);
  EXPECT_NEAR(p.area, 2.0, 2.0 * kRoundOff);
  EXPECT_NEAR(p.centroid_z, -2.0 / 3.0, kRoundOff);
}

TEST(SectionProperties, SubmergedSquareHasNoWaterlineBeam) {
  const HalfContour c{{0.0, -1.0}, {1.0, -1.0}, {1.0, -3.0}, {0.0, -3.0}};
  EXPECT_EQ(classify_contour(c), SectionKind::submerged);
  const SectionProperties p = section_properties(c, SectionKind::submerged);
  EXPECT_NEAR(p.area, 4.0, 4.0 * kRoundOff);
  EXPECT_NEAR(p.centroid_z, -2.0, 2.0 * kRoundOff);
  EXPECT_EQ(p.half_beam, 0.0);
}

TEST(ValidateContour, AcceptsAFlatBottom) {
  EXPECT_NO_THROW(validate_contour({{1.0, 0.0}, {1.0, -1.0}, {0.0, -1.0}}, SectionKind::surface_piercing));
}

void expect_rejected(const HalfContour& c, SectionKind kind, const std::string& words) {
  try {
    validate_contour(c, kind);
    FAIL() << "expected a ModelError containing '" << words << "'";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(ValidateContour, RejectsNegativeY) {
  expect_rejected({{1.0, 0.0}, {-0.1, -1.0}, {0.0, -2.0}}, SectionKind::surface_piercing, "y < 0");
}
TEST(ValidateContour, RejectsPointsAboveTheWaterline) {
  expect_rejected({{1.0, 0.0}, {1.0, 0.2}, {0.0, -2.0}}, SectionKind::surface_piercing, "z > 0");
}
TEST(ValidateContour, RejectsAContourThatDoesNotEndOnTheCentreplane) {
  expect_rejected({{1.0, 0.0}, {1.0, -1.0}, {0.5, -2.0}}, SectionKind::surface_piercing, "centreplane");
}
TEST(ValidateContour, RejectsYNotSingleValuedInZ) {
  expect_rejected({{1.0, 0.0}, {1.0, -1.0}, {1.2, -0.5}, {0.0, -2.0}}, SectionKind::surface_piercing,
                  "single-valued");
}
TEST(ValidateContour, RejectsRepeatedPoints) {
  expect_rejected({{1.0, 0.0}, {1.0, -1.0}, {1.0, -1.0}, {0.0, -2.0}}, SectionKind::surface_piercing,
                  "zero-length");
}
TEST(ValidateContour, RejectsASelfIntersectingSubmergedContour) {
  expect_rejected({{0.0, -1.0}, {1.0, -3.0}, {1.0, -1.0}, {0.0, -3.0}}, SectionKind::submerged,
                  "crosses itself");
}
TEST(ValidateContour, RejectsASubmergedContourRunningUpwards) {
  expect_rejected({{0.0, -3.0}, {1.0, -2.0}, {0.0, -1.0}}, SectionKind::submerged, "below the first point");
}

}  // namespace
}  // namespace seasweep::engine
