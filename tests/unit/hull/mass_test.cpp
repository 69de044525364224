#include "engine/hull/mass.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

constexpr double kRoundOff = 1e-12;

TEST(WholeShipMass, InertiasAboutTheOriginAddTheParallelAxisTerm) {
  WholeShipMass w;
  w.mass = 1000.0;
  w.roll_radius = 3.0;
  w.pitch_radius = 10.0;
  w.yaw_radius = 11.0;
  w.zg = -2.0;
  w.product_xz = 50.0;
  const MassProperties p = mass_properties(w, 42.0);
  EXPECT_NEAR(p.i44, 1000.0 * (9.0 + 4.0), kRoundOff * p.i44);  // docs/conventions.md: I44 = M (kxx^2 + zG^2)
  EXPECT_NEAR(p.i55, 1000.0 * (100.0 + 4.0), kRoundOff * p.i55);
  EXPECT_NEAR(p.i66, 1000.0 * 121.0, kRoundOff * p.i66);
  EXPECT_EQ(p.i46, 50.0);
  EXPECT_EQ(p.lcg_from_fp, 42.0);  // Set 9 has no LCG: it is put at the LCB
}

TEST(WholeShipMass, RadiiAboutTheOriginGiveTheInertiasWithoutTheParallelAxisTerm) {
  WholeShipMass w;
  w.mass = 1000.0;
  w.roll_radius = 3.0;
  w.pitch_radius = 10.0;
  w.yaw_radius = 11.0;
  w.zg = -2.0;
  const MassProperties p = mass_properties(w, 42.0, RadiiOfGyrationAxis::origin);
  EXPECT_NEAR(p.i44, 1000.0 * 9.0, kRoundOff * p.i44);
  EXPECT_NEAR(p.i55, 1000.0 * 100.0, kRoundOff * p.i55);
  EXPECT_NEAR(p.i66, 1000.0 * 121.0, kRoundOff * p.i66);
  EXPECT_NEAR(p.roll_radius, std::sqrt(9.0 - 4.0), kRoundOff);  // the radius about the CG
  EXPECT_NEAR(p.pitch_radius, std::sqrt(100.0 - 4.0), kRoundOff);
}

TEST(WholeShipMass, RefusesRadiiAboutTheOriginSmallerThanTheCgHeight) {
  WholeShipMass w;
  w.mass = 1000.0;
  w.roll_radius = 1.5;
  w.pitch_radius = 10.0;
  w.zg = -2.0;
  EXPECT_THROW(mass_properties(w, 0.0, RadiiOfGyrationAxis::origin), ModelError);
  EXPECT_NO_THROW(mass_properties(w, 0.0, RadiiOfGyrationAxis::centre_of_gravity));
}

TEST(SectionalMass, ReproducesTheWholeShipPropertiesOfAUniformDistribution) {
  // Uniform mass of a slender bar from 0 to L: kyy^2 = L^2/12 plus each section's z-spread.
  const int n = 1000;
  const double length = 100.0, total = 5.0e6, r_roll = 4.0, r_yaw = 3.0, z = -1.5;
  std::vector<SectionMass> s;
  for (int i = 0; i < n; ++i) s.push_back({total / n, length * (i + 0.5) / n, r_yaw, z, r_roll});
  const MassProperties p = mass_properties(s, 0.0);
  EXPECT_NEAR(p.mass, total, kRoundOff * total);
  EXPECT_NEAR(p.lcg_from_fp, 50.0, 1e-9);
  EXPECT_NEAR(p.zg, z, kRoundOff);
  EXPECT_NEAR(p.roll_radius, r_roll, 1e-9);
  // Midpoint sum of x^2 over n cells: L^2/12 (1 - 1/n^2).
  const double bar = length * length / 12.0 * (1.0 - 1.0 / (n * n));
  EXPECT_NEAR(p.pitch_radius * p.pitch_radius, bar + r_roll * r_roll - r_yaw * r_yaw, 1e-9);
  EXPECT_NEAR(p.yaw_radius * p.yaw_radius, bar + r_yaw * r_yaw, 1e-9);
  EXPECT_NEAR(p.i44, total * (r_roll * r_roll + z * z), 1e-9 * p.i44);
  EXPECT_NEAR(p.i46, 0.0, 1e-9 * total * length);
}

TEST(SectionalMass, ProductOfInertiaFollowsTheSectionHeights) {
  const std::vector<SectionMass> s{{1.0, 0.0, 0.0, 1.0, 0.0}, {1.0, 2.0, 0.0, -1.0, 0.0}};
  const MassProperties p = mass_properties(s, 0.0);
  EXPECT_NEAR(p.i46, (-1.0) * 1.0 + 1.0 * (-1.0), kRoundOff);  // x measured from the LCG at 1.0
}

TEST(SectionalMass, RejectsAYawRadiusAboveTheRollRadius) {
  const std::vector<SectionMass> s{{1.0, 0.0, 2.0, 0.0, 1.0}};
  EXPECT_THROW(mass_properties(s, 0.0), ModelError);
}

TEST(SectionalMass, RejectsZeroTotalMass) {
  const std::vector<SectionMass> s{{0.0, 0.0, 0.0, 0.0, 0.0}};
  EXPECT_THROW(mass_properties(s, 0.0), ModelError);
}

}  // namespace
}  // namespace seasweep::engine
