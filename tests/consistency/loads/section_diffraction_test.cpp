// The 2-D diffraction potential of engine/loads/section_diffraction integrates, by Green's second
// identity, to STF's sectional diffraction force D_J (docs/theory/strip-theory.md §4) computed from the
// radiation potentials: rho i omega int_C phi_D n_J dl = D_J on the same panels.
#include "engine/loads/section_diffraction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/sample_hulls.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// The two sides are different discretisations of Green's identity on the same 48 panels (collocation
// at the midpoints, midpoint rule): measured 3e-5 in head seas and 0.45 % in beam seas at
// lambda/L = 0.5, where k_y b = 0.6 and the incident wave varies across each panel.
constexpr double kGreenIdentityTolerance = 0.01;

class GreenIdentity : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(GreenIdentity, DiffractionPotentialIntegratesToTheSectionalDiffractionForce) {
  const auto [heading_deg, ratio] = GetParam();
  const Hull hull = test::wigley_hull({}, 17, 9, 1025.0);
  const Station& st = hull.stations()[6];
  const double g = 9.80665, rho = 1025.0, mu = heading_deg * std::numbers::pi / 180.0;
  IncidentWave w;
  w.wavenumber = 2.0 * std::numbers::pi / (ratio * hull.lpp());
  w.wave_frequency = std::sqrt(g * w.wavenumber);
  w.kx = -w.wavenumber * std::cos(mu);
  w.ky = -w.wavenumber * std::sin(mu);
  w.encounter_frequency = w.wave_frequency;  // zero speed
  const CloseFitOptions options;
  const SectionSolution s = solve_section(st.offsets, st.kind, w.encounter_frequency, rho, g, options);
  std::vector<Point2> at;
  for (const Panel& p : s.panels) at.push_back(p.mid);
  for (const Panel& p : s.panels) at.push_back({-p.mid.y, p.mid.z});
  const std::vector<cd> phi = diffraction_potential(st.offsets, st.kind, w, rho, g, options, at);
  const std::size_t n = s.panels.size();
  const double k = w.wavenumber, ratio_y = w.ky / k;
  const cd iw(0.0, w.encounter_frequency);
  cd heave_force = 0.0, sway_force = 0.0, d3 = 0.0, d2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& p = s.panels[i];
    const Eigen::Index ii = static_cast<Eigen::Index>(i);
    // Port panel: normal (-n_y, n_z) at (-y, z).
    heave_force += rho * iw * (phi[i] + phi[n + i]) * p.normal.z * p.length;
    sway_force += rho * iw * (phi[i] - phi[n + i]) * p.normal.y * p.length;
    // docs/theory/strip-theory.md §4 as engine/strip/exciting_forces.cpp evaluates it.
    const double e = std::exp(k * p.mid.z) * p.length, c = std::cos(w.ky * p.mid.y),
                 sn = std::sin(w.ky * p.mid.y);
    d3 += s.psi_heave[ii] * (2.0 * p.normal.z * c - 2.0 * ratio_y * p.normal.y * sn) * e;
    d2 += s.psi_sway[ii] * cd(0.0, -2.0) * (p.normal.z * sn + ratio_y * p.normal.y * c) * e;
  }
  const double scale = rho * w.encounter_frequency * w.wave_frequency;
  d3 *= scale, d2 *= scale;
  EXPECT_LT(std::abs(heave_force - d3), kGreenIdentityTolerance * std::abs(d3))
      << heave_force << " vs " << d3;
  if (std::abs(std::sin(mu)) > 0.1) {
    EXPECT_LT(std::abs(sway_force - d2), kGreenIdentityTolerance * std::abs(d2))
        << sway_force << " vs " << d2;
  }
}

INSTANTIATE_TEST_SUITE_P(HeadingsAndWavelengths, GreenIdentity,
                         ::testing::Combine(::testing::Values(180.0, 135.0, 90.0),
                                            ::testing::Values(0.5, 2.0)));

}  // namespace
}  // namespace seasweep::engine
