#pragma once
// Wave exciting forces of strip theory: Froude-Krylov and the STF diffraction approximation,
// with the speed and end terms (docs/theory/strip-theory.md §4), and the Froude-Krylov surge force (§7).
#include <complex>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/section/panel_geometry.hpp"
#include "engine/strip/strip_integrals.hpp"

namespace seasweep::engine {

using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

// One strip: its span, its section's starboard hull panels (normals into the fluid) and the 2-D
// radiation potentials per unit velocity at the panel midpoints, at the encounter frequency.
struct StripWaveSection {
  StripSpan span;
  const std::vector<Panel>* panels = nullptr;
  const Eigen::VectorXcd* psi_sway = nullptr;
  const Eigen::VectorXcd* psi_heave = nullptr;
  const Eigen::VectorXcd* psi_roll = nullptr;
};

// A regular incident wave of unit amplitude, zeta = exp(-i (k_x x + k_y y)) in the frame of the
// strips (P-frame: (k_x, k_y) = -k (cos mu, sin mu)), seen at the encounter frequency omega.
struct IncidentWave {
  double wave_frequency = 0.0;  // omega_0 (rad/s)
  double wavenumber = 0.0;      // k = omega_0^2 / g
  double kx = 0.0, ky = 0.0;
  double encounter_frequency = 0.0;  // omega, signed; must not be 0
};

struct WaveExcitationInput {
  std::vector<StripWaveSection> strips;
  IncidentWave wave;
  double density = 0.0;
  double gravity = 0.0;
  double inflow_speed = 0.0;  // W_x (P-frame: +V)
  std::optional<std::size_t> transom_strip;
  double transom_x = 0.0;
  // ModelOptions::surge_pressure_pitch_moment: F5 gains the pitch moment of the surge pressure.
  bool surge_pressure_pitch_moment = false;
};

struct WaveExcitation {
  Vector6cd froude_krylov = Vector6cd::Zero();  // modes 1..6 at indices 0..5, per unit wave amplitude
  Vector6cd diffraction = Vector6cd::Zero();    // surge diffraction is neglected (index 0 stays 0)
  Vector6cd total() const { return froude_krylov + diffraction; }
};

WaveExcitation wave_excitation(const WaveExcitationInput& input);

// The quadrature the excitation uses, shared with the sectional loads so that they integrate to
// the very forces of the equations of motion (docs/theory/sea-loads.md §5): two-point Gauss-Legendre per panel.
inline constexpr double kPanelGaussNode = 0.57735026918962576451;

// (e^u (u - 1) + 1) / u^2 = sum_{m>=2} (m-1) u^(m-2) / m!, the z-antiderivative kernel of z e^{kz}
// (u = kz); the series below |u| = 0.1 avoids the cancellation of the closed form.
double height_kernel(double u);

}  // namespace seasweep::engine
