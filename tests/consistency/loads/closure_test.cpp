// Closure of the sectional loads (docs/theory/sea-loads.md §5): the whole ship forward of its aft end carries
// minus the residuals of the equations of motion, so V2, V3, V4 and V6 vanish there to round-off when
// the sectional masses are the masses of the equations, with the same transom choice in both; STF's
// V5 there is exactly minus the whole-ship moment of the longitudinal forces the equations carry.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <tuple>

#include "engine/loads/sectional_excitation.hpp"
#include "engine/loads/sectional_loads.hpp"
#include "tests/support/loads_fixture.hpp"

namespace seasweep::engine {
namespace {

// Round-off of sums over ~20 strips and ~20 masses with terms up to 1e3 times the loads (the
// hydrostatic and inertia forces of the whole ship against the largest shear): about 1e-13.
constexpr double kClosureTolerance = 1e-9;
// A mass distribution that moves 10 % of the mass from the quarter-lengths to the ends leaves the
// whole-ship residual at several per cent of the largest load: far above round-off.
constexpr double kInconsistentResidual = 1e-3;
// STF's V5 at the aft end without the longitudinal-force moments: 2.4e-4 of the largest V5 at lambda/L = 2
// (Wigley, head seas, Fn 0.3), 5e-2 at 0.5; far above the closure tolerance either way.
constexpr double kUnclosedStfBending = 1e-5;

const std::vector<double> kRatios = {0.5, 1.0, 2.0};

const test::LoadsCase& wigley(bool end_terms) {
  static const test::LoadsCase with = [] {
    const Hull h = test::wigley_hull({}, 17, 7, 1025.0);
    return test::loads_case(h, test::displacement_masses(h), {180.0, 90.0, 135.0}, {0.0, 0.3}, kRatios, 12,
                            true);
  }();
  static const test::LoadsCase without = [] {
    const Hull h = test::wigley_hull({}, 17, 7, 1025.0);
    return test::loads_case(h, test::displacement_masses(h), {180.0, 90.0, 135.0}, {0.0, 0.3}, kRatios, 12,
                            false);
  }();
  return end_terms ? with : without;
}

using cd = std::complex<double>;

class Closure : public ::testing::TestWithParam<std::tuple<double, double, bool>> {};

TEST_P(Closure, LoadsAtTheAftEndVanishForConsistentSectionalMass) {
  const auto [heading, froude, end_terms] = GetParam();
  const test::LoadsCase& c = wigley(end_terms);
  // A viscous roll damping of the order of the potential one, split unevenly over the strips.
  const double viscous =
      0.05 * c.prepared.model.mass.i44 * std::sqrt(c.prepared.model.gravity / c.prepared.model.lpp);
  const std::vector<WavelengthState> states =
      test::solved_states(c.prepared, {heading, froude, 50.0}, kRatios, viscous);
  double worst = 0.0;
  for (const WavelengthState& s : states) {
    ASSERT_TRUE(s.computed);
    const SectionalLoads loads =
        test::closing(sectional_loads(c.prepared.model, c.ship.hull, c.prepared.table, c.masses, s), c, s);
    ASSERT_EQ(loads.cuts.size(), c.ship.hull.cuts_from_fp().size());
    worst = std::max(worst, closure_residual(loads));
    EXPECT_LT(closure_residual(loads), kClosureTolerance) << "lambda/L = " << s.wavelength_ratio;
    // Per component, against the largest load of its own kind along the hull.
    for (int v = 0; v < kLoadComponents; ++v) {
      double largest = 0.0;
      for (const LoadVector& l : loads.cuts) largest = std::max(largest, std::abs(l(v)));
      if (largest < 1e-12 * std::abs(loads.cuts[loads.cuts.size() / 2](kVerticalShear)) + 1e-300)
        continue;  // decoupled by symmetry
      EXPECT_LT(std::abs(loads.aft_end(v)), kClosureTolerance * largest)
          << "V" << v + 2 << " at lambda/L = " << s.wavelength_ratio;
    }
  }
  std::cout << "heading " << heading << ", Fn " << froude << (end_terms ? ", end terms" : "")
            << ": closure residual " << worst << '\n';
}

TEST(Closure, StfBendingMomentAtTheAftEndIsTheMomentOfTheLongitudinalForces) {
  // Without the correction the aft-end V5 is not small: STF's V5 does not close by itself, and the part
  // it lacks is exactly the whole-ship moment above (checked to round-off by the test before).
  const test::LoadsCase& c = wigley(false);
  for (const WavelengthState& s : test::solved_states(c.prepared, {180.0, 0.3, 50.0}, kRatios)) {
    const SectionalLoads loads =
        sectional_loads(c.prepared.model, c.ship.hull, c.prepared.table, c.masses, s);
    double largest = 0.0;
    for (const LoadVector& l : loads.cuts) largest = std::max(largest, std::abs(l(kVerticalBending)));
    std::cout << "lambda/L = " << s.wavelength_ratio << ": aft-end STF V5 / largest V5 "
              << std::abs(loads.aft_end(kVerticalBending)) / largest << '\n';
    EXPECT_GT(std::abs(loads.aft_end(kVerticalBending)), kUnclosedStfBending * largest);
  }
}

INSTANTIATE_TEST_SUITE_P(HeadingsSpeedsAndEndTerms, Closure,
                         ::testing::Combine(::testing::Values(180.0, 90.0, 135.0),
                                            ::testing::Values(0.0, 0.3), ::testing::Bool()));

TEST(Closure, HoldsWithStripsReachingTheExtremeStations) {
  // The motions and the loads share the hull's strips, so the switch of the end rule keeps closure.
  for (bool end_terms : {false, true}) {
    const Hull h = test::wigley_hull({}, 17, 7, 1025.0).with_strip_ends(StripEnds::extreme_stations);
    const test::LoadsCase c =
        test::loads_case(h, test::displacement_masses(h), {135.0}, {0.3}, kRatios, 12, end_terms);
    for (const WavelengthState& s : test::solved_states(c.prepared, {135.0, 0.3, 50.0}, kRatios)) {
      const SectionalLoads loads =
          test::closing(sectional_loads(c.prepared.model, c.ship.hull, c.prepared.table, c.masses, s), c, s);
      EXPECT_LT(closure_residual(loads), kClosureTolerance)
          << "lambda/L = " << s.wavelength_ratio << (end_terms ? ", end terms" : "");
    }
  }
}

TEST(Closure, FailsForAMassDistributionInconsistentWithTheEquations) {
  const test::LoadsCase& c = wigley(true);
  // Same total mass and LCG, but 10 % of it moved from the quarter-lengths to the ends: the mass
  // matrix of the equations no longer matches the masses the loads integrate.
  const std::size_t n = c.masses.size();
  std::vector<SectionMass> wrong = c.masses;
  const double moved = 0.1 * (wrong[n / 4].mass + wrong[3 * n / 4].mass) / 2.0;
  wrong[n / 4].mass -= moved, wrong[3 * n / 4].mass -= moved;
  wrong[1].mass += moved, wrong[n - 2].mass += moved;
  const std::vector<WavelengthState> states = test::solved_states(c.prepared, {135.0, 0.3, 50.0}, kRatios);
  for (const WavelengthState& s : states) {
    const SectionalLoads loads =
        test::closing(sectional_loads(c.prepared.model, c.ship.hull, c.prepared.table, wrong, s), c, s);
    std::cout << "inconsistent mass, lambda/L = " << s.wavelength_ratio << ": closure residual "
              << closure_residual(loads) << '\n';
    EXPECT_GT(closure_residual(loads), kInconsistentResidual) << "lambda/L = " << s.wavelength_ratio;
  }
}

TEST(Closure, FailsWhenTheLoadsAndTheEquationsMakeDifferentTransomChoices) {
  // Motions without the transom terms, loads of a model that has them: at speed the residual at the
  // stern is of the size of the loads themselves (docs/theory/sea-loads.md §5).
  const test::LoadsCase& with = wigley(true);
  const test::LoadsCase& without = wigley(false);
  const std::vector<WavelengthState> states =
      test::solved_states(without.prepared, {180.0, 0.3, 50.0}, {1.0});
  const SectionalLoads loads = test::closing(
      sectional_loads(with.prepared.model, with.ship.hull, with.prepared.table, with.masses, states[0]),
      without, states[0]);
  std::cout << "transom mismatch: closure residual " << closure_residual(loads) << '\n';
  EXPECT_GT(closure_residual(loads), kInconsistentResidual);
}

}  // namespace
}  // namespace seasweep::engine
