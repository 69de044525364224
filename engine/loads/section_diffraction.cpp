#include "engine/loads/section_diffraction.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "engine/errors.hpp"
#include "engine/section/green_function.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

Point2 mirror(Point2 p) { return {-p.y, p.z}; }

}  // namespace

std::vector<cd> diffraction_potential(const HalfContour& contour, SectionKind kind, const IncidentWave& wave,
                                      double density, double gravity, const CloseFitOptions& options,
                                      const std::vector<Point2>& points) {
  const double omega = wave.encounter_frequency;
  if (omega == 0.0 || !std::isfinite(omega))
    throw NumericalError("diffraction_potential: the encounter frequency must be finite and non-zero");
  // The radiation solve fixes the panels, the lid and the Gauss rule exactly as the table has them.
  const SectionSolution s = solve_section(contour, kind, std::abs(omega), density, gravity, options);
  const std::size_t nh = s.panels.size();
  const Eigen::Index n = static_cast<Eigen::Index>(nh + s.lid.size());
  const auto panel = [&](Eigen::Index j) -> const Panel& {
    return static_cast<std::size_t>(j) < nh ? s.panels[static_cast<std::size_t>(j)]
                                            : s.lid[static_cast<std::size_t>(j) - nh];
  };
  // docs/theory/frank-close-fit.md §4: normal-velocity influence of the symmetric and antisymmetric source
  // pairs.
  Eigen::MatrixXcd a_sym(n, n), a_anti(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& field = panel(i);
    const Point2 mn{-field.normal.y, field.normal.z};
    for (Eigen::Index j = 0; j < n; ++j) {
      const SourceIntegral direct = source_panel_integral(panel(j), field.mid, s.wavenumber, s.rule, i == j);
      const SourceIntegral mirrored =
          source_panel_integral(panel(j), mirror(field.mid), s.wavenumber, s.rule);
      const cd d1 = field.normal.y * direct.dy + field.normal.z * direct.dz;
      const cd d2 = mn.y * mirrored.dy + mn.z * mirrored.dz;
      const double diagonal = i == j ? 0.5 : 0.0;
      a_sym(i, j) = diagonal + (d1 + d2) / kTwoPi;
      a_anti(i, j) = diagonal + (d1 - d2) / kTwoPi;
    }
  }
  // docs/theory/pressure.md §2.3: the even part cos(k_y y) and the odd part -i sin(k_y y) of phi_I, each with
  // -d phi_I / dn on the hull midpoints and zero normal velocity on the lid
  // (docs/theory/frank-close-fit.md §6).
  const double k = wave.wavenumber, ky = wave.ky;
  const cd amplitude(0.0, gravity / wave.wave_frequency);  // i g / omega_0
  Eigen::VectorXcd rhs_even = Eigen::VectorXcd::Zero(n), rhs_odd = Eigen::VectorXcd::Zero(n);
  for (std::size_t i = 0; i < nh; ++i) {
    const Panel& p = s.panels[i];
    const double e = std::exp(k * p.mid.z), c = std::cos(ky * p.mid.y), sn = std::sin(ky * p.mid.y);
    const Eigen::Index ii = static_cast<Eigen::Index>(i);
    rhs_even[ii] = -amplitude * e * (-ky * sn * p.normal.y + k * c * p.normal.z);
    rhs_odd[ii] = -amplitude * cd(0.0, -1.0) * e * (ky * c * p.normal.y + k * sn * p.normal.z);
  }
  // A motion at omega < 0 is the conjugate problem at |omega| (engine/strip/wavelength_state.cpp).
  const bool conjugate = omega < 0.0;
  if (conjugate) rhs_even = rhs_even.conjugate(), rhs_odd = rhs_odd.conjugate();
  const Eigen::VectorXcd sigma_even = Eigen::PartialPivLU<Eigen::MatrixXcd>(a_sym).solve(rhs_even);
  const Eigen::VectorXcd sigma_odd = Eigen::PartialPivLU<Eigen::MatrixXcd>(a_anti).solve(rhs_odd);
  if (!sigma_even.allFinite() || !sigma_odd.allFinite())
    throw NumericalError("diffraction_potential: non-finite source strengths");

  std::vector<cd> out;
  out.reserve(points.size());
  for (const Point2& q : points) {
    cd phi = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const cd direct = source_panel_potential(panel(j), q, s.wavenumber, s.rule);
      const cd mirrored = source_panel_potential(panel(j), mirror(q), s.wavenumber, s.rule);
      phi += sigma_even[j] * (direct + mirrored) + sigma_odd[j] * (direct - mirrored);
    }
    phi /= kTwoPi;
    out.push_back(conjugate ? std::conj(phi) : phi);
  }
  return out;
}

}  // namespace seasweep::engine
