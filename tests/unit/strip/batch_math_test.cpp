// The array exponential and cos-sin of engine/strip/batch_math against the C library on dense grids.
#include "engine/strip/batch_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace seasweep::engine {
namespace {

// Two ulp: the Taylor polynomial's truncation is below 2e-17 and Horner's rounding about one ulp.
constexpr double kExpRelative = 2.0 * std::numeric_limits<double>::epsilon();
// The series on |r| <= pi sums terms up to pi^3/6 ~ 5 to a value of at most 1: a few 1e-16 absolute.
constexpr double kTrigAbsolute = 2e-15;

std::vector<double> grid(double low, double high, int n) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = low + (high - low) * i / (n - 1);
  return x;
}

TEST(ExpBatch, AgreesWithStdExpToTwoUlpOverTheWholeNormalRange) {
  for (const auto& [low, high] : {std::pair{-708.0, 709.0}, std::pair{-2.0, 0.5}, std::pair{-1e-6, 1e-6}}) {
    const std::vector<double> x = grid(low, high, 100001);
    std::vector<double> e(x.size());
    exp_batch(x.data(), e.data(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      ASSERT_NEAR(e[i], std::exp(x[i]), kExpRelative * std::exp(x[i])) << "x = " << x[i];
  }
}

TEST(ExpBatch, FallsBackToStdExpOutsideTheRangeAndForNan) {
  const std::vector<double> x{-1.0, -800.0, 0.0, std::nan("")};
  std::vector<double> e(x.size());
  exp_batch(x.data(), e.data(), x.size());
  EXPECT_EQ(e[0], std::exp(-1.0));
  EXPECT_EQ(e[1], std::exp(-800.0));
  EXPECT_EQ(e[2], 1.0);
  EXPECT_TRUE(std::isnan(e[3]));
}

TEST(CosSinBatch, AgreesWithStdCosAndSinOverManyPeriods) {
  for (const auto& [low, high] : {std::pair{-4.0, 4.0}, std::pair{-1e5, 1e5}, std::pair{-1e-8, 1e-8}}) {
    const std::vector<double> x = grid(low, high, 100001);
    std::vector<double> c(x.size()), s(x.size());
    cos_sin_batch(x.data(), c.data(), s.data(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      ASSERT_NEAR(c[i], std::cos(x[i]), kTrigAbsolute) << "x = " << x[i];
      ASSERT_NEAR(s[i], std::sin(x[i]), kTrigAbsolute) << "x = " << x[i];
    }
  }
}

TEST(CosSinBatch, IsExactAtZeroAndFallsBackBeyondTheReductionRange) {
  const std::vector<double> x{0.0, 3e5};
  std::vector<double> c(2), s(2);
  cos_sin_batch(x.data(), c.data(), s.data(), 2);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[1], std::cos(3e5));
  EXPECT_EQ(s[1], std::sin(3e5));
}

}  // namespace
}  // namespace seasweep::engine
