// Semicircle sway against Vugts' (1968) theory curves, digitised
// (tests/data/vugts1968_semicircle_sway/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "engine/section/close_fit.hpp"
#include "engine/section/standard_shapes.hpp"
#include "tests/support/csv_table.hpp"

namespace seasweep::engine {
namespace {

struct Point {
  std::string quantity;
  double wstar, value;
};

std::vector<Point> read_vugts() {
  const test::CsvTable table(SEASWEEP_SOURCE_DIR
                             "/tests/data/vugts1968_semicircle_sway/vugts_sway_theory.csv");
  std::vector<Point> points;
  for (const auto& row : table.rows())
    points.push_back({row.text("quantity"), row.number("wstar"), row.number("value")});
  return points;
}

// Digitising error (README): +-1 % in omega* and 2 % of the figure's full scale in the value.
constexpr double kFrequencyReadingError = 0.01;
constexpr double kFullScaleTolerance = 0.02;
// The omega* = 0 point is compared with the solve at KR = 1e-4 (a22 there is within 0.01 % of its limit).
constexpr double kLowestKr = 1e-4;

TEST(VugtsSemicircle, SwayAddedMassAndDampingFollowTheTheoryCurvesWithinDigitisingError) {
  const std::vector<Point> points = read_vugts();
  ASSERT_GT(points.size(), 60u);
  const double r = 1.0, g = 9.81, rho = 1025.0;
  const double mass = rho * std::numbers::pi * r * r / 2.0;
  const HalfContour contour = semicircle_contour(r, 32);
  CloseFitOptions options;
  double wmax = 0.0, a22_scale = 0.0, b22_scale = 0.0;
  for (const Point& p : points) {
    wmax = std::max(wmax, p.wstar);
    (p.quantity == "a22" ? a22_scale : b22_scale) =
        std::max(p.quantity == "a22" ? a22_scale : b22_scale, p.value);
  }
  options.lid.omega_max = (1.0 + kFrequencyReadingError) * wmax * std::sqrt(g / r);
  const auto coefficient = [&](const std::string& quantity, double wstar) {
    const double kr = std::max(wstar * wstar, kLowestKr);
    const SectionCoefficients c =
        solve_section(contour, SectionKind::surface_piercing, std::sqrt(kr * g / r), rho, g, options)
            .coefficients;
    return quantity == "a22" ? c.a22 / mass : c.b22 * std::sqrt(r / g) / mass;
  };
  double worst = 0.0;
  for (const Point& p : points) {
    const double scale = p.quantity == "a22" ? a22_scale : b22_scale;
    // Distance from the point to the computed curve over the frequency reading window: zero if the
    // curve crosses the point's value inside the window, else the smaller end deviation.
    const double lo = coefficient(p.quantity, p.wstar * (1.0 - kFrequencyReadingError)) - p.value;
    const double hi = coefficient(p.quantity, p.wstar * (1.0 + kFrequencyReadingError)) - p.value;
    const double mid = coefficient(p.quantity, p.wstar) - p.value;
    const double distance =
        (lo * hi <= 0.0 || lo * mid <= 0.0) ? 0.0 : std::min({std::abs(lo), std::abs(hi), std::abs(mid)});
    EXPECT_LT(distance, kFullScaleTolerance * scale) << p.quantity << " at omega* " << p.wstar;
    worst = std::max(worst, distance / scale);
  }
  std::printf("Vugts sway: worst deviation %.3f %% of full scale\n", 100 * worst);
}

}  // namespace
}  // namespace seasweep::engine
