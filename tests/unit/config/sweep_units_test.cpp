// Speeds in knots or m/s and wavelengths as wave periods or frequencies in a sweep config's
// [conditions] (docs/sweep-config.md), converted to Fn and lambda/Lpp at the io boundary.
#include "io/config/sweep_units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "io/config/sweep_config.hpp"
#include "io/errors.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::io {
namespace {

constexpr double kGravity = 9.80665;     // m/s^2, the sample hulls'
constexpr double kSeries60Lpp = 121.92;  // m, configs/hulls/series60-cb070.toml
// A few ulps of a product and a square root.
constexpr double kRoundOff = 1e-14;
// The deep-water rule lambda = 1.5608 T^2 (m, s) states g / (2 pi) to five digits.
constexpr double kFiveDigits = 5e-5;
// The hand-computed Froude number is given to seven decimals.
constexpr double kSevenDigits = 1e-7;

std::string config_with(const testing::TempDir& dir, const std::string& hulls, const std::string& axes) {
  const std::string path = dir.file("sweep.toml");
  std::ofstream(path) << "[sweep]\nhulls = [" << hulls << "]\n[conditions]\nheadings_deg = [180.0]\n"
                      << "wave_steepness = [50.0]\n"
                      << axes;
  return path;
}

const std::string kSeries60 = "\"" SEASWEEP_SOURCE_DIR "/configs/hulls/series60-cb070.toml\"";

std::string error_of(const std::string& path) {
  try {
    read_sweep_config(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepUnits, TwentyKnotsOnA122MetreShipIsFroudeNumberPoint298) {
  // 20 kn = 20 * 1852 / 3600 m/s = 10.28889 m/s; sqrt(g L) = 34.5779 m/s.
  EXPECT_NEAR(froude_number_of_speed(20.0 * kKnot, kSeries60Lpp, kGravity), 0.2975573, kSevenDigits);
}

TEST(SweepUnits, ATenSecondWaveIsTheTextbookDeepWaterWavelength) {
  const double ratio = wavelength_ratio_of_period(10.0, kSeries60Lpp, kGravity);
  EXPECT_NEAR(ratio * kSeries60Lpp, 1.5608 * 100.0, kFiveDigits * 156.08);
  EXPECT_NEAR(wavelength_ratio_of_frequency(2.0 * std::numbers::pi / 10.0, kSeries60Lpp, kGravity), ratio,
              kRoundOff * ratio)
      << "omega = 2 pi / T gives the same wavelength";
}

TEST(SweepUnits, AConfigInKnotsAndPeriodsStoresFroudeNumbersAndRatiosAndKeepsTheUsersValues) {
  testing::TempDir dir;
  const SweepConfig c = read_sweep_config(
      config_with(dir, kSeries60, "speeds_kn = [0.0, 20.0]\nwave_periods_s = [6.0, 10.0, 14.0]\n"));
  ASSERT_EQ(c.matrix.froude_numbers.size(), 2u);
  EXPECT_EQ(c.matrix.froude_numbers[0], 0.0);
  EXPECT_NEAR(c.matrix.froude_numbers[1], 20.0 * kKnot / std::sqrt(kGravity * kSeries60Lpp), kRoundOff);
  ASSERT_EQ(c.matrix.wavelength_ratios.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const double t = c.user_axes.wavelengths[i];
    EXPECT_NEAR(c.matrix.wavelength_ratios[i], kGravity * t * t / (2.0 * std::numbers::pi) / kSeries60Lpp,
                kRoundOff * 2.0);
  }
  EXPECT_EQ(c.user_axes.speed, SpeedUnit::knots);
  EXPECT_EQ(c.user_axes.speeds, (std::vector<double>{0.0, 20.0}));
  EXPECT_EQ(c.user_axes.wavelength, WavelengthUnit::period_s);
  EXPECT_EQ(c.user_axes.wavelengths, (std::vector<double>{6.0, 10.0, 14.0}));
}

TEST(SweepUnits, MetresPerSecondAndFrequenciesConvertToo) {
  testing::TempDir dir;
  const SweepConfig c = read_sweep_config(
      config_with(dir, kSeries60, "speeds_m_s = [5.0]\nwave_frequencies_rad_s = [0.5, 1.0]\n"));
  EXPECT_NEAR(c.matrix.froude_numbers[0], 5.0 / std::sqrt(kGravity * kSeries60Lpp), kRoundOff);
  EXPECT_NEAR(c.matrix.wavelength_ratios[0], 2.0 * std::numbers::pi * kGravity / 0.25 / kSeries60Lpp,
              kRoundOff * 2.0);
  EXPECT_NEAR(c.matrix.wavelength_ratios[1], 2.0 * std::numbers::pi * kGravity / kSeries60Lpp, kRoundOff);
}

TEST(SweepUnits, FroudeNumbersAndRatiosLeaveTheUserAxesEmpty) {
  testing::TempDir dir;
  const SweepConfig c =
      read_sweep_config(config_with(dir, kSeries60, "froude_numbers = [0.2]\nwavelength_ratios = [1.0]\n"));
  EXPECT_EQ(c.user_axes, UserAxes{});
  EXPECT_EQ(c.matrix.froude_numbers, std::vector<double>{0.2});
}

TEST(SweepUnits, RefusesTwoKeysForOneAxis) {
  testing::TempDir dir;
  const std::string e = error_of(
      config_with(dir, kSeries60, "froude_numbers = [0.2]\nspeeds_kn = [10.0]\nwavelength_ratios = [1.0]\n"));
  EXPECT_NE(e.find("conditions.speeds_kn: give only one of froude_numbers, speeds_kn"), std::string::npos)
      << e;
}

TEST(SweepUnits, RefusesSpeedsForHullsOfDifferentLengths) {
  testing::TempDir dir;
  const std::string hulls = kSeries60 + ", \"" SEASWEEP_SOURCE_DIR "/configs/hulls/wigley-1.toml\"";
  const std::string e = error_of(config_with(dir, hulls, "speeds_kn = [10.0]\nwavelength_ratios = [1.0]\n"));
  EXPECT_NE(e.find("conditions.speeds_kn: hulls 'series60-cb070' (Lpp 121.92 m"), std::string::npos) << e;
  EXPECT_NE(e.find("'wigley-1' (Lpp 3.0 m"), std::string::npos) << e;
}

}  // namespace
}  // namespace seasweep::io
