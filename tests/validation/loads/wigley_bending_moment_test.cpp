// Wigley I midship vertical bending moment in head seas at Fn 0.2 and 0.3 over lambda/L, with the
// displaced water as its sectional mass (docs/validation-loads.md). No measured loads of the Wigley
// hulls are available offline: the test checks the physics of the curve (a single hump near
// lambda/L = 1 and decay in long and short waves), writes it to a CSV for the plot
// (scripts/python/validation/plot_wigley_bending_moment.py), and times the loads and pressures.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numbers>

#include "engine/loads/hull_pressure.hpp"
#include "engine/loads/sectional_loads.hpp"
#include "tests/support/loads_fixture.hpp"

namespace seasweep::engine {
namespace {

std::vector<double> ratios() {
  std::vector<double> r;
  for (double x = 0.4; x <= 3.01; x += 0.1) r.push_back(x);
  return r;
}

TEST(WigleyOneMidshipBendingMoment, HasOneHumpNearTheShipLengthAndIsWrittenForThePlot) {
  const test::WigleyParticulars w{};  // Wigley I: L = 3 m, B = 0.3 m, d = 0.1875 m
  const Hull hull = test::wigley_hull(w, 21, 9, 1000.0);
  const std::vector<double> r = ratios();
  const test::LoadsCase c =
      test::loads_case(hull, test::displacement_masses(hull), {180.0}, {0.2, 0.3}, r, 20, false);
  const StripModel& m = c.prepared.model;
  const std::size_t mid = hull.cuts_from_fp().size() / 2;  // 19 strips: the cut just aft of midship
  const double scale = m.density * m.gravity * w.beam * w.lpp * w.lpp;  // rho g zeta_a B L^2
  const char* path = std::getenv("SEASWEEP_LOADS_CSV");
  std::ofstream csv(path ? path : "wigley1_midship_v5.csv");
  csv << "froude_number,wavelength_ratio,v5_abs,v5_lag_deg\n";
  std::vector<int> all;
  for (std::size_t s = 0; s < hull.strips().size(); ++s) all.push_back(static_cast<int>(s + 1));
  const std::vector<PressurePoint> points = pressure_points(m, hull, all);
  for (double fn : {0.2, 0.3}) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<WavelengthState> states = test::solved_states(c.prepared, {180.0, fn, 50.0}, r);
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<double> v5;
    for (const WavelengthState& s : states) {
      const SectionalLoads loads = sectional_loads(m, hull, c.prepared.table, c.masses, s);
      v5.push_back(std::abs(loads.cuts[mid](kVerticalBending)) / scale);
      csv << fn << ',' << s.wavelength_ratio << ',' << v5.back() << ','
          << -std::arg(loads.cuts[mid](kVerticalBending)) * 180.0 / std::numbers::pi << '\n';
    }
    const auto t2 = std::chrono::steady_clock::now();
    for (const WavelengthState& s : states) (void)hull_pressures(m, hull, c.prepared.table, s, points);
    const auto t3 = std::chrono::steady_clock::now();
    PressureOptions strip;
    strip.diffraction = DiffractionPressure::strip;
    const std::vector<PressurePoint> midship =
        pressure_points(m, hull, {static_cast<int>(hull.strips().size() / 2 + 1)});
    for (const WavelengthState& s : states)
      (void)hull_pressures(m, hull, c.prepared.table, s, midship, strip);
    const auto t4 = std::chrono::steady_clock::now();
    const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    std::cout << "Fn " << fn << ": motions " << ms(t0, t1) << " ms, loads " << ms(t1, t2)
              << " ms, pressures at " << points.size() << " points " << ms(t2, t3)
              << " ms, strip-diffraction pressures at one section " << ms(t3, t4) << " ms for " << r.size()
              << " wavelengths\n";
    const std::size_t peak = static_cast<std::size_t>(std::max_element(v5.begin(), v5.end()) - v5.begin());
    std::cout << "Fn " << fn << ": peak V5 / (rho g zeta_a B L^2) = " << v5[peak]
              << " at lambda/L = " << r[peak] << '\n';
    // The bending moment peaks where the wave is about a ship length long (lambda/L 0.7 to 1.6 for
    // slender hulls in head seas) and falls towards both ends of the range.
    EXPECT_GT(r[peak], 0.7);
    EXPECT_LT(r[peak], 1.6);
    EXPECT_LT(v5.back(), 0.6 * v5[peak]);
    EXPECT_LT(v5.front(), v5[peak]);
  }
}

}  // namespace
}  // namespace seasweep::engine
