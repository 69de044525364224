#include "io/config/decimal_range.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace seasweep::io {
namespace {

// The reference: the double the C library reads for the decimal text (strtod rounds correctly).
double decimal(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

// "x.yyy" for a value in thousandths.
std::string thousandths_text(int t) {
  return std::to_string(t / 1000) + "." + std::to_string(1000 + t % 1000).substr(1);
}

TEST(DecimalRange, ACountRangeWithADecimalStepGivesTheDoublesOfItsDecimals) {
  // Issue #15: 0.25 + 7 * (3.175 - 0.25) / 39 was 0.77499999999999991.
  const std::vector<double> v = range_by_count(0.25, 3.175, 40);
  ASSERT_EQ(v.size(), 40u);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(v[i], decimal(thousandths_text(250 + 75 * i))) << i;
  EXPECT_EQ(v[7], 0.775);
}

TEST(DecimalRange, AStepRangeGivesTheDoublesOfItsDecimalsNotTheSumsOfTheStep) {
  const std::vector<double> v = range_by_step(0.1, 1.0, 0.1);
  ASSERT_EQ(v.size(), 10u);
  EXPECT_EQ(v[2], 0.3);  // 0.1 + 2 * 0.1 is 0.30000000000000004
  for (int i = 0; i < 10; ++i) EXPECT_EQ(v[i], decimal(thousandths_text(100 * (i + 1)))) << i;
}

TEST(DecimalRange, AStepRangeStopsAtTheLastValueNotPastTheStop) {
  const std::vector<double> v = range_by_step(0.0, 350.0, 30.0);
  ASSERT_EQ(v.size(), 12u);
  EXPECT_EQ(v.back(), 330.0);
}

TEST(DecimalRange, ASignedRangeFromAnIntegerStartKeepsItsDecimals) {
  const std::vector<double> v = range_by_step(-1.0, 1.0, 0.25);
  ASSERT_EQ(v.size(), 9u);
  EXPECT_EQ(v[1], -0.75);
  EXPECT_EQ(v[4], 0.0);
  EXPECT_EQ(v.back(), 1.0);
}

TEST(DecimalRange, ACountRangeWithANonDecimalStepSpacesTheValuesEvenly) {
  // (1 - 0) / 3 has no finite decimal: the values are i / 3 as a double division gives them.
  const std::vector<double> v = range_by_count(0.0, 1.0, 4);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[1], 1.0 / 3.0);
  EXPECT_EQ(v[2], 2.0 / 3.0);
  EXPECT_EQ(v[3], 1.0);
}

TEST(DecimalRange, ACountRangeFindsTheDecimalStepBelowTheInputsPlaces) {
  // 0.2 to 0.3 in 5 values: a step of 0.025, two places finer than the inputs.
  const std::vector<double> v = range_by_count(0.2, 0.3, 5);
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[1], 0.225);
  EXPECT_EQ(v[3], 0.275);
}

TEST(DecimalRange, ACountOfOneGivesTheStart) {
  EXPECT_EQ(range_by_count(0.7, 0.7, 1), std::vector<double>{0.7});
}

TEST(DecimalRange, BinaryFractionsFallBackToTheStepsMultiples) {
  // 1/3 as a double has 16 significant digits: as a decimal it needs more places than fit exactly.
  const double third = 1.0 / 3.0;
  const std::vector<double> v = range_by_step(0.0, 1.0, third);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[2], 2.0 * third);
}

}  // namespace
}  // namespace seasweep::io
