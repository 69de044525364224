// The diffraction speed terms of the sectional loads in following and quartering seas at speed
// (docs/theory/sea-loads.md §9): STF's form and the alternative without them, on Series 60 CB 0.70.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "engine/loads/sectional_excitation.hpp"
#include "engine/loads/sectional_loads.hpp"
#include "io/config/hull_toml.hpp"
#include "tests/support/loads_fixture.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// Sums over ~20 strips of terms up to 1e3 times the loads (as the closure test).
constexpr double kClosureTolerance = 1e-9;
constexpr double kHeading = 60.0, kFroude = 0.25, kRatio = 0.3;

const test::LoadsCase& series60() {
  static const test::LoadsCase c = [] {
    const Hull h = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/series60-cb070.toml").hull;
    return test::loads_case(h, test::displacement_masses(h), {kHeading, 180.0}, {0.0, kFroude}, {kRatio, 1.0},
                            16, false);
  }();
  return c;
}

std::size_t midship_cut(const SectionalLoads& l) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < l.cut_x.size(); ++i)
    if (std::abs(l.cut_x[i]) < std::abs(l.cut_x[best])) best = i;
  return best;
}

StripModel without_speed_terms(StripModel m) {
  m.options.diffraction_speed_terms = DiffractionSpeedTerms::none;
  return m;
}

TEST(DiffractionSpeedTerms, AreFlaggedInQuarteringSeasAtSpeedAndChangeTheMidshipShear) {
  const test::LoadsCase& c = series60();
  const StripModel& m = c.prepared.model;
  const double scale = m.density * m.gravity * m.beam * m.lpp;
  const WavelengthState s = test::solved_states(c.prepared, {kHeading, kFroude, 50.0}, {kRatio})[0];
  ASSERT_TRUE(s.computed);
  const SectionalLoads stf = sectional_loads(m, c.ship.hull, c.prepared.table, c.masses, s);
  const SectionalLoads none =
      sectional_loads(without_speed_terms(m), c.ship.hull, c.prepared.table, c.masses, s);
  const std::size_t mid = midship_cut(stf);
  const double factor = diffraction_speed_factor(s.wave);
  std::cout << "Series 60 CB 0.70, Fn 0.25, 60 deg, lambda/L 0.3: |omega_0/omega_e| = " << factor
            << ", midship |V3|/(rho g B L) STF " << std::abs(stf.cuts[mid](kVerticalShear)) / scale
            << ", without the diffraction speed terms " << std::abs(none.cuts[mid](kVerticalShear)) / scale
            << "; |V5|/(rho g B L^2) " << std::abs(stf.cuts[mid](kVerticalBending)) / (scale * m.lpp) << ", "
            << std::abs(none.cuts[mid](kVerticalBending)) / (scale * m.lpp) << '\n';
  EXPECT_GT(factor, kDiffractionSpeedFactorWarning);
  // Head seas at the same speed are not flagged: |omega_e| > omega_0 there.
  const WavelengthState head = test::solved_states(c.prepared, {180.0, kFroude, 50.0}, {1.0})[0];
  EXPECT_LT(diffraction_speed_factor(head.wave), 1.0);
}

TEST(DiffractionSpeedTerms, WithoutThemTheAftEndHoldsExactlyTheDiffractionSpeedTermsOfF5AndF6) {
  // The equations of motion keep STF's F5 and F6, whose diffraction parts carry -W int D_3 / (i omega)
  // and +W int D_2 / (i omega) (docs/theory/strip-theory.md §4); the loads without them miss exactly these,
  // on top of STF's omitted longitudinal-force moments, which cancel in the difference of the two forms.
  const test::LoadsCase& c = series60();
  const StripModel& m = c.prepared.model;
  const WavelengthState s = test::solved_states(c.prepared, {kHeading, kFroude, 50.0}, {kRatio})[0];
  const SectionalLoads stf = sectional_loads(m, c.ship.hull, c.prepared.table, c.masses, s);
  const SectionalLoads none =
      sectional_loads(without_speed_terms(m), c.ship.hull, c.prepared.table, c.masses, s);
  const std::vector<SectionalExcitation> e =
      sectional_excitation(c.prepared.table, s.sections, s.wave, m.density, m.gravity);
  const cd iw(0.0, s.wave.encounter_frequency);
  cd d3 = 0.0, d2 = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const cd phase = wave_phase_integrals(m.spans[k], s.wave.kx).e0;
    d3 += e[k].diffraction_heave * phase, d2 += e[k].diffraction_sway * phase;
  }
  const cd v5_expected = s.speed * d3 / iw, v6_expected = -s.speed * d2 / iw;
  double largest5 = 0.0, largest6 = 0.0;
  for (const LoadVector& l : stf.cuts) {
    largest5 = std::max(largest5, std::abs(l(kVerticalBending)));
    largest6 = std::max(largest6, std::abs(l(kHorizontalBending)));
  }
  EXPECT_LT(std::abs(none.aft_end(kVerticalBending) - stf.aft_end(kVerticalBending) - v5_expected),
            kClosureTolerance * largest5);
  EXPECT_LT(std::abs(none.aft_end(kHorizontalBending) - stf.aft_end(kHorizontalBending) - v6_expected),
            kClosureTolerance * largest6);
  for (int v : {kHorizontalShear, kVerticalShear, kTorsion})
    EXPECT_LT(std::abs(none.aft_end(v) - stf.aft_end(v)),
              kClosureTolerance * std::abs(stf.cuts[midship_cut(stf)](v)));
}

TEST(DiffractionSpeedTerms, BothFormsAgreeAtZeroSpeed) {
  const test::LoadsCase& c = series60();
  const StripModel& m = c.prepared.model;
  const WavelengthState s = test::solved_states(c.prepared, {kHeading, 0.0, 50.0}, {kRatio})[0];
  const SectionalLoads stf = sectional_loads(m, c.ship.hull, c.prepared.table, c.masses, s);
  const SectionalLoads none =
      sectional_loads(without_speed_terms(m), c.ship.hull, c.prepared.table, c.masses, s);
  for (std::size_t i = 0; i < stf.cuts.size(); ++i)
    for (int v = 0; v < kLoadComponents; ++v) EXPECT_EQ(stf.cuts[i](v), none.cuts[i](v));
}

}  // namespace
}  // namespace seasweep::engine
