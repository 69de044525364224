// Semicircle heave against Ursell's multipole solution (tests/data/ursell1949_semicircle_heave/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/section/close_fit.hpp"
#include "engine/section/standard_shapes.hpp"
#include "tests/support/csv_table.hpp"

namespace seasweep::engine {
namespace {

struct UrsellRow {
  double kr, ca, cb, abar;
};

std::vector<UrsellRow> read_ursell() {
  const test::CsvTable table(SEASWEEP_SOURCE_DIR "/tests/data/ursell1949_semicircle_heave/ursell.csv");
  std::vector<UrsellRow> rows;
  for (const auto& row : table.rows())
    rows.push_back({row.number("KR"), row.number("Ca"), row.number("Cb"), row.number("Abar")});
  return rows;
}

// The criterion. The measured worst case is 0.56 % (Ca) and 0.86 % (Cb at KR = 2.5): the
// first-order panel error of the default refinement plus the lid's share (docs/validation-section.md §1).
constexpr double kRelativeTolerance = 0.01;

TEST(UrsellSemicircle, HeaveAddedMassAndDampingAgreeWithinOnePercentIncludingTheIrregularFrequency) {
  const std::vector<UrsellRow> rows = read_ursell();
  ASSERT_GT(rows.size(), 200u);
  const double r = 1.0, g = 9.81, rho = 1025.0;
  const double mass = rho * std::numbers::pi * r * r / 2.0;
  const HalfContour contour = semicircle_contour(r, 32);
  CloseFitOptions options;  // default refinement and lid
  options.lid.omega_max = std::sqrt(rows.back().kr * g / r);
  double worst_ca = 0.0, worst_cb = 0.0;
  for (const UrsellRow& row : rows) {
    const double omega = std::sqrt(row.kr * g / r);
    const SectionSolution s = solve_section(contour, SectionKind::surface_piercing, omega, rho, g, options);
    const double ca = s.coefficients.a33 / mass;
    const double cb = s.coefficients.b33 * std::sqrt(r / g) / mass;
    EXPECT_NEAR(ca, row.ca, kRelativeTolerance * row.ca) << "KR " << row.kr;
    EXPECT_NEAR(cb, row.cb, kRelativeTolerance * row.cb) << "KR " << row.kr;
    EXPECT_NEAR(s.wave_ratio_heave(), row.abar, kRelativeTolerance * row.abar) << "KR " << row.kr;
    worst_ca = std::max(worst_ca, std::abs(ca / row.ca - 1.0));
    worst_cb = std::max(worst_cb, std::abs(cb / row.cb - 1.0));
  }
  RecordProperty("worst_ca_relative_error", std::to_string(worst_ca));
  RecordProperty("worst_cb_relative_error", std::to_string(worst_cb));
  std::printf("Ursell semicircle: worst |Ca| error %.3f %%, worst |Cb| error %.3f %%\n", 100 * worst_ca,
              100 * worst_cb);
}

}  // namespace
}  // namespace seasweep::engine
