#include "engine/section/green_function.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// Central differences with step h have truncation error ~h^2 and rounding ~1e-16/h: h = 1e-5
// leaves about 1e-9 of the function's scale.
constexpr double kStep = 1e-5;
constexpr double kDifferenceTolerance = 1e-7;

TEST(GreenFunction, SatisfiesTheLinearFreeSurfaceCondition) {
  // dG/dz - K G = 0 on z = 0 (docs/theory/frank-close-fit.md §1, §2).
  const double k = 1.3;
  const Point2 source{0.2, -0.7};
  for (double y : {-2.0, -0.3, 0.1, 0.9, 3.0}) {
    const cd g = green_function(k, {y, 0.0}, source);
    const cd dgdz =
        (green_function(k, {y, kStep}, source) - green_function(k, {y, -kStep}, source)) / (2.0 * kStep);
    EXPECT_LT(std::abs(dgdz - k * g), kDifferenceTolerance * std::max(1.0, std::abs(g))) << "y = " << y;
  }
}

TEST(GreenFunction, RadiatesOutgoingWavesInTheFarField) {
  // G -> 2 pi i e^{K(z+zeta)} e^{-iK|y-eta|}: with e^{i omega t} a wave moving away from the source.
  // The non-wave part decays like 2/(K r); at K r = 400 it is below 1 %.
  const double k = 2.0;
  const Point2 source{0.0, -0.5};
  for (double y : {200.0, -200.0}) {
    const Point2 field{y, -0.3};
    const cd expected = cd{0.0, 2.0 * std::numbers::pi} * std::exp(k * (field.z + source.z)) *
                        std::exp(cd{0.0, -k * std::abs(y)});
    EXPECT_LT(std::abs(green_function(k, field, source) - expected), 0.01 * std::abs(expected));
  }
}

TEST(GreenFunction, RemainderGradientMatchesFiniteDifferences) {
  const double k = 0.8;
  const Point2 source{0.3, -0.4};
  for (const Point2 p : {Point2{1.1, -0.2}, Point2{-0.6, -1.3}, Point2{0.3, -0.9}, Point2{0.35, -0.05}}) {
    const WaveRemainder r = wave_remainder(k, p, source);
    const cd dy = (wave_remainder(k, {p.y + kStep, p.z}, source).value -
                   wave_remainder(k, {p.y - kStep, p.z}, source).value) /
                  (2.0 * kStep);
    const cd dz = (wave_remainder(k, {p.y, p.z + kStep}, source).value -
                   wave_remainder(k, {p.y, p.z - kStep}, source).value) /
                  (2.0 * kStep);
    EXPECT_LT(std::abs(r.dy - dy), kDifferenceTolerance) << p.y << " " << p.z;
    EXPECT_LT(std::abs(r.dz - dz), kDifferenceTolerance) << p.y << " " << p.z;
  }
}

TEST(GreenFunction, IsTheSumOfBothLogarithmsAndTheRemainder) {
  const double k = 1.7;
  const Point2 p{0.4, -0.3}, q{-0.2, -0.8};
  const double r1 = std::hypot(p.y - q.y, p.z - q.z), r3 = std::hypot(p.y - q.y, p.z + q.z);
  EXPECT_LT(std::abs(green_function(k, p, q) - (std::log(r1) + std::log(r3) + wave_remainder(k, p, q).value)),
            1e-13);
}

// Reference integrals by brute-force Gauss-Legendre with many points (smooth integrands off the panel).
constexpr int kBruteForcePoints = 400;
// 400 Gauss points on a panel at distance >= its length integrate the smooth kernel to round-off.
constexpr double kQuadratureTolerance = 1e-10;

TEST(LogSegmentIntegral, MatchesQuadratureOffThePanelIncludingTheGradient) {
  const Panel panel = make_panel({1.0, -0.2}, {0.6, -0.9}, {0.0, 0.0});
  const Panel oriented = make_panel(panel.start, panel.end, {-panel.tangent.z, panel.tangent.y});
  const GaussRule rule = gauss_legendre(kBruteForcePoints);
  for (const Point2 p : {Point2{1.5, -0.4}, Point2{0.0, -0.5}, Point2{0.8, -1.6}}) {
    double value = 0.0, dy = 0.0, dz = 0.0;
    for (std::size_t g = 0; g < rule.nodes.size(); ++g) {
      const double s = 0.5 * oriented.length * (rule.nodes[g] + 1.0);
      const double qy = oriented.start.y + s * oriented.tangent.y,
                   qz = oriented.start.z + s * oriented.tangent.z;
      const double r2 = (p.y - qy) * (p.y - qy) + (p.z - qz) * (p.z - qz);
      const double w = 0.5 * oriented.length * rule.weights[g];
      value += w * 0.5 * std::log(r2);
      dy += w * (p.y - qy) / r2;
      dz += w * (p.z - qz) / r2;
    }
    const LogIntegral analytic = log_segment_integral(oriented, p);
    EXPECT_NEAR(analytic.value, value, kQuadratureTolerance);
    EXPECT_NEAR(analytic.dy, dy, kQuadratureTolerance);
    EXPECT_NEAR(analytic.dz, dz, kQuadratureTolerance);
  }
}

TEST(LogSegmentIntegral, JumpsByPiAcrossThePanelOnTheNormalSide) {
  // docs/theory/frank-close-fit.md §4: the normal component tends to +pi from the normal side, -pi from the
  // other.
  const Panel panel = make_panel({0.0, -1.0}, {1.0, -1.0}, {0.0, -1.0});
  const double eps = 1e-12;
  EXPECT_NEAR(panel.normal.z * log_segment_integral(panel, {0.5, -1.0 - eps}).dz, std::numbers::pi, 1e-9);
  EXPECT_NEAR(panel.normal.z * log_segment_integral(panel, {0.5, -1.0 + eps}).dz, -std::numbers::pi, 1e-9);
  EXPECT_NEAR(log_segment_integral(panel, {0.5, -1.0}, true).dz, 0.0, 1e-15);
}

TEST(SourcePanelIntegral, MatchesBruteForceIntegrationOfTheGreenFunction) {
  const double k = 1.2;
  const Panel panel = make_panel({0.9, -0.1}, {0.7, -0.6}, {0.93, 0.37});
  const GaussRule fine = gauss_legendre(kBruteForcePoints);
  const GaussRule rule = gauss_legendre(4);
  for (const Point2 p : {Point2{1.6, -0.3}, Point2{-0.8, -0.35}, Point2{0.2, -1.2}}) {
    cd value = 0.0;
    for (std::size_t g = 0; g < fine.nodes.size(); ++g) {
      const double s = 0.5 * panel.length * (fine.nodes[g] + 1.0);
      value +=
          0.5 * panel.length * fine.weights[g] *
          green_function(k, p, {panel.start.y + s * panel.tangent.y, panel.start.z + s * panel.tangent.z});
    }
    // Four Gauss points on the bounded remainder: 1e-6 of the integral (docs/theory/frank-close-fit.md §4).
    EXPECT_LT(std::abs(source_panel_integral(panel, p, k, rule).value - value), 1e-6 * std::abs(value));
    EXPECT_LT(std::abs(source_panel_potential(panel, p, k, rule) - value), 1e-6 * std::abs(value));
  }
}

TEST(FarFieldIntegral, IsTheExactIntegralOfTheWaveFactor) {
  const double k = 2.3;
  const Panel panel = make_panel({0.5, -0.2}, {0.1, -0.7}, {0.0, 0.0});
  const GaussRule fine = gauss_legendre(60);
  cd expected = 0.0;
  for (std::size_t g = 0; g < fine.nodes.size(); ++g) {
    const double s = 0.5 * panel.length * (fine.nodes[g] + 1.0);
    const double eta = panel.start.y + s * panel.tangent.y, zeta = panel.start.z + s * panel.tangent.z;
    expected += 0.5 * panel.length * fine.weights[g] * std::exp(k * zeta) * std::exp(cd{0.0, k * eta});
  }
  EXPECT_LT(std::abs(far_field_integral(panel, k, 1.0) - expected), 1e-13);
}

// Frank's closed form against composite Gauss-Legendre on the wave part G_w = G - ln r1 + ln r3
// (smooth off the waterline; the brute force splits the panel where it crosses the field point's
// vertical, where |y - eta| has a kink). Both sides exact to round-off: 1e-10 relative is the
// brute force's own level (400 sub-panels x 8 points), far above the closed form's ~1e-14.
constexpr double kClosedFormTolerance = 1e-10;

SourceIntegral brute_force_exact(const Panel& panel, Point2 p, double k, bool self) {
  const GaussRule g8 = gauss_legendre(8);
  const LogIntegral direct = log_segment_integral(panel, p, self);
  const LogIntegral image = log_segment_integral(panel, {p.y, -p.z});
  SourceIntegral out{cd{direct.value - image.value}, cd{direct.dy - image.dy}, cd{direct.dz + image.dz}};
  std::vector<double> cuts{0.0, panel.length};
  if (panel.tangent.y != 0.0) {
    const double s = (p.y - panel.start.y) / panel.tangent.y;
    if (s > 0.0 && s < panel.length) cuts.insert(cuts.begin() + 1, s);
  }
  constexpr int kSub = 400;
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const double h = (cuts[c + 1] - cuts[c]) / kSub;
    for (int m = 0; m < kSub; ++m) {
      for (std::size_t i = 0; i < g8.nodes.size(); ++i) {
        const double s = cuts[c] + h * (m + 0.5 * (g8.nodes[i] + 1.0));
        const Point2 q{panel.start.y + s * panel.tangent.y, panel.start.z + s * panel.tangent.z};
        const WaveRemainder r = wave_remainder(k, p, q);
        const double dy = p.y - q.y, dz = p.z + q.z, r3 = dy * dy + dz * dz;
        const double w = 0.5 * h * g8.weights[i];
        out.value += w * (r.value + std::log(r3));
        out.dy += w * (r.dy + 2.0 * dy / r3);
        out.dz += w * (r.dz + 2.0 * dz / r3);
      }
    }
  }
  return out;
}

TEST(ExactPanelIntegral, MatchesBruteForceQuadratureOfTheWaveTermIncludingCrossingsAndTheSelfPanel) {
  const Panel panel = make_panel({0.9, -0.1}, {0.7, -0.6}, {0.93, 0.37});
  for (const double k : {0.01, 1.2, 20.0}) {
    for (const auto& [p, self] : {std::pair{Point2{1.6, -0.3}, false}, std::pair{Point2{-0.8, -0.35}, false},
                                  std::pair{Point2{0.2, -1.2}, false}, std::pair{Point2{0.8, -0.9}, false},
                                  std::pair{panel.mid, true}, std::pair{Point2{0.75, -0.05}, false}}) {
      const SourceIntegral exact = exact_panel_integral(panel, p, k, self);
      const SourceIntegral brute = brute_force_exact(panel, p, k, self);
      const double scale = std::abs(brute.value) + std::abs(brute.dy) + std::abs(brute.dz);
      EXPECT_LT(std::abs(exact.value - brute.value), kClosedFormTolerance * scale)
          << "K = " << k << " p = " << p.y << ", " << p.z;
      EXPECT_LT(std::abs(exact.dy - brute.dy), kClosedFormTolerance * scale)
          << "K = " << k << " p = " << p.y << ", " << p.z;
      EXPECT_LT(std::abs(exact.dz - brute.dz), kClosedFormTolerance * scale)
          << "K = " << k << " p = " << p.y << ", " << p.z;
      EXPECT_LT(std::abs(exact_panel_potential(panel, p, k) - exact.value), 1e-14 * scale);
    }
  }
}

}  // namespace
}  // namespace seasweep::engine
