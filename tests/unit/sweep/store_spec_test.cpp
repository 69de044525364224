// The store spec of a sweep (io/sweep/sweep_runner): built from the ship records computed once per
// sweep, never from a second computation of its own.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "engine/hull/hydrostatics.hpp"
#include "engine/loads/hull_pressure.hpp"
#include "engine/strip/strip_model.hpp"
#include "io/config/sweep_config.hpp"
#include "io/sweep/sweep_runner.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::io {
namespace {

const std::string kBoxBarge =
    SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml";  // pressure sections (Set 29)

SweepConfig box_barge_sweep(const testing::TempDir& dir) {
  const std::string path = dir.file("sweep.toml");
  std::ofstream(path) << "[sweep]\nhulls = [\"" << kBoxBarge << "\"]\n[conditions]\nheadings_deg = [180.0]\n"
                      << "froude_numbers = [0.0]\nwave_steepness = [50.0]\nwavelength_ratios = [1.0]\n"
                      << "[outputs]\npressures = true\n";
  return read_sweep_config(path);
}

double attribute(const HullInfo& hull, const std::string& name) {
  for (const NumericAttribute& a : hull.attributes)
    if (a.name == name) return a.value;
  ADD_FAILURE() << "no attribute " << name;
  return 0.0;
}

TEST(ShipRecords, HoldTheHydrostaticsAndPressurePointsOfEachShip) {
  testing::TempDir dir;
  const SweepConfig config = box_barge_sweep(dir);
  const std::vector<engine::ShipModel> ships = sweep_ships(config);
  const std::vector<ShipRecord> records = ship_records(config, ships);
  ASSERT_EQ(records.size(), 1u);
  const engine::Hydrostatics hs = engine::compute_hydrostatics(ships[0].hull, ships[0].mass, ships[0].model);
  EXPECT_EQ(records[0].hydrostatics.volume, hs.volume);
  EXPECT_EQ(records[0].hydrostatics.gm_t, hs.gm_t);
  const auto points = engine::pressure_points(engine::make_strip_model(ships[0]), ships[0].hull,
                                              ships[0].options.pressure_sections);
  ASSERT_FALSE(points.empty());
  ASSERT_EQ(records[0].pressure_points.size(), points.size());
  EXPECT_EQ(records[0].pressure_points.back().z, points.back().z);
}

TEST(StoreSpec, TakesTheHydrostaticsAndPressurePointsItIsGiven) {
  testing::TempDir dir;
  const SweepConfig config = box_barge_sweep(dir);
  const std::vector<engine::ShipModel> ships = sweep_ships(config);
  std::vector<ShipRecord> records = ship_records(config, ships);
  records[0].hydrostatics.volume = 1234.5;  // marks: a spec that recomputed would not have them
  records[0].pressure_points.front().x = -99.0;
  const StoreSpec spec = store_spec(config, ships, records);
  ASSERT_EQ(spec.hulls.size(), 1u);
  EXPECT_EQ(attribute(spec.hulls[0], "volume"), 1234.5);
  ASSERT_EQ(spec.hulls[0].pressure_point_x.size(), records[0].pressure_points.size());
  EXPECT_EQ(spec.hulls[0].pressure_point_x.front(), -99.0);
  EXPECT_EQ(spec.hulls[0].pressure_point_z.back(), records[0].pressure_points.back().z);
}

}  // namespace
}  // namespace seasweep::io
