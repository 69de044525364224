#include "engine/section/exp_e1.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace seasweep::engine {
namespace {

using cld = std::complex<long double>;

// Independent reference in long double (19 digits): the power series where its cancellation is
// small (|w| <= 8 anywhere, or within 45 degrees of the negative axis up to |w| = 40), and elsewhere
// the rotated-contour integral e^w E1(w) = int_0^inf e^{-u} / (w + u) du (valid for Im w > 0, the
// denominator stays >= |w| sin 45deg from zero) by composite 20-point Gauss-Legendre.
struct LongGauss {
  std::vector<long double> x, w;
};

LongGauss long_gauss(int n) {
  LongGauss g;
  for (int i = 0; i < n; ++i) {
    long double x = std::cos(3.14159265358979323846L * (i + 0.75L) / (n + 0.5L));
    long double dp = 1.0L;
    for (int it = 0; it < 100; ++it) {
      long double p0 = 1.0L, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const long double p2 = ((2.0L * k - 1.0L) * x * p1 - (k - 1.0L) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0L);
      const long double step = p1 / dp;
      x -= step;
      if (std::fabs(step) < 1e-19L) break;
    }
    g.x.push_back(x);
    g.w.push_back(2.0L / ((1.0L - x * x) * dp * dp));
  }
  return g;
}

cld reference_series(cld w) {
  cld term = 1.0L, sum = 0.0L;
  for (int n = 1; n < 2000; ++n) {
    term *= -w / static_cast<long double>(n);
    const cld c = term / static_cast<long double>(n);
    sum += c;
    if (std::abs(c) < 1e-22L * std::abs(sum)) break;
  }
  return std::exp(w) * (-0.5772156649015328606065L - std::log(w) - sum);
}

cld reference_integral(cld w) {
  static const LongGauss g = long_gauss(20);
  constexpr int kPanels = 160;
  constexpr long double kUpper = 80.0L;  // e^-80 is far below the tolerance
  cld sum = 0.0L;
  for (int p = 0; p < kPanels; ++p) {
    const long double a = kUpper * p / kPanels, h = kUpper / kPanels;
    for (std::size_t i = 0; i < g.x.size(); ++i) {
      const long double u = a + 0.5L * h * (g.x[i] + 1.0L);
      sum += 0.5L * h * g.w[i] * std::exp(-u) / (w + u);
    }
  }
  return sum;
}

std::complex<double> reference(std::complex<double> w) {
  const cld wl(w.real(), w.imag());
  const double r = std::abs(w);
  const bool wedge = w.real() < 0.0 && std::abs(w.imag()) <= std::abs(w.real());
  const cld value = (r <= 8.0 || (wedge && r <= 40.0)) ? reference_series(wl) : reference_integral(wl);
  return {static_cast<double>(value.real()), static_cast<double>(value.imag())};
}

// The acceptance level; the implementation reaches about 1e-14 (docs/theory/frank-close-fit.md §3).
constexpr double kRelativeTolerance = 1e-12;

TEST(ExpE1, MatchesAnIndependentLongDoubleEvaluationOverTheClosedLeftQuadrant) {
  // The Green function calls e^w E1(w) with w = -V + iX, V >= 0, X >= 0; the solver's arguments stay
  // within |w| <= 40 for K * (section size) <= 20.
  double worst = 0.0;
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      const std::complex<double> w(-40.0 * i / 40.0, 40.0 * j / 40.0 + (j == 0 ? 0.0 : 1e-3));
      if (std::abs(w) < 1e-3 || std::abs(w) > 40.0 * std::sqrt(2.0)) continue;
      const std::complex<double> expected = reference(w);
      worst = std::max(worst, std::abs(exp_e1(w) - expected) / std::abs(expected));
    }
  }
  EXPECT_LT(worst, kRelativeTolerance);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(ExpE1, IsAccurateNearTheOriginAndAlongTheImaginaryAxis) {
  for (double x : {1e-8, 1e-4, 0.1, 0.5, 1.9, 2.1, 5.9, 6.1, 10.0, 25.0}) {
    for (const std::complex<double> w :
         {std::complex<double>(0.0, x), std::complex<double>(-x, 0.0), std::complex<double>(-x, x)}) {
      const std::complex<double> expected = reference(w);
      EXPECT_LT(std::abs(exp_e1(w) - expected) / std::abs(expected), kRelativeTolerance) << "w = " << w;
    }
  }
}

TEST(ExpE1, TakesTheUpperSideOfTheBranchCutForNegativeRealArguments) {
  // E1(-x + i0) = -Ei(x) - i pi, so Im[e^w E1(w)] = -pi e^{-x} on the upper side.
  for (double x : {0.5, 3.0, 15.0}) {
    const std::complex<double> value = exp_e1(std::complex<double>(-x, -0.0));
    EXPECT_NEAR(value.imag(), -std::numbers::pi * std::exp(-x), 1e-13);
  }
}

TEST(ExpE1, IsConjugateSymmetric) {
  for (const std::complex<double> w : {std::complex<double>(-3.0, 4.0), std::complex<double>(-0.5, 0.2),
                                       std::complex<double>(-50.0, 10.0)}) {
    const std::complex<double> upper = exp_e1(w);
    const std::complex<double> lower = exp_e1(std::conj(w));
    EXPECT_LT(std::abs(upper - std::conj(lower)), 1e-15 * std::abs(upper));
  }
}

TEST(ExpE1, FollowsTheAsymptoticSeriesFarOnTheNegativeAxis) {
  // |w| = 60 near the negative axis uses the asymptotic series: compare with the long-double series
  // evaluated in the wedge where it is still exact to about 1e-12 (cancellation e^{|w|+Re w} ~ e^2).
  // Just past |w| = 40, off the axis, the branch term i pi e^w matters at the 1e-14 level.
  for (const std::complex<double> w :
       {std::complex<double>(-60.0, 5.0), std::polar(40.5, std::numbers::pi - 0.45),
        std::polar(40.5, -(std::numbers::pi - 0.45)), std::polar(44.0, std::numbers::pi - 0.4)}) {
    const cld exact = reference_series(cld(w.real(), w.imag()));
    const std::complex<double> expected(static_cast<double>(exact.real()), static_cast<double>(exact.imag()));
    EXPECT_LT(std::abs(exp_e1(w) - expected) / std::abs(expected), kRelativeTolerance) << "w = " << w;
  }
}

// exp_e1_fast against exp_e1 (itself checked against the long-double reference above). Dense
// grids cover every region of the fast path: the series (|w|_max < 0.5), each table band up to 256
// (steps that are not multiples of the table spacing, so the points fall between nodes), the
// asymptotic region up to |w| = 800, the imaginary axis and the cut (Im w = +0).
double fast_error(std::complex<double> w) {
  const std::complex<double> expected = exp_e1(w);
  return std::abs(exp_e1_fast(w) - expected) / std::abs(expected);
}

TEST(ExpE1Fast, AgreesWithTheSeriesAndContinuedFractionOnDenseGridsOfTheSecondQuadrant) {
  double worst = 0.0;
  for (const double scale : {0.6, 1.7, 5.3, 21.0, 97.0, 300.0, 800.0}) {
    constexpr int kSteps = 173;
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; j <= kSteps; ++j) {
        const std::complex<double> w(-scale * i / kSteps, scale * j / kSteps);
        if (std::abs(w) < 1e-6) continue;
        worst = std::max(worst, fast_error(w));
      }
    }
  }
  EXPECT_LT(worst, kRelativeTolerance);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(ExpE1Fast, AgreesOnTheAxesTheCutAndTheBandBoundaries) {
  double worst = 0.0;
  for (double r = 1e-7; r < 1000.0; r *= 1.037) {
    for (const std::complex<double> w : {std::complex<double>(-r, 0.0), std::complex<double>(0.0, r),
                                         std::complex<double>(-r, r), std::complex<double>(-r, 1e-9 * r)}) {
      worst = std::max(worst, fast_error(w));
    }
  }
  for (int k = 0; k <= 10; ++k) {  // both sides of every band edge 0.5 * 2^k
    const double edge = 0.5 * std::ldexp(1.0, k);
    for (const double m : {std::nextafter(edge, 0.0), edge}) {
      for (const std::complex<double> w :
           {std::complex<double>(-m, 0.3 * m), std::complex<double>(-0.7 * m, m)})
        worst = std::max(worst, fast_error(w));
    }
  }
  EXPECT_LT(worst, kRelativeTolerance);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(ExpE1Fast, GivesTheRegularPartWhoseDifferencesKeepTheirAccuracyNearTheOrigin) {
  // g = e^w E1(w) + ln w + gamma = -sum_{n>=1} (-w)^n/(n n!) e^w - (e^w - 1)(gamma + ln w): against
  // the long-double series, relative to |g| itself (not to |f|, which is larger by ln(1/|w|)).
  constexpr double kGamma = 0.5772156649015328606065;
  // Below |w| = 1e-4 the long-double reference itself loses the digits (f ~ ln(1/|w|) cancels to g ~ w ln w).
  for (double r : {1e-4, 1e-3, 0.05, 0.3, 0.49}) {
    for (const std::complex<double> w :
         {std::complex<double>(-r, 0.0), std::complex<double>(-0.6 * r, 0.8 * r),
          std::complex<double>(0.0, r)}) {
      const cld wl(w.real(), w.imag());
      const cld exact = reference_series(wl) + std::log(wl) + static_cast<long double>(kGamma);
      const ExpE1Parts parts = exp_e1_parts(w, std::log(w));
      const std::complex<double> expected(static_cast<double>(exact.real()),
                                          static_cast<double>(exact.imag()));
      EXPECT_LT(std::abs(parts.g - expected) / std::abs(expected), kRelativeTolerance) << "w = " << w;
      EXPECT_LT(std::abs(parts.f - exp_e1(w)) / std::abs(exp_e1(w)), kRelativeTolerance) << "w = " << w;
    }
  }
  EXPECT_EQ(exp_e1_parts({0.0, 0.0}, {0.0, 0.0}).g, std::complex<double>(0.0, 0.0));
}

}  // namespace
}  // namespace seasweep::engine
