// Criteria files (io/operability/criteria) and Ochi's probabilities (docs/theory/operability.md §4).
#include "io/operability/criteria.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/errors.hpp"
#include "io/operability/operability.hpp"

namespace seasweep::io {
namespace {

constexpr double kRoundOff = 1e-12;

std::string error_of(const std::string& text) {
  try {
    parse_criteria(text, "c.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Criteria, TheSampleFilesLoad) {
  for (const char* f : {"nordforsk-1987-merchant.toml", "stanag-4154-frigate.toml"}) {
    const Criteria c = load_criteria(std::string(SEASWEEP_SOURCE_DIR) + "/configs/criteria/" + f);
    EXPECT_EQ(c.name + ".toml", f);
    EXPECT_EQ(c.criteria.size(), 6u);
  }
}

TEST(Criteria, PointsInHullMultiplesResolveToMetres) {
  const Criteria c = parse_criteria(
      "schema = \"seasweep-criteria-1\"\nname = \"x\"\n[[points]]\nname = \"p\"\nx_from_fp_lpp = 0.1\ny_m = "
      "2.0\n"
      "z_draft = -1.0\n[[criteria]]\nquantity = \"slamming_probability\"\npoint = \"p\"\nlimit = 0.03\n",
      "c.toml");
  const CriteriaPoint p = c.points[0].resolved(100.0, 20.0, 6.0);
  EXPECT_NEAR(p.x_from_fp, 10.0, kRoundOff);
  EXPECT_NEAR(p.y, 2.0, kRoundOff);
  EXPECT_NEAR(p.z, -6.0, kRoundOff);
  EXPECT_EQ(c.criteria[0].label(), "slamming_probability@p");
  EXPECT_LT(c.criteria[0].threshold_velocity, 0.0);  // Ochi's default
}

TEST(Criteria, AnUnknownQuantityNamesTheFileLineKeyAndTheChoices) {
  const std::string e = error_of(
      "schema = \"seasweep-criteria-1\"\nname = \"x\"\n[[criteria]]\nquantity = \"heave\"\nlimit = 1.0\n");
  EXPECT_NE(e.find("c.toml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("criteria[0].quantity"), std::string::npos) << e;
  EXPECT_NE(e.find("rms_roll_deg"), std::string::npos) << e;
}

TEST(Criteria, AMissingPointAndABadLimitAreReportedTogether) {
  const std::string e = error_of(
      "schema = \"seasweep-criteria-1\"\nname = \"x\"\n[[criteria]]\nquantity = "
      "\"rms_vertical_acceleration_g\"\n"
      "point = \"bridge\"\nlimit = -1.0\n");
  EXPECT_NE(e.find("2 problems"), std::string::npos) << e;
  EXPECT_NE(e.find("\"bridge\" is not one of the file's [[points]]"), std::string::npos) << e;
  EXPECT_NE(e.find("limit: must be positive"), std::string::npos) << e;
}

TEST(Criteria, APointNeedsEachCoordinateOnce) {
  const std::string e = error_of(
      "schema = \"seasweep-criteria-1\"\nname = \"x\"\n[[points]]\nname = \"p\"\nx_from_fp_m = "
      "1.0\nx_from_fp_lpp = 0.1\n"
      "z_m = 1.0\n[[criteria]]\nquantity = \"rms_roll_deg\"\nlimit = 6.0\n");
  EXPECT_NE(e.find("give either x_from_fp_m or x_from_fp_lpp"), std::string::npos) << e;
  EXPECT_NE(e.find("points[0].y_m: missing"), std::string::npos) << e;
}

TEST(Criteria, AStoredPointIsKeptForTheStoreAndExcludesAFilePoint) {
  // stored_point names a point of the store's [[points]]: evaluate_operability checks it per hull
  // (tests/integration/store/point_outputs_store_test.cpp).
  const std::string head =
      "schema = \"seasweep-criteria-1\"\nname = \"x\"\n[[criteria]]\nquantity = \"slamming_probability\"\n";
  const Criteria c = parse_criteria(head + "stored_point = \"bow keel\"\nlimit = 0.03\n", "c.toml");
  EXPECT_TRUE(c.criteria.at(0).stored);
  EXPECT_EQ(c.criteria.at(0).point, "bow keel");
  const std::string both = error_of(head + "stored_point = \"bow keel\"\npoint = \"bow\"\nlimit = 0.03\n");
  EXPECT_NE(
      both.find(
          "c.toml:5:16: criteria[0].stored_point: give either point (the file's [[points]]) or stored_point"),
      std::string::npos)
      << both;
  const std::string empty = error_of(head + "stored_point = \"\"\nlimit = 0.03\n");
  EXPECT_NE(empty.find("criteria[0].stored_point: is empty"), std::string::npos) << empty;
  const std::string roll = error_of(
      "schema = \"seasweep-criteria-1\"\nname = \"x\"\n[[criteria]]\nquantity = \"rms_roll_deg\"\n"
      "stored_point = \"bridge\"\nlimit = 6.0\n");
  EXPECT_NE(roll.find("criteria[0].stored_point: rms_roll_deg takes no point"), std::string::npos) << roll;
}

TEST(OchiProbabilities, ReduceToTheRayleighExceedanceOfTheDraftAndFreeboard) {
  // A Rayleigh-distributed amplitude exceeds a with probability exp(-a^2 / (2 m0)); with no threshold
  // velocity slamming is the keel's emergence.
  EXPECT_NEAR(slamming_probability(2.0, 0.0, 1.0, 1.0), std::exp(-2.0), kRoundOff);
  EXPECT_NEAR(deck_wetness_probability(2.0, 1.0), std::exp(-2.0), kRoundOff);
  // The threshold velocity multiplies by the velocity's exceedance, independent of the motion's.
  EXPECT_NEAR(slamming_probability(1.0, 3.0, 0.5, 2.0), std::exp(-1.0) * std::exp(-9.0 / 4.0), kRoundOff);
}

}  // namespace
}  // namespace seasweep::io
