// Preconditions and layout of the sectional loads and the pressure points.
#include "engine/loads/sectional_loads.hpp"

#include <gtest/gtest.h>

#include "engine/errors.hpp"
#include "engine/loads/hull_pressure.hpp"
#include "tests/support/loads_fixture.hpp"

namespace seasweep::engine {
namespace {

ShipModel ship_with(MassModel mass) {
  const Hull hull = test::box_barge_hull(10.0, 2.0, 0.5, 6);
  return ShipModel{"box", hull, std::move(mass), {}, {}, {}, {}, {}};
}

TEST(RequireSectionalMass, RejectsWholeShipMassWithAMessageNamingTheCardSets) {
  const ShipModel ship = ship_with(WholeShipMass{1000.0, 0.5, 2.5, 2.5, 0.0, 0.0, std::nullopt});
  try {
    require_sectional_mass(ship);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.field(), "sectional mass");
    EXPECT_NE(std::string(e.what()).find("Data Card Sets 10-14"), std::string::npos) << e.what();
  }
}

TEST(RequireSectionalMass, ReturnsTheSectionalData) {
  const Hull hull = test::box_barge_hull(10.0, 2.0, 0.5, 6);
  const ShipModel ship = ship_with(test::displacement_masses(hull));
  EXPECT_EQ(require_sectional_mass(ship).size(), hull.strips().size());
}

TEST(PressurePoints, ListStarboardOffsetsThenPortMirrorsOffTheCentreplane) {
  const Hull hull = test::box_barge_hull(10.0, 2.0, 0.5, 6);
  const ShipModel ship = ship_with(test::displacement_masses(hull));
  const StripModel model = make_strip_model(ship);
  const std::vector<PressurePoint> p = pressure_points(model, hull, {2});
  // Box offsets (1, 0), (1, -0.5), (0, -0.5): three starboard points, two port mirrors.
  ASSERT_EQ(p.size(), 5u);
  EXPECT_FALSE(p[2].port);
  EXPECT_TRUE(p[3].port);
  EXPECT_DOUBLE_EQ(p[3].y, -1.0);
  EXPECT_DOUBLE_EQ(p[4].z, -0.5);
  // Station 2 (0-based) lies at 4 m from the FP; the origin is at the LCG, 5 m from the FP.
  EXPECT_NEAR(p[0].x, -1.0, 1e-12);
  for (const PressurePoint& q : p) EXPECT_EQ(q.strip, 1u);
}

TEST(PressurePoints, RejectUnknownAndRepeatedSections) {
  const Hull hull = test::box_barge_hull(10.0, 2.0, 0.5, 6);
  const StripModel model = make_strip_model(ship_with(test::displacement_masses(hull)));
  EXPECT_THROW(pressure_points(model, hull, {0}), ModelError);
  EXPECT_THROW(pressure_points(model, hull, {5}), ModelError);
  EXPECT_THROW(pressure_points(model, hull, {1, 1}), ModelError);
  EXPECT_NO_THROW(pressure_points(model, hull, {1, 2, 3, 4}));  // no limit of 8, any subset
}

TEST(SectionalLoads, GiveOneLoadVectorPerCutBetweenNeighbouringStrips) {
  const Hull hull = test::box_barge_hull(10.0, 2.0, 0.5, 6);
  const ShipModel ship = ship_with(test::displacement_masses(hull));
  const StripModel model = make_strip_model(ship);
  WavelengthState not_computed;  // below the minimum encounter frequency: NaN, not an exception
  const SectionTable table;
  const SectionalLoads loads =
      sectional_loads(model, hull, table, require_sectional_mass(ship), not_computed);
  ASSERT_EQ(loads.cuts.size(), 3u);  // NST - 3
  EXPECT_NEAR(loads.cut_x[0], 3.0 - 5.0, 1e-12);
  EXPECT_TRUE(std::isnan(loads.cuts[1](kVerticalBending).real()));
  EXPECT_THROW(sectional_loads(model, hull, table, {}, not_computed), ModelError);
}

}  // namespace
}  // namespace seasweep::engine
