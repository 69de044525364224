// The pressures integrate to the forces of strip theory (docs/theory/pressure.md §4): over a section to the
// sectional vertical force of docs/theory/sea-loads.md §3, over the hull to F3 and F5; at the waterline in
// long waves they tend to rho g times the relative wave elevation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <tuple>
#include <utility>

#include "engine/loads/hull_pressure.hpp"
#include "engine/loads/sectional_excitation.hpp"
#include "tests/support/loads_fixture.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// The pressures are integrated by the trapezoidal rule over the 8 segments between offsets, the
// forces over the panels by the rules of the section solver; at speed the pressure's d/dx is the
// section integral's (hull_pressure.cpp), so what is left is that quadrature difference, second
// order in the offset spacing: measured 0.65 % at Fn 0 and 0.84 % at Fn 0.2 (encounter frequency
// up to 6.8 rad/s), 0.17 % and 0.25 % with 17 offsets, independent of the station spacing.
constexpr double kSectionTolerance = 0.01;
// The strip diffraction potential varies steeply near the waterline and the keel; the trapezoidal
// rule over 9 offsets misses D_3 by 8 % at lambda/L = 0.5 and 3 % at 2, while the same potential at
// the panel midpoints reproduces it to 3e-5 (section_diffraction_test.cpp): a quadrature bound.
constexpr double kStripDiffractionTolerance = 0.1;
// The uniform diffraction pressure integrates to the sectional diffraction force by construction.
constexpr double kRoundOff = 1e-12;
// Over the hull the station values stand for their strips (midpoint rule in x) where the strip
// model integrates the wave phase exactly: measured 0.70 % (F3, head seas, lambda/L = 1), 0.19 %
// with 33 stations; the speed terms telescope to the strip model's end jumps and transom term.
constexpr double kHullTolerance = 0.01;

const std::vector<double> kRatios = {1.0, 2.0};

const test::LoadsCase& wigley() {
  static const test::LoadsCase c = [] {
    const Hull h = test::wigley_hull({}, 17, 9, 1025.0);
    return test::loads_case(h, test::displacement_masses(h), {180.0, 135.0}, {0.0, 0.2},
                            {0.5, 1.0, 2.0, 10.0, 40.0}, 14, true);
  }();
  return c;
}

std::vector<int> all_sections(const Hull& h) {
  std::vector<int> out;
  for (std::size_t s = 0; s < h.strips().size(); ++s) out.push_back(static_cast<int>(s + 1));
  return out;
}

// -int_C p n3 dl over both sides, the trapezoidal rule between the offset points; n3 dl = dy along
// the starboard contour in the manual's order (normal into the fluid).
template <class Part>
cd vertical_force(const std::vector<PressurePoint>& points, const std::vector<PointPressure>& p,
                  std::size_t strip, Part part) {
  cd sum = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const PressurePoint &a = points[i], &b = points[i + 1];
    if (a.strip != strip || b.strip != strip || a.port != b.port) continue;
    if (a.offset + 1 != b.offset) continue;
    const double dy = std::abs(b.y) - std::abs(a.y);
    sum -= 0.5 * (part(p[i]) + part(p[i + 1])) * dy;
  }
  // The port half starts at the first off-centreplane point; its centreplane end is the starboard's.
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PressurePoint& a = points[i];
    if (a.strip != strip || !a.port) continue;
    const bool last_port = i + 1 == points.size() || points[i + 1].strip != strip || !points[i + 1].port;
    if (!last_port) continue;
    // The segment from the last port point to the keel point on the centreplane (a starboard point).
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (points[j].strip == strip && !points[j].port && points[j].offset == a.offset + 1) {
        sum -= 0.5 * (part(p[i]) + part(p[j])) * (std::abs(points[j].y) - std::abs(a.y));
      }
    }
  }
  return sum;
}

struct Expected {
  cd froude_krylov, diffraction, radiation, hydrostatic;
};

// The sectional vertical force of docs/theory/sea-loads.md §3 at the station of `strip`, with dG/dx and
// d(D/(i w))/dx by central differences of the sectional coefficients (product rule for p_k), zero
// beyond the end stations. At a free-end strip the pressures take the whole jump to zero (the strip
// model's), this reference half of it: the sections are checked near midship, the ends through
// the hull integral.
Expected sectional_force(const test::LoadsCase& c, const WavelengthState& s, std::size_t strip) {
  const Hull& hull = c.ship.hull;
  const StripModel& m = c.prepared.model;
  const std::vector<SectionalExcitation> e =
      sectional_excitation(c.prepared.table, s.sections, s.wave, m.density, m.gravity);
  const double origin = m.hydrostatics.origin_from_fp, omega = s.wave.encounter_frequency, w = s.speed;
  const cd iw(0.0, omega);
  const auto xs = [&](std::size_t station) { return hull.stations()[station].x_from_fp - origin; };
  const std::size_t n = hull.strips().size(), st = hull.strips()[strip].station;
  const double x = xs(st), dx = xs(st + 1) - xs(st - 1);
  const auto pi33 = [&](std::size_t k) {
    return cd(-s.sections[k].coefficients.b33, -omega * s.sections[k].coefficients.a33);
  };
  const auto d3 = [&](std::size_t k) {
    return e[k].diffraction_heave * std::exp(cd(0.0, -s.wave.kx * xs(hull.strips()[k].station))) / iw;
  };
  const bool transom = m.transom_strip && *m.transom_strip == strip;
  const cd pi_f = strip > 0 ? pi33(strip - 1) : 0.0,
           pi_a = transom ? pi33(strip) : (strip + 1 < n ? pi33(strip + 1) : 0.0);
  const cd d_f = strip > 0 ? d3(strip - 1) : 0.0;
  const cd d_a = transom ? d3(strip) * std::exp(cd(0.0, -s.wave.kx * (xs(st + 1) - x)))
                         : (strip + 1 < n ? d3(strip + 1) : 0.0);
  const cd dpi = (pi_a - pi_f) / dx;
  const cd p5 = -x - w / iw;
  const Vector6cd& eta = s.eta;
  const double beam =
      2.0 * section_properties(hull.stations()[st].offsets, hull.stations()[st].kind).half_beam;
  Expected out;
  out.froude_krylov = e[strip].froude_krylov_heave * std::exp(cd(0.0, -s.wave.kx * x));
  out.diffraction = iw * d3(strip) + w * (d_a - d_f) / dx;
  // f^H_3 = i w G3 + W dG3/dx, G3 = Pi33 (eta3 + p5 eta5), dG3/dx = dPi33/dx (eta3 + p5 eta5) - Pi33 eta5.
  out.radiation =
      iw * pi33(strip) * (eta(2) + p5 * eta(4)) + w * (dpi * (eta(2) + p5 * eta(4)) - pi33(strip) * eta(4));
  out.hydrostatic = -m.density * m.gravity * beam * (eta(2) - x * eta(4));
  return out;
}

class SectionForce : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(SectionForce, PressuresIntegrateToTheSectionalVerticalForceNearMidship) {
  const auto [heading, froude] = GetParam();
  const test::LoadsCase& c = wigley();
  const StripModel& m = c.prepared.model;
  const std::size_t mid = c.ship.hull.strips().size() / 2;
  const std::vector<PressurePoint> points =
      pressure_points(m, c.ship.hull, {static_cast<int>(mid), static_cast<int>(mid + 1)});
  double worst_radiation = 0.0, worst_total = 0.0;
  for (const WavelengthState& s : test::solved_states(c.prepared, {heading, froude, 50.0}, kRatios)) {
    const std::vector<PointPressure> p = hull_pressures(m, c.ship.hull, c.prepared.table, s, points);
    for (std::size_t strip : {mid - 1, mid}) {
      const Expected f = sectional_force(c, s, strip);
      const cd fk = vertical_force(points, p, strip, [](const PointPressure& q) { return q.incident; });
      const cd dif = vertical_force(points, p, strip, [](const PointPressure& q) { return q.diffraction; });
      const cd rad = vertical_force(points, p, strip, [](const PointPressure& q) { return q.radiation; });
      const cd hs = vertical_force(points, p, strip, [](const PointPressure& q) { return q.hydrostatic; });
      const cd total = f.froude_krylov + f.diffraction + f.radiation + f.hydrostatic;
      // The size of the sectional forces: the components largely cancel in the total.
      const double scale = std::abs(f.froude_krylov) + std::abs(f.diffraction) + std::abs(f.radiation) +
                           std::abs(f.hydrostatic);
      EXPECT_NEAR(std::abs(dif - f.diffraction), 0.0, kRoundOff * scale) << "uniform diffraction";
      EXPECT_NEAR(std::abs(hs - f.hydrostatic), 0.0, kRoundOff * scale) << "hydrostatic part";
      EXPECT_LT(std::abs(fk - f.froude_krylov), kSectionTolerance * scale)
          << "incident, lambda/L = " << s.wavelength_ratio;
      EXPECT_LT(std::abs(rad - f.radiation), kSectionTolerance * scale)
          << "radiation, lambda/L = " << s.wavelength_ratio;
      EXPECT_LT(std::abs(fk + dif + rad + hs - total), kSectionTolerance * scale)
          << "total, lambda/L = " << s.wavelength_ratio;
      worst_radiation = std::max(worst_radiation, std::abs(rad - f.radiation) / scale);
      worst_total = std::max(worst_total, std::abs(fk + dif + rad + hs - total) / scale);
    }
  }
  std::cout << "heading " << heading << ", Fn " << froude << ": radiation " << worst_radiation << ", total "
            << worst_total << " of the component sum (worst of the two sections)\n";
}

INSTANTIATE_TEST_SUITE_P(HeadAndObliqueSeas, SectionForce,
                         ::testing::Combine(::testing::Values(180.0, 135.0), ::testing::Values(0.0, 0.2)));

TEST(HullPressures, IntegrateOverTheHullToTheExcitingHeaveForceAndPitchMoment) {
  const test::LoadsCase& c = wigley();
  const StripModel& m = c.prepared.model;
  const std::vector<PressurePoint> points = pressure_points(m, c.ship.hull, all_sections(c.ship.hull));
  for (const auto& [heading, froude] : {std::pair{180.0, 0.0}, {180.0, 0.2}, {135.0, 0.0}, {135.0, 0.2}}) {
    double worst3 = 0.0, worst5 = 0.0;
    for (const WavelengthState& s : test::solved_states(c.prepared, {heading, froude, 50.0}, kRatios)) {
      const std::vector<PointPressure> p = hull_pressures(m, c.ship.hull, c.prepared.table, s, points);
      const std::vector<SectionalExcitation> e =
          sectional_excitation(c.prepared.table, s.sections, s.wave, m.density, m.gravity);
      cd f3 = 0.0, f5 = 0.0, surge_moment = 0.0;
      for (std::size_t k = 0; k < m.spans.size(); ++k) {
        const cd f =
            vertical_force(points, p, k, [](const PointPressure& q) { return q.incident + q.diffraction; });
        double xs = 0.0;  // the station's x
        for (const PressurePoint& q : points) {
          if (q.strip == k) xs = q.x;
        }
        f3 += f * m.spans[k].length();
        f5 += -xs * f * m.spans[k].length();
        if (m.options.surge_pressure_pitch_moment)  // a model switch, off by default
                                                    // (docs/theory/model-switches.md)
          surge_moment += e[k].froude_krylov_pitch_surge * wave_phase_integrals(m.spans[k], s.wave.kx).e0;
      }
      const Vector6cd F = s.excitation.total();
      EXPECT_LT(std::abs(f3 - F(2)), kHullTolerance * std::abs(F(2)))
          << "heading " << heading << ", Fn " << froude << ", lambda/L = " << s.wavelength_ratio;
      // The pressures act on the sections only; the z n1 moment of the surge pressure is not in them.
      EXPECT_LT(std::abs(f5 - (F(4) - surge_moment)), kHullTolerance * std::abs(F(4)))
          << "heading " << heading << ", Fn " << froude << ", lambda/L = " << s.wavelength_ratio;
      worst3 = std::max(worst3, std::abs(f3 - F(2)) / std::abs(F(2)));
      worst5 = std::max(worst5, std::abs(f5 - (F(4) - surge_moment)) / std::abs(F(4)));
    }
    std::cout << "heading " << heading << ", Fn " << froude << ": hull F3 " << worst3 << ", F5 " << worst5
              << " (worst relative error)\n";
  }
}

TEST(HullPressures, TendToRhoGTimesTheRelativeWaveElevationAtTheWaterlineInLongWaves) {
  const test::LoadsCase& c = wigley();
  const StripModel& m = c.prepared.model;
  const std::vector<PressurePoint> points = pressure_points(m, c.ship.hull, all_sections(c.ship.hull));
  const double rho_g = m.density * m.gravity;
  double previous = std::numeric_limits<double>::infinity();
  for (const WavelengthState& s : test::solved_states(c.prepared, {180.0, 0.2, 50.0}, {10.0, 40.0})) {
    const std::vector<PointPressure> p = hull_pressures(m, c.ship.hull, c.prepared.table, s, points);
    double deviation = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const PressurePoint& q = points[i];
      if (q.z != 0.0) continue;
      const cd zeta = std::exp(cd(0.0, -(s.wave.kx * q.x + s.wave.ky * q.y)));
      const cd relative = zeta - (s.eta(2) + q.y * s.eta(3) - q.x * s.eta(4));
      deviation = std::max(deviation, std::abs(p[i].total() / rho_g - relative));
    }
    // The radiation and diffraction pressures are O(k T ln(1/kT)) of rho g zeta_a: omega^2 psi with the
    // heave potential growing like ln(1/omega) at low frequency.
    const double kt = s.wave.wavenumber * 0.1875;
    std::cout << "lambda/L = " << s.wavelength_ratio << ": waterline deviation " << deviation
              << " (k T = " << kt << ")\n";
    EXPECT_LT(deviation, 1.5 * kt * std::log(1.0 / kt)) << "lambda/L = " << s.wavelength_ratio;
    EXPECT_LT(deviation, previous);
    previous = deviation;
  }
}

TEST(HullPressures, StripDiffractionIntegratesToTheSectionalDiffractionForce) {
  // Green's identity (docs/theory/strip-theory.md §4) makes -int p_D n3 dl = D_3 at zero speed; with the
  // trapezoidal rule over 9 offsets, within kStripDiffractionTolerance.
  const test::LoadsCase& c = wigley();
  const StripModel& m = c.prepared.model;
  const std::size_t mid = c.ship.hull.strips().size() / 2;
  const std::vector<PressurePoint> points = pressure_points(m, c.ship.hull, {static_cast<int>(mid + 1)});
  PressureOptions strip;
  strip.diffraction = DiffractionPressure::strip;
  for (double heading : {180.0, 135.0}) {
    for (const WavelengthState& s : test::solved_states(c.prepared, {heading, 0.0, 50.0}, {0.5, 1.0, 2.0})) {
      const std::vector<PointPressure> p = hull_pressures(m, c.ship.hull, c.prepared.table, s, points, strip);
      const Expected f = sectional_force(c, s, mid);
      const cd dif = vertical_force(points, p, mid, [](const PointPressure& q) { return q.diffraction; });
      std::cout << "lambda/L = " << s.wavelength_ratio << ": strip diffraction "
                << std::abs(dif - f.diffraction) / std::abs(f.diffraction) << " of D3\n";
      EXPECT_LT(std::abs(dif - f.diffraction), kStripDiffractionTolerance * std::abs(f.diffraction))
          << "lambda/L = " << s.wavelength_ratio;
    }
  }
}

}  // namespace
}  // namespace seasweep::engine
