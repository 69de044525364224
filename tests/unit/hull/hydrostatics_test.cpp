#include "engine/hull/hydrostatics.hpp"

#include <gtest/gtest.h>

#include "engine/errors.hpp"
#include "io/config/hull_toml.hpp"

namespace seasweep::engine {
namespace {

// Strip sums and polygon integrals are exact for a box; 1e-12 leaves room for summation round-off.
constexpr double kClosedForm = 1e-12;

void expect_relative(double actual, double expected, double scale, const char* what) {
  EXPECT_NEAR(actual, expected, kClosedForm * std::abs(scale)) << what;
}

TEST(BoxBargeHydrostatics, EveryQuantityEqualsItsClosedForm) {
  const ShipModel m = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml");
  const double l = 100.0, b = 20.0, t = 5.0, zg = -1.0, rho = 1025.0, g = 9.80665;
  const Hydrostatics h = compute_hydrostatics(m.hull, m.mass);
  const double v = l * b * t, awp = l * b, zb = -t / 2.0;
  const double bm_t = b * b / (12.0 * t), bm_l = l * l / (12.0 * t);
  expect_relative(h.volume, v, v, "volume");
  expect_relative(h.displacement_mass, rho * v, rho * v, "displacement");
  expect_relative(h.mass, rho * v, rho * v, "mass");
  expect_relative(h.origin_from_fp, l / 2.0, l, "origin at the LCG");
  expect_relative(h.lcb, 0.0, l, "LCB");
  expect_relative(h.kb, t / 2.0, t, "KB");
  expect_relative(h.zb, zb, t, "zB");
  expect_relative(h.draft, t, t, "draft");
  expect_relative(h.waterplane_area, awp, awp, "waterplane area");
  expect_relative(h.lcf, 0.0, l, "LCF");
  expect_relative(h.bm_t, bm_t, bm_t, "BM_T");
  expect_relative(h.bm_l, bm_l, bm_l, "BM_L");
  expect_relative(h.gm_t, zb + bm_t - zg, bm_t, "GM_T");
  expect_relative(h.gm_l, zb + bm_l - zg, bm_l, "GM_L");
  expect_relative(h.zg, zg, t, "zG");
  expect_relative(h.c33, rho * g * awp, rho * g * awp, "C33");
  expect_relative(h.c35, 0.0, rho * g * awp * l, "C35");
  const double c55 = rho * g * b * l * l * l / 12.0;
  expect_relative(h.c55, c55, c55, "C55 = rho g I_WP (STF70 eq. 17, the default)");
  expect_relative(h.c44, rho * g * v * (zb + bm_t - zg), rho * g * v * bm_t, "C44");
  EXPECT_TRUE(h.warnings.empty());
}

TEST(BoxBargeHydrostatics, ThePitchRestoringVolumeTermAddsRhoGVolumeTimesZbMinusZg) {
  const ShipModel m = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml");
  const double l = 100.0, b = 20.0, t = 5.0, zg = -1.0, rho = 1025.0, g = 9.80665;
  ModelOptions with;
  with.pitch_restoring_volume_term = true;
  const Hydrostatics h = compute_hydrostatics(m.hull, m.mass, with);
  const double v = l * b * t, zb = -t / 2.0;
  // rho g V GM_L: the term makes C55 the longitudinal counterpart of C44 (docs/theory/hull.md).
  const double c55 = rho * g * b * l * l * l / 12.0 + rho * g * v * (zb - zg);
  expect_relative(h.c55, c55, c55, "C55 with the V (zB - zG) term");
  expect_relative(h.c55, rho * g * v * h.gm_l, c55, "C55 = rho g V GM_L");
  const Hydrostatics without = compute_hydrostatics(m.hull, m.mass);
  expect_relative(h.c44, without.c44, h.c44, "C44 does not depend on the switch");
}

TEST(Hydrostatics, WarnsWhenMassAndLcgDisagreeWithTheBuoyancy) {
  ShipModel m = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml");
  auto& sections = std::get<std::vector<SectionMass>>(m.mass);
  sections[1].mass *= 10.0;  // a heavy bow: 45 % more mass, LCG well forward
  const Hydrostatics h = compute_hydrostatics(m.hull, m.mass);
  ASSERT_EQ(h.warnings.size(), 2u);
  EXPECT_NE(h.warnings[0].find("differs from the displacement"), std::string::npos);
  EXPECT_NE(h.warnings[1].find("LCG differs from LCB"), std::string::npos);
}

ShipModel box_barge() { return io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml"); }

Hull with_beam(const Hull& h, double beam) {
  return Hull(h.name(), h.lpp(), beam, h.stations(), h.water_density(), h.gravity());
}

bool any_says(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& l : lines) {
    if (l.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(Hydrostatics, WarnsWhenTheBeamDiffersFromTheOffsetsAndRefusesAContradiction) {
  const ShipModel m = box_barge();  // offsets 20 m wide
  EXPECT_FALSE(any_says(
      compute_hydrostatics(with_beam(m.hull, 20.0 * (1.0 + 0.5 * kBeamMismatchWarning)), m.mass).warnings,
      "BEAM"));
  const Hydrostatics h = compute_hydrostatics(with_beam(m.hull, 22.0), m.mass);  // 10 %
  EXPECT_TRUE(any_says(h.warnings, "BEAM 22 m differs from the largest breadth of the offsets 20 m by 10 %"))
      << h.warnings.size();
  EXPECT_THROW(compute_hydrostatics(with_beam(m.hull, 30.0), m.mass), ModelError);  // 50 %
  EXPECT_THROW(compute_hydrostatics(with_beam(m.hull, 10.0), m.mass), ModelError);  // -50 %
}

TEST(Hydrostatics, WarnsForANegativeMetacentricHeightAndRefusesOneBeyondTenBeams) {
  ShipModel m = box_barge();  // B 20 m, T 5 m: zB + BM = -2.5 + 6.667 m
  auto& sections = std::get<std::vector<SectionMass>>(m.mass);
  for (SectionMass& s : sections) s.z = 5.0;  // GM = -0.83 m
  const Hydrostatics h = compute_hydrostatics(m.hull, m.mass);
  expect_relative(h.gm_t, -2.5 + 20.0 * 20.0 / 60.0 - 5.0, 20.0, "GM_T");
  EXPECT_TRUE(any_says(h.warnings, "is negative: the ship is statically unstable in roll"));
  for (SectionMass& s : sections) s.z = 1e6;  // GM = -1e6 m
  EXPECT_THROW(compute_hydrostatics(m.hull, m.mass), ModelError);
  for (SectionMass& s : sections)
    s.z = 4.17 + kMaxMetacentricHeightToBeam * 20.0 - 1.0;  // GM = -199 m, within 10 beams
  EXPECT_NO_THROW(compute_hydrostatics(m.hull, m.mass));
}

}  // namespace
}  // namespace seasweep::engine
