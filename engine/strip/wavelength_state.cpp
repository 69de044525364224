#include "engine/strip/wavelength_state.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "engine/errors.hpp"
#include "engine/strip/message_number.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;
using Matrix3cd = Eigen::Matrix<cd, 3, 3>;
using Vector3cd = Eigen::Matrix<cd, 3, 1>;

constexpr int kVertical[3] = {0, 2, 4};  // surge, heave, pitch
constexpr int kLateral[3] = {1, 3, 5};   // sway, roll, yaw
// Relative residual above which a 3x3 solve counts as failed (a singular system).
constexpr double kSolveResidual = 1e-8;

// cos and sin of a heading in degrees, exact at multiples of 90 degrees so that head, beam and
// following seas carry no round-off forcing into the decoupled modes.
std::pair<double, double> heading_cos_sin(double heading_deg) {
  const double quarter = heading_deg / 90.0;
  if (quarter == std::round(quarter)) {
    const int q = ((static_cast<int>(std::round(quarter)) % 4) + 4) % 4;
    constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0}, kSin[4] = {0.0, 1.0, 0.0, -1.0};
    return {kCos[q], kSin[q]};
  }
  const double mu = heading_deg * std::numbers::pi / 180.0;
  return {std::cos(mu), std::sin(mu)};
}

void solve3(const Matrix6cd& equations, const Vector6cd& force, const int (&modes)[3], Vector6cd& eta) {
  Matrix3cd a;
  Vector3cd b;
  for (int i = 0; i < 3; ++i) {
    b(i) = force(modes[i]);
    for (int j = 0; j < 3; ++j) a(i, j) = equations(modes[i], modes[j]);
  }
  const Eigen::FullPivLU<Matrix3cd> lu(a);
  const Vector3cd x = lu.solve(b);
  if (!x.allFinite() || (a * x - b).norm() > kSolveResidual * (a.norm() * x.norm() + b.norm())) {
    throw NumericalError("singular equations of motion");
  }
  for (int i = 0; i < 3; ++i) eta(modes[i]) = x(i);
}

}  // namespace

std::vector<WavelengthState> assemble_wavelengths(const StripModel& model, const SectionTable& table,
                                                  const Condition& condition,
                                                  const std::vector<double>& ratios,
                                                  const WavelengthOptions& options,
                                                  std::vector<std::string>& warnings) {
  if (table.section_count() != model.spans.size()) {
    throw ModelError("section table", "has " + std::to_string(table.section_count()) + " sections for " +
                                          std::to_string(model.spans.size()) + " strips");
  }
  const double g = model.gravity;
  const double speed = condition.froude_number * std::sqrt(g * model.lpp);  // V = Fn sqrt(g Lpp)
  const auto [cos_mu, sin_mu] = heading_cos_sin(condition.heading_deg);
  const double omega_scale = std::sqrt(model.lpp / g);
  const std::size_t ns = model.spans.size();

  std::vector<WavelengthState> states(ratios.size());
  // Inputs reused by every wavelength: only their per-wavelength fields change (issue #17).
  StripRadiationInput radiation_input{
      model.spans, std::vector<SectionCoefficients>(ns), 0.0, speed, model.transom_strip, model.transom_x};
  WaveExcitationInput excitation_input{std::vector<StripWaveSection>(ns),
                                       {},
                                       model.density,
                                       g,
                                       speed,
                                       model.transom_strip,
                                       model.transom_x,
                                       model.options.surge_pressure_pitch_moment};
  std::vector<cd> diffraction(model.options.surge == SurgeModel::strip_pressure ? ns : 0);
  for (std::size_t w = 0; w < ratios.size(); ++w) {
    WavelengthState& st = states[w];
    st.wavelength_ratio = ratios[w];
    st.speed = speed;
    IncidentWave& wave = st.wave;
    wave.wavenumber = 2.0 * std::numbers::pi / (ratios[w] * model.lpp);
    wave.wave_frequency = std::sqrt(g * wave.wavenumber);
    // P-frame: the wave-number vector is -k (cos mu, sin mu) (docs/theory/strip-theory.md §1).
    wave.kx = -wave.wavenumber * cos_mu;
    wave.ky = -wave.wavenumber * sin_mu;
    // omega_e = omega_0 - omega_0^2 V cos(mu) / g (docs/conventions.md).
    wave.encounter_frequency = wave.wave_frequency - wave.wavenumber * speed * cos_mu;
    st.eta.setConstant(cd(std::nan(""), std::nan("")));

    const double omega = wave.encounter_frequency, omega_nd = std::abs(omega) * omega_scale;
    st.low_frequency = omega_nd < options.low_encounter_frequency;
    if (omega_nd < options.minimum_encounter_frequency) {
      warnings.push_back("lambda/L = " + message_number(ratios[w]) +
                         ": |omega_e| sqrt(L/g) = " + message_number(omega_nd) + " is below " +
                         message_number(options.minimum_encounter_frequency) +
                         "; the speed terms divide by omega_e, so this wavelength is not computed (NaN)");
      continue;
    }
    st.computed = true;
    st.sections.resize(ns);
    for (std::size_t s = 0; s < ns; ++s) {
      SectionState& sec = st.sections[s];
      table.at(s, std::abs(omega), sec);
      if (omega < 0.0) {  // Re{X e^{i w t}} at w < 0 is the conjugate problem at |w|
        sec.psi_sway = sec.psi_sway.conjugate();
        sec.psi_heave = sec.psi_heave.conjugate();
        sec.psi_roll = sec.psi_roll.conjugate();
        for (ModePotentials& p : sec.offset_potentials)
          p = {std::conj(p.sway), std::conj(p.heave), std::conj(p.roll)};
      }
      radiation_input.sections[s] = sec.coefficients;
      excitation_input.strips[s] = {model.spans[s], &table.panels(s), &sec.psi_sway, &sec.psi_heave,
                                    &sec.psi_roll};
    }
    radiation_input.omega = omega;
    st.radiation = radiation_matrix(radiation_input);
    st.radiation(0, 0) =
        omega * omega * model.surge_added_mass;  // A11 (docs/theory/strip-theory.md §7), B11 = 0
    excitation_input.wave = wave;
    st.excitation = wave_excitation(excitation_input);
    if (model.options.surge == SurgeModel::strip_pressure) {  // the manual's eq. 8 (docs/theory/surge.md)
      // -i omega_0 E of each section from its D_3 (docs/theory/surge.md §5).
      for (std::size_t s = 0; s < ns; ++s) {
        diffraction[s] = heave_diffraction_potential_factor(table.panels(s), st.sections[s].psi_heave,
                                                            st.excitation.sections[s].diffraction_heave, wave,
                                                            model.density);
      }
      const SurgeCoupling c =
          surge_coupling(model.surge_surface, st.sections, diffraction, wave, model.density, speed);
      st.radiation(0, 2) = c.heave;
      st.radiation(0, 4) = c.pitch;
      st.excitation.diffraction(0) = c.diffraction;
    }
    // (-omega^2 M - T + C) eta = F (docs/theory/strip-theory.md §2).
    st.equations =
        (-omega * omega * model.mass_matrix).cast<cd>() - st.radiation + model.restoring.cast<cd>();
  }
  return states;
}

void solve_vertical(WavelengthState& state) {
  solve3(state.equations, state.excitation.total(), kVertical, state.eta);
}

void solve_lateral(WavelengthState& state, double viscous_roll_damping) {
  Matrix6cd equations = state.equations;
  // A viscous damping moment -B44v d(eta4)/dt adds + i omega B44v to the roll equation.
  equations(3, 3) += cd(0.0, state.wave.encounter_frequency * viscous_roll_damping);
  state.viscous_roll_damping = viscous_roll_damping;
  solve3(equations, state.excitation.total(), kLateral, state.eta);
}

double roll_amplitude(const WavelengthState& state, double wave_slope) {
  // eta4 is per unit wave amplitude; per wave slope it is eta4 / k, and the actual amplitude is
  // that times the slope pi / INWSTP (docs/theory/README.md §3).
  return std::abs(state.eta(3)) / state.wave.wavenumber * wave_slope;
}

}  // namespace seasweep::engine
