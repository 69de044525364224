#include "engine/strip/strip_integrals.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace seasweep::engine {
namespace {

// A 2000-panel composite Simpson rule on a smooth integrand is good to ~1e-13 relative here.
constexpr double kQuadrature = 1e-11;

std::complex<double> simpson(double a, double b, double kappa, int power) {
  const int n = 2000;
  const double h = (b - a) / n;
  std::complex<double> sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = a + i * h, w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * std::pow(x, power) * std::exp(std::complex<double>(0.0, -kappa * x));
  }
  return sum * h / 3.0;
}

TEST(WavePhaseIntegrals, MatchQuadratureForShortAndLongWaves) {
  const StripSpan span{-3.2, 1.7};
  for (double kappa : {0.0, 1e-7, 1e-4, 0.3, 2.0, -5.0}) {
    const WavePhaseIntegrals e = wave_phase_integrals(span, kappa);
    EXPECT_LT(std::abs(e.e0 - simpson(span.x_begin, span.x_end, kappa, 0)), kQuadrature * span.length())
        << kappa;
    EXPECT_LT(std::abs(e.e1 - simpson(span.x_begin, span.x_end, kappa, 1)), kQuadrature * span.length() * 3.2)
        << kappa;
  }
}

TEST(StripSpan, MomentsAreTheExactPolynomialIntegrals) {
  const StripSpan span{2.0, 5.0};
  EXPECT_DOUBLE_EQ(span.moment0(), 3.0);
  EXPECT_DOUBLE_EQ(span.moment1(), 10.5);
  EXPECT_DOUBLE_EQ(span.moment2(), 39.0);
}

}  // namespace
}  // namespace seasweep::engine
