#include "io/config/points_table.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "io/config/hull_toml.hpp"
#include "io/config/sweep_config.hpp"
#include "io/errors.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::io {
namespace {

const char* kHull = R"(schema = "seasweep-hull-1"
name = "tiny"
lpp_m = 10.0
beam_m = 2.0

[mass]
kind = "whole-ship"
mass_kg = 10250.0
zg_m = -0.2
roll_radius_m = 0.7
pitch_radius_m = 2.5
yaw_radius_m = 2.5

[[stations]]
x_from_fp_m = 0.0
[[stations]]
x_from_fp_m = 5.0
y_m = [1.0, 1.0, 0.0]
z_m = [0.0, -1.0, -1.0]
[[stations]]
x_from_fp_m = 10.0
)";

const char* kTwoPoints = R"(
[[points]]
name = "bridge"
x_from_fp_m = 2.5
y_m = 0.5
z_m = 3.0
roles = ["motion"]

[[points]]
name = "bow_keel"
x_from_fp_m = 0.5
y_m = 0.0
z_m = -1.0
roles = ["relative", "motion"]
)";

std::string error_of(const std::string& text) {
  try {
    read_hull_toml_text(text, "bad.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool says(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

// The second point of kTwoPoints with `key = value` in place of its line for that key.
std::string second_point_with(const std::string& key, const std::string& value) {
  std::string text = std::string(kHull) + kTwoPoints;
  const std::size_t second = text.find("name = \"bow_keel\"");
  const std::size_t at = text.find(key + " = ", second);
  const std::size_t end = text.find('\n', at);
  return text.replace(at, end - at, key + " = " + value);
}

TEST(PointsTable, AHullFileReadsItsPointsInTheHullFileFrameWithTheirRoles) {
  const engine::ShipModel m = read_hull_toml_text(std::string(kHull) + kTwoPoints, "tiny.toml");
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_EQ(m.points[0], (engine::ShipPointRequest{"bridge", 2.5, 0.5, 3.0, true, false}));
  EXPECT_EQ(m.points[1], (engine::ShipPointRequest{"bow_keel", 0.5, 0.0, -1.0, true, true}));
  EXPECT_TRUE(read_hull_toml_text(kHull, "tiny.toml").points.empty());
}

TEST(PointsTable, AHullFileWithPointsSurvivesAWriteReadRoundTrip) {
  const LoadedShip a = load_hull_toml_text(std::string(kHull) + kTwoPoints, "tiny.toml");
  const LoadedShip b = load_hull_toml_text(write_hull_toml(a), "rewritten");
  EXPECT_TRUE(a == b);
}

TEST(PointsTable, ARepeatedNameIsRefusedWithTheLineOfTheRepeat) {
  const std::string e = error_of(second_point_with("name", "\"bridge\""));
  EXPECT_TRUE(
      says(e, "bad.toml:31:8: points[1].name: repeats \"bridge\" of points[0]; expected a name unique"))
      << e;
}

TEST(PointsTable, AMissingCoordinateNamesTheFieldAndItsPoint) {
  std::string text = second_point_with("y_m", "0.0");
  text.erase(text.find("y_m = 0.0\n", text.find("bow_keel")), 10);
  const std::string e = error_of(text);
  EXPECT_TRUE(says(e, "points[1].y_m: missing")) << e;
}

TEST(PointsTable, ANonFiniteOrNonNumericCoordinateIsRefused) {
  EXPECT_TRUE(says(error_of(second_point_with("z_m", "inf")),
                   "bad.toml:34:7: points[1].z_m: found a non-finite value; expected a finite number"))
      << error_of(second_point_with("z_m", "inf"));
  EXPECT_TRUE(says(error_of(second_point_with("x_from_fp_m", "\"bow\"")),
                   "points[1].x_from_fp_m: found a string; expected a number"))
      << error_of(second_point_with("x_from_fp_m", "\"bow\""));
}

TEST(PointsTable, RolesMustBeANonEmptyListOfMotionAndRelativeEachOnce) {
  EXPECT_TRUE(says(error_of(second_point_with("roles", "[\"slam\"]")),
                   "points[1].roles: found 'slam'; expected \"motion\" or \"relative\""));
  EXPECT_TRUE(says(error_of(second_point_with("roles", "[]")),
                   "points[1].roles: is empty; expected [\"motion\"], [\"relative\"]"));
  EXPECT_TRUE(says(error_of(second_point_with("roles", "[\"motion\", \"motion\"]")),
                   "points[1].roles: repeats 'motion'"));
  EXPECT_TRUE(says(error_of(second_point_with("roles", "\"motion\"")),
                   "points[1].roles: found a string; expected an array of strings"));
  std::string no_roles = second_point_with("roles", "[\"motion\"]");
  no_roles.erase(no_roles.find("roles = [\"motion\"]", no_roles.find("bow_keel")));
  EXPECT_TRUE(says(error_of(no_roles), "points[1].roles: missing")) << error_of(no_roles);
}

TEST(PointsTable, AnEmptyNameOrAnUnknownKeyIsRefused) {
  EXPECT_TRUE(says(error_of(second_point_with("name", "\"\"")),
                   "points[1].name: is empty; expected the point's name"));
  EXPECT_TRUE(says(error_of(second_point_with("name", "\"a\\tb\"")), "points[1].name: holds"));
  const std::string e = error_of(second_point_with("z_m", "-1.0\nx_m = 3.0"));
  EXPECT_TRUE(says(e, "points[1].x_m: unknown key")) << e;
}

TEST(PointsTable, ASweepPointReplacesTheHullPointOfTheSameNameInPlaceAndTheOthersFollow) {
  const std::vector<engine::ShipPointRequest> hull = {{"a", 1.0, 0.0, 0.0, true, false},
                                                      {"b", 2.0, 0.0, 0.0, true, false}};
  const std::vector<engine::ShipPointRequest> sweep = {{"c", 3.0, 0.0, 0.0, false, true},
                                                       {"a", 9.0, 1.0, 2.0, true, true}};
  const std::vector<engine::ShipPointRequest> merged = merge_points(hull, sweep);
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0], sweep[1]);
  EXPECT_EQ(merged[1], hull[1]);
  EXPECT_EQ(merged[2], sweep[0]);
}

TEST(PointsTable, ASweepConfigsPointsJoinEveryHullsPointsByName) {
  testing::TempDir dir;
  const std::string hull = dir.file("tiny.toml");
  std::ofstream(hull) << kHull << kTwoPoints;
  const std::string config = dir.file("sweep.toml");
  std::ofstream(config)
      << "[sweep]\nhulls = [\"tiny.toml\"]\n\n[conditions]\nheadings_deg = [180.0]\nfroude_numbers = [0.2]\n"
         "wave_steepness = [50.0]\nwavelength_ratios = [1.0]\n\n[[points]]\nname = \"bridge\"\nx_from_fp_m = "
         "3.0\n"
         "y_m = 0.0\nz_m = 4.0\nroles = [\"motion\", \"relative\"]\n\n[[points]]\nname = \"stern\"\n"
         "x_from_fp_m = 10.0\ny_m = 0.0\nz_m = 1.0\nroles = [\"relative\"]\n";
  const SweepConfig c = read_sweep_config(config);
  const std::vector<engine::ShipModel> ships = sweep_ships(c);
  ASSERT_EQ(ships.size(), 1u);
  ASSERT_EQ(ships[0].points.size(), 3u);
  EXPECT_EQ(ships[0].points[0], (engine::ShipPointRequest{"bridge", 3.0, 0.0, 4.0, true, true}));
  EXPECT_EQ(ships[0].points[1].name, "bow_keel");
  EXPECT_EQ(ships[0].points[2], (engine::ShipPointRequest{"stern", 10.0, 0.0, 1.0, false, true}));
}

TEST(PointsTable, ASweepConfigsPointErrorsNameTheConfigFileAndLine) {
  testing::TempDir dir;
  const std::string config = dir.file("sweep.toml");
  std::ofstream(config)
      << "[sweep]\nhulls = [\"" SEASWEEP_SOURCE_DIR
         "/configs/hulls/wigley-1.toml\"]\n\n[conditions]\n"
         "headings_deg = [180.0]\nfroude_numbers = [0.2]\nwave_steepness = [50.0]\nwavelength_ratios = "
         "[1.0]\n\n"
         "[[points]]\nname = \"p\"\nx_from_fp_m = 1.0\ny_m = 0.0\nz_m = 0.0\nroles = [\"motion\"]\n\n"
         "[[points]]\nname = \"p\"\nx_from_fp_m = 1.0\ny_m = 0.0\nroles = [\"motion\"]\n";
  std::string e;
  try {
    read_sweep_config(config);
  } catch (const ConfigError& err) {
    e = err.what();
  }
  EXPECT_TRUE(says(e, config + ":18:8: points[1].name: repeats \"p\" of points[0]")) << e;
  EXPECT_TRUE(says(e, config + ":17:1: points[1].z_m: missing")) << e;
}

}  // namespace
}  // namespace seasweep::io
