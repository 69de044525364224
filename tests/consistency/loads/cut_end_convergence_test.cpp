// Convergence of the shears and the torsion at an interior cut with the station spacing, at speed
// (docs/theory/sea-loads.md §7): the cut-end term takes Q = G + D/(i omega) at the cut, so the loads
// converge at second order.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>

#include "engine/loads/sectional_loads.hpp"
#include "tests/support/loads_fixture.hpp"

namespace seasweep::engine {
namespace {

// The observed order of a second-order quantity from 11/31/91 stations is 1.94-1.99
// (docs/validation-loads.md §6); a first-order one gives 0.9-1.2.
constexpr double kSecondOrder = 1.8;
constexpr double kRefinement = 3.0;  // 10, 30, 90 station spacings: x/L = 0.25 is a cut in all three
const std::array<int, 3> kStations = {11, 31, 91};

// Wigley I, sectional mass = displaced water, Fn 0.3, lambda/L = 1: the loads at the cut x/L = 0.25 from
// the FP for each heading.
std::vector<LoadVector> loads_at_quarter(int stations, const std::vector<double>& headings,
                                         StripEnds ends = StripEnds::midpoints) {
  constexpr double kFroude = 0.3, kRatio = 1.0;
  const Hull h = test::wigley_hull({}, stations, 9, 1025.0).with_strip_ends(ends);
  const test::LoadsCase c =
      test::loads_case(h, test::displacement_masses(h), headings, {kFroude}, {kRatio}, 16, false);
  std::vector<LoadVector> out;
  for (double heading : headings) {
    const WavelengthState s = test::solved_states(c.prepared, {heading, kFroude, 50.0}, {kRatio})[0];
    const SectionalLoads loads =
        sectional_loads(c.prepared.model, c.ship.hull, c.prepared.table, c.masses, s);
    const double x0 = 0.25 * h.lpp() - c.prepared.model.hydrostatics.origin_from_fp;
    std::size_t cut = loads.cut_x.size();
    for (std::size_t i = 0; i < loads.cut_x.size(); ++i)
      if (std::abs(loads.cut_x[i] - x0) < 1e-9) cut = i;
    if (cut == loads.cut_x.size()) {
      ADD_FAILURE() << "no cut at x/L = 0.25 with " << stations << " stations";
      out.push_back(LoadVector::Zero());
    } else {
      out.push_back(loads.cuts[cut]);
    }
  }
  return out;
}

// Observed order p of |V(h) - V(h/r)| / |V(h/r) - V(h/r^2)| = r^p.
double observed_order(const std::array<LoadVector, 3>& v, int component) {
  return std::log(std::abs(v[0](component) - v[1](component)) / std::abs(v[1](component) - v[2](component))) /
         std::log(kRefinement);
}

TEST(CutEndTerm, VerticalShearAtSpeedConvergesAtSecondOrderInHeadAndObliqueSeas) {
  const std::vector<double> headings = {180.0, 135.0};
  std::vector<std::vector<LoadVector>> by_count;
  for (int n : kStations) by_count.push_back(loads_at_quarter(n, headings));
  const double scale = 1025.0 * 9.80665 * 0.3 * 3.0;  // rho g B L of Wigley I
  for (std::size_t k = 0; k < headings.size(); ++k) {
    const std::array<LoadVector, 3> v = {by_count[0][k], by_count[1][k], by_count[2][k]};
    std::cout << "heading " << headings[k]
              << ": |V3|/(rho g B L) = " << std::abs(v[0](kVerticalShear)) / scale << ", "
              << std::abs(v[1](kVerticalShear)) / scale << ", " << std::abs(v[2](kVerticalShear)) / scale
              << "; observed order " << observed_order(v, kVerticalShear) << '\n';
    EXPECT_GE(observed_order(v, kVerticalShear), kSecondOrder) << "heading " << headings[k];
  }
}

TEST(CutEndTerm, LateralShearAndTorsionConvergeAtSecondOrderWithStripsToTheExtremeStations) {
  // With SMP's midpoint strips V2 and V4 are first order (0.96): the ends' half-spacings are left out,
  // not the cut (docs/theory/hull.md §1.1).
  const std::vector<double> headings = {135.0};
  std::array<LoadVector, 3> v;
  for (int i = 0; i < 3; ++i) v[i] = loads_at_quarter(kStations[i], headings, StripEnds::extreme_stations)[0];
  std::cout << "135 deg, strips to the extreme stations: observed order V2 "
            << observed_order(v, kHorizontalShear) << ", V3 " << observed_order(v, kVerticalShear) << ", V4 "
            << observed_order(v, kTorsion) << '\n';
  for (int component : {kHorizontalShear, kVerticalShear, kTorsion})
    EXPECT_GE(observed_order(v, component), kSecondOrder) << "V" << component + 2;
}

}  // namespace
}  // namespace seasweep::engine
