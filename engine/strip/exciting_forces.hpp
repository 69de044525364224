#pragma once
// Wave exciting forces of strip theory: Froude-Krylov and the STF diffraction approximation,
// with the speed and end terms (docs/theory/strip-theory.md §4), and the Froude-Krylov surge force (§7).
#include <Eigen/Core>
#include <complex>
#include <optional>
#include <vector>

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

// One strip's wave exciting force per unit wave amplitude and unit length, at the phase reference
// x = 0 (the value at x is the value times exp(-i k_x x)): Froude-Krylov and the STF diffraction
// quantity D_J (docs/theory/strip-theory.md §4). Roll moments are about O (the waterline point on the
// centreplane). wave_excitation integrates these along the strips, and the sectional loads take
// the same values (engine/loads/sectional_excitation.hpp), so that they integrate to exactly the
// forces of the equations of motion.
struct SectionalExcitation {
  std::complex<double> froude_krylov_surge;  // x force of the incident pressure (Gauss's theorem)
  std::complex<double> froude_krylov_sway, froude_krylov_heave, froude_krylov_roll;
  std::complex<double> froude_krylov_pitch_surge;  // moment about y of that x force, int z dF_x
  std::complex<double> diffraction_sway, diffraction_heave, diffraction_roll;  // D_2, D_3, D_4
};

// The sectional force of one strip's section (its span is not used).
SectionalExcitation sectional_wave_force(const StripWaveSection& strip, const IncidentWave& wave,
                                         double density, double gravity);

struct WaveExcitation {
  Vector6cd froude_krylov = Vector6cd::Zero();  // modes 1..6 at indices 0..5, per unit wave amplitude
  Vector6cd diffraction = Vector6cd::Zero();    // surge diffraction is neglected (index 0 stays 0)
  std::vector<SectionalExcitation> sections;    // per strip, what the forces integrate
  Vector6cd total() const { return froude_krylov + diffraction; }
};

WaveExcitation wave_excitation(const WaveExcitationInput& input);

// The quadrature the excitation uses, shared with the sectional loads so that they integrate to
// the very forces of the equations of motion (docs/theory/sea-loads.md §5): two-point Gauss-Legendre per
// panel.
inline constexpr double kPanelGaussNode = 0.57735026918962576451;

// (e^u (u - 1) + 1) / u^2 = sum_{m>=2} (m-1) u^(m-2) / m!, the z-antiderivative kernel of z e^{kz}
// (u = kz); the series below |u| = 0.1 avoids the cancellation of the closed form.
double height_kernel(double u);

}  // namespace seasweep::engine
