#include "engine/strip/solve_condition.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/errors.hpp"
#include "engine/strip/exciting_forces.hpp"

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
  const double mu = heading_deg * M_PI / 180.0;
  return {std::cos(mu), std::sin(mu)};
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

Vector3cd solve3(const Matrix3cd& a, const Vector3cd& b) {
  const Eigen::FullPivLU<Matrix3cd> lu(a);
  const Vector3cd x = lu.solve(b);
  const double scale = a.norm() * x.norm() + b.norm();
  if (!x.allFinite() || (a * x - b).norm() > kSolveResidual * scale) throw NumericalError("singular equations of motion");
  return x;
}

}  // namespace

ConditionResult solve_condition(const StripModel& model, const SectionTable& table, const Condition& condition,
                                const std::vector<double>& wavelength_ratios, const SolveOptions& options) {
  ConditionResult r;
  r.condition = condition;
  const std::size_t nw = wavelength_ratios.size();
  r.motion.assign(nw * kDegreesOfFreedom, cd(std::nan(""), std::nan("")));
  r.wave_frequency.resize(nw);
  r.wavenumber.resize(nw);
  r.encounter_frequency.resize(nw);
  r.low_encounter_frequency.assign(nw, 0);
  try {
    if (table.section_count() != model.spans.size()) {
      throw ModelError("section table", "has " + std::to_string(table.section_count()) + " sections for " +
                                            std::to_string(model.spans.size()) + " strips");
    }
    const double g = model.gravity;
    const double speed = condition.froude_number * std::sqrt(g * model.lpp);  // V = Fn sqrt(g Lpp)
    const auto [cos_mu, sin_mu] = heading_cos_sin(condition.heading_deg);
    const double omega_scale = std::sqrt(model.lpp / g);
    const std::size_t ns = model.spans.size();

    std::vector<SectionState> states(ns);
    std::vector<SectionCoefficients> coefficients(ns);
    std::vector<StripWaveSection> wave_sections(ns);
    for (std::size_t w = 0; w < nw; ++w) {
      const double lambda = wavelength_ratios[w] * model.lpp;
      IncidentWave wave;
      wave.wavenumber = 2.0 * M_PI / lambda;
      wave.wave_frequency = std::sqrt(g * wave.wavenumber);
      // P-frame: the wave-number vector is -k (cos mu, sin mu) (strip-theory-stf.md §1).
      wave.kx = -wave.wavenumber * cos_mu;
      wave.ky = -wave.wavenumber * sin_mu;
      // omega_e = omega_0 - omega_0^2 V cos(mu) / g (conventions.md).
      wave.encounter_frequency = wave.wave_frequency - wave.wavenumber * speed * cos_mu;
      r.wave_frequency[w] = wave.wave_frequency;
      r.wavenumber[w] = wave.wavenumber;
      r.encounter_frequency[w] = wave.encounter_frequency;

      const double omega = wave.encounter_frequency, omega_nd = std::abs(omega) * omega_scale;
      if (omega_nd < options.low_encounter_frequency) r.low_encounter_frequency[w] = 1;
      if (omega_nd < options.minimum_encounter_frequency) {
        r.warnings.push_back("lambda/L = " + number(wavelength_ratios[w]) + ": |omega_e| sqrt(L/g) = " + number(omega_nd) +
                             " is below " + number(options.minimum_encounter_frequency) +
                             "; the speed terms divide by omega_e, so this wavelength is not computed (NaN)");
        continue;
      }
      for (std::size_t s = 0; s < ns; ++s) {
        states[s] = table.at(s, std::abs(omega));
        if (omega < 0.0) {
          states[s].psi_sway = states[s].psi_sway.conjugate();
          states[s].psi_heave = states[s].psi_heave.conjugate();
          states[s].psi_roll = states[s].psi_roll.conjugate();
        }
        coefficients[s] = states[s].coefficients;
        wave_sections[s] = {model.spans[s], &table.panels(s), &states[s].psi_sway, &states[s].psi_heave, &states[s].psi_roll};
      }

      Matrix6cd t = radiation_matrix({model.spans, coefficients, omega, speed, model.transom_strip, model.transom_x});
      t(0, 0) = omega * omega * model.surge_added_mass;  // A11 (strip-theory-stf.md §7), B11 = 0
      const WaveExcitation f = wave_excitation(
          {wave_sections, wave, model.density, g, speed, model.transom_strip, model.transom_x});
      const Matrix6cd lhs = (-omega * omega * model.mass_matrix).cast<cd>() - t + model.restoring.cast<cd>();
      const Vector6cd force = f.total();

      Eigen::Matrix<cd, 6, 1> eta;
      for (const int* modes : {kVertical, kLateral}) {
        Matrix3cd a;
        Vector3cd b;
        for (int i = 0; i < 3; ++i) {
          b(i) = force(modes[i]);
          for (int j = 0; j < 3; ++j) a(i, j) = lhs(modes[i], modes[j]);
        }
        const Vector3cd x = solve3(a, b);
        for (int i = 0; i < 3; ++i) eta(modes[i]) = x(i);
      }
      // Translations per wave amplitude, rotations per wave slope k zeta_a (zeta_a = 1 here).
      for (int j = 0; j < kDegreesOfFreedom; ++j) {
        r.motion[w * kDegreesOfFreedom + j] = j < 3 ? eta(j) : eta(j) / wave.wavenumber;
      }
    }
    const std::size_t flagged = std::count(r.low_encounter_frequency.begin(), r.low_encounter_frequency.end(), 1);
    if (flagged > 0) {
      r.warnings.push_back(std::to_string(flagged) + " of " + std::to_string(nw) + " wavelengths have |omega_e| sqrt(L/g) below " +
                           number(options.low_encounter_frequency) + " (low_encounter_frequency): strip theory is unrealistic there");
    }
    r.status = r.warnings.empty() ? ConditionStatus::ok : ConditionStatus::ok_with_warnings;
    for (const std::string& w : r.warnings) r.message += (r.message.empty() ? "" : "; ") + w;
  } catch (const NumericalError& e) {
    r.status = ConditionStatus::numerical_failure;
    r.message = e.what();
    std::fill(r.motion.begin(), r.motion.end(), cd(std::nan(""), std::nan("")));
  } catch (const ModelError& e) {
    r.status = ConditionStatus::invalid_input;
    r.message = e.what();
    std::fill(r.motion.begin(), r.motion.end(), cd(std::nan(""), std::nan("")));
  } catch (const std::exception& e) {
    r.status = ConditionStatus::internal_error;
    r.message = e.what();
    std::fill(r.motion.begin(), r.motion.end(), cd(std::nan(""), std::nan("")));
  }
  return r;
}

}  // namespace seasweep::engine
