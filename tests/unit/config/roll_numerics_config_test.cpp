// The roll-iteration keys of a sweep config's [numerics] table (docs/sweep-config.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "io/config/sweep_config.hpp"
#include "io/errors.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::io {
namespace {

// Degrees to radians and back: a few ulps.
constexpr double kConversion = 1e-15;

std::string config_with(const testing::TempDir& dir, const std::string& numerics) {
  const std::string path = dir.file("sweep.toml");
  std::ofstream(path)
      << "[sweep]\nhulls = [\"" SEASWEEP_SOURCE_DIR "/configs/hulls/series60-cb070.toml\"]\n"
      << "[conditions]\nheadings_deg = [90.0]\nfroude_numbers = [0.0]\nwave_steepness = [50.0]\n"
      << "wavelength_ratios = [1.0, 2.0]\n[numerics]\n"
      << numerics;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_sweep_config(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RollNumericsConfig, DefaultsToAHundredthOfADegreeAndNoStartingEstimate) {
  testing::TempDir dir;
  const SweepConfig c = read_sweep_config(config_with(dir, ""));
  EXPECT_NEAR(c.solve_options.roll_tolerance, 0.01 * std::numbers::pi / 180.0, kConversion);
  EXPECT_FALSE(c.solve_options.roll_initial_estimate.has_value());
}

TEST(RollNumericsConfig, ReadsSmpsOneDegreeRuleAndAStartingEstimate) {
  testing::TempDir dir;
  const SweepConfig c =
      read_sweep_config(config_with(dir, "roll_tolerance_deg = 1\nroll_initial_estimate_deg = 20\n"));
  EXPECT_NEAR(c.solve_options.roll_tolerance, std::numbers::pi / 180.0, kConversion);
  ASSERT_TRUE(c.solve_options.roll_initial_estimate.has_value());
  EXPECT_NEAR(*c.solve_options.roll_initial_estimate, 20.0 * std::numbers::pi / 180.0, kConversion);
}

TEST(RollNumericsConfig, RefusesAStartingEstimateThatIsNotPositiveOrNotBelowTheBound) {
  testing::TempDir dir;
  for (const char* bad : {"0", "-3", "45", "90"}) {
    const std::string e =
        error_of(config_with(dir, std::string("roll_initial_estimate_deg = ") + bad + "\n"));
    EXPECT_NE(e.find("numerics.roll_initial_estimate_deg: found"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("< 45"), std::string::npos) << bad << ": " << e;
  }
  for (const char* bad : {"nan", "inf"}) {
    const std::string e =
        error_of(config_with(dir, std::string("roll_initial_estimate_deg = ") + bad + "\n"));
    EXPECT_NE(e.find("numerics.roll_initial_estimate_deg: found a non-finite value"), std::string::npos)
        << bad << ": " << e;
  }
}

}  // namespace
}  // namespace seasweep::io
