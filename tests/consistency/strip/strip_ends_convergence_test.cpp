// The ends of the strip rule (engine/hull/hull.hpp, StripEnds; docs/theory/hull.md §1.1): with SMP's
// midpoint layout the half-spacings next to the extreme stations are left out, so the lateral wave
// forces of a hull with draft at its ends converge at first order in the station spacing; strips that
// reach the extreme stations make it second order.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>

#include "tests/support/loads_fixture.hpp"

namespace seasweep::engine {
namespace {

// Observed orders from 11/31/91 stations (docs/validation-loads.md §7): 0.98-0.99 with the midpoint
// layout; 1.73 (sway) and 2.02 (roll) with the extreme stations, the sway sequence being non-monotone
// (two O(h^2) parts of opposite sign). The bands separate first from second order.
constexpr double kFirstOrderAtMost = 1.3;
constexpr double kSecondOrderAtLeast = 1.6;
// With 11 stations the extreme-station error (against 91) is 2 % (sway) and 16 % (roll) of the midpoint
// one: at least four times smaller.
constexpr double kErrorReduction = 0.25;
constexpr double kRefinement = 3.0;
const std::array<int, 3> kStations = {11, 31, 91};

// Sway force and roll moment of the wave (Froude-Krylov + diffraction) on Wigley I in beam seas, Fn 0,
// lambda/L = 1.
std::array<std::complex<double>, 2> lateral_excitation(int stations, StripEnds ends) {
  constexpr double kHeading = 90.0, kRatio = 1.0;
  const Hull h = test::wigley_hull({}, stations, 9, 1025.0).with_strip_ends(ends);
  const test::LoadsCase c =
      test::loads_case(h, test::displacement_masses(h), {kHeading}, {0.0}, {kRatio}, 12, false);
  const WavelengthState s = test::solved_states(c.prepared, {kHeading, 0.0, 50.0}, {kRatio})[0];
  return {s.excitation.total()(1), s.excitation.total()(3)};
}

double observed_order(const std::array<std::array<std::complex<double>, 2>, 3>& f, int k) {
  return std::log(std::abs(f[0][k] - f[1][k]) / std::abs(f[1][k] - f[2][k])) / std::log(kRefinement);
}

TEST(StripEnds, LateralWaveForcesConvergeAtFirstOrderWithMidpointsAndSecondWithExtremeStations) {
  std::array<double, 2> coarse_error{};
  for (StripEnds ends : {StripEnds::midpoints, StripEnds::extreme_stations}) {
    std::array<std::array<std::complex<double>, 2>, 3> f;
    for (int i = 0; i < 3; ++i) f[i] = lateral_excitation(kStations[i], ends);
    const bool mid = ends == StripEnds::midpoints;
    std::cout << (mid ? "midpoints" : "extreme stations") << ": |F2| " << std::abs(f[0][0]) << ", "
              << std::abs(f[1][0]) << ", " << std::abs(f[2][0]) << " (order " << observed_order(f, 0)
              << "); |F4| " << std::abs(f[0][1]) << ", " << std::abs(f[1][1]) << ", " << std::abs(f[2][1])
              << " (order " << observed_order(f, 1) << ")\n";
    for (int k = 0; k < 2; ++k) {
      const double error = std::abs(f[0][k] - f[2][k]);  // 11 stations against 91
      if (mid) {
        EXPECT_LT(observed_order(f, k), kFirstOrderAtMost) << (k == 0 ? "sway" : "roll");
        coarse_error[k] = error;
      } else {
        EXPECT_GT(observed_order(f, k), kSecondOrderAtLeast) << (k == 0 ? "sway" : "roll");
        EXPECT_LT(error, kErrorReduction * coarse_error[k]) << (k == 0 ? "sway" : "roll");
      }
    }
  }
}

}  // namespace
}  // namespace seasweep::engine
