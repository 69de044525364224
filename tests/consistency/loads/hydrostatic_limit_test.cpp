// Long-wave and sign checks of the vertical bending moment of a box barge with uniform mass.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include "engine/loads/sectional_excitation.hpp"
#include "engine/loads/sectional_loads.hpp"
#include "tests/support/loads_fixture.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

constexpr double kLength = 10.0, kBeam = 1.25, kDraft = 0.5;
constexpr int kStations = 20;  // 18 strips: the midship section is a cut
// What the scaled quasi-static model leaves: the point masses' own
// longitudinal spread and the variation of the sectional forces' phase across each strip; set at about
// twice the measured values (docs/validation-loads.md).
constexpr double kScaledTolerance = 0.01;

const test::LoadsCase& barge() {
  static const test::LoadsCase c = [] {
    const Hull h = test::box_barge_hull(kLength, kBeam, kDraft, kStations);
    // The quasi-static balance is wave following, which needs the Froude-Krylov surge moment in F5
    // (docs/theory/model-switches.md).
    ModelOptions wave_following;
    wave_following.surge_pressure_pitch_moment = true;
    return test::loads_case(h, test::displacement_masses(h), {180.0}, {0.0}, {1.0, 10.0, 20.0, 40.0}, 12,
                            false, wave_following);
  }();
  return c;
}

// Quasi-static hogging moment at x0 of a prismatic hull on [a, b] in the wave exp(-i k x): the
// ship takes the heave and pitch that balance the hydrostatic load q = rho g B (zeta - eta3 + x eta5),
// and V5 = -int_a^x0 (x0 - x) q dx (docs/theory/sea-loads.md §4, lever -(x - x0)).
cd quasi_static_bending(double a, double b, double x0, double k, double rho_g_beam) {
  const cd i(0.0, 1.0);
  // Antiderivatives of exp(-i k x) and x exp(-i k x).
  const auto e0 = [&](double x) { return std::exp(-i * k * x) / (-i * k); };
  const auto e1 = [&](double x) { return std::exp(-i * k * x) * (x / (-i * k) + 1.0 / (k * k)); };
  const double m0 = b - a, m1 = 0.5 * (b * b - a * a), m2 = (b * b * b - a * a * a) / 3.0;
  // Equilibrium: int q = 0 and int x q = 0 with q = rho g B (zeta - c0 - c1 x).
  const cd z0 = e0(b) - e0(a), z1 = e1(b) - e1(a);
  const cd c1 = (z1 * m0 - z0 * m1) / (m2 * m0 - m1 * m1), c0 = (z0 - c1 * m1) / m0;
  const cd w0 = e0(x0) - e0(a), w1 = e1(x0) - e1(a);
  const double n0 = x0 - a, n1 = 0.5 * (x0 * x0 - a * a), n2 = (x0 * x0 * x0 - a * a * a) / 3.0;
  const cd int_q = w0 - c0 * n0 - c1 * n1, int_xq = w1 - c0 * n1 - c1 * n2;
  return -rho_g_beam * (x0 * int_q - int_xq);
}

TEST(BoxBargeInLongHeadWaves, MidshipBendingMomentTendsToItsQuasiStaticValue) {
  const test::LoadsCase& c = barge();
  const StripModel& m = c.prepared.model;
  const std::size_t mid = c.ship.hull.cuts_from_fp().size() / 2;
  double previous = std::numeric_limits<double>::infinity();
  for (const WavelengthState& s : test::solved_states(c.prepared, {180.0, 0.0, 50.0}, {10.0, 20.0, 40.0})) {
    const SectionalLoads loads = sectional_loads(m, c.ship.hull, c.prepared.table, c.masses, s);
    ASSERT_NEAR(loads.cut_x[mid], 0.0, 1e-12);
    const cd expected = quasi_static_bending(m.spans.front().x_begin, m.spans.back().x_end, 0.0,
                                             s.wave.wavenumber, m.density * m.gravity * kBeam);
    const double error = std::abs(loads.cuts[mid](kVerticalBending) / expected - 1.0);
    // All sections are equal, so every vertical load but the wave force is rigid-body-shaped (c0 + c1 x)
    // and is absorbed by the balance: their part of V5 is the quasi-static moment scaled by the sectional
    // wave force (f^FK_3 + D_3) / (rho g B), with the Smith factor and the diffraction's -omega^2 a33 part.
    const std::vector<SectionalExcitation> e =
        sectional_excitation(c.prepared.table, s.sections, s.wave, m.density, m.gravity);
    const cd factor = (e[0].froude_krylov_heave + e[0].diffraction_heave) / (m.density * m.gravity * kBeam);
    // STF's V5 (STF70 eq. 68) has no moments of the longitudinal forces (docs/theory/sea-loads.md §7).
    const cd v5 = loads.cuts[mid](kVerticalBending);
    // Compared in phase with the quasi-static moment (the real part: crest amidships); the quadrature part
    // of V5 is a dynamic O(k) effect not in the quasi-static model, reported by the print below.
    const double scaled_error = std::abs((v5 / (factor * expected)).real() - 1.0);
    std::cout << "lambda/L = " << s.wavelength_ratio << ": V5 = " << v5 << ", quasi-static " << expected
              << ", relative difference " << error << "; against the scaled quasi-static value "
              << v5 / (factor * expected) << "\n";
    // The factor departs from 1 by k a33 / (rho B) ~ k B ln(1/kB) (the heave added mass grows like
    // ln(1/omega)).
    const double kb = s.wave.wavenumber * kBeam;
    EXPECT_LT(error, 1.5 * kb * std::log(1.0 / kb)) << "lambda/L = " << s.wavelength_ratio;
    EXPECT_LT(error, previous);
    EXPECT_LT(scaled_error, kScaledTolerance) << "lambda/L = " << s.wavelength_ratio;
    previous = error;
  }
}

TEST(BoxBargeWithACrestAmidships, IsHoggedWithPositiveV5) {
  // lambda = L with the crest at the origin (midship) at t = 0 and troughs at both ends: the forward
  // part is held up by the aft part, a bow-up moment on it, V5 > 0 (docs/conventions.md).
  const test::LoadsCase& c = barge();
  const StripModel& m = c.prepared.model;
  const std::size_t mid = c.ship.hull.cuts_from_fp().size() / 2;
  const WavelengthState s = test::solved_states(c.prepared, {180.0, 0.0, 50.0}, {1.0})[0];
  const SectionalLoads loads = sectional_loads(m, c.ship.hull, c.prepared.table, c.masses, s);
  const cd v5 = loads.cuts[mid](kVerticalBending);
  EXPECT_GT(v5.real(), 0.0) << v5;
  // The quasi-static moment says the same.
  EXPECT_GT(
      quasi_static_bending(m.spans.front().x_begin, m.spans.back().x_end, 0.0, s.wave.wavenumber, 1.0).real(),
      0.0);
  // The shear is antisymmetric about midship: V3 has opposite signs at the forward and aft quarter cuts.
  const std::size_t quarter = loads.cuts.size() / 4, three_quarters = loads.cuts.size() - 1 - quarter;
  EXPECT_LT(loads.cuts[quarter](kVerticalShear).real() * loads.cuts[three_quarters](kVerticalShear).real(),
            0.0);
}

}  // namespace
}  // namespace seasweep::engine
