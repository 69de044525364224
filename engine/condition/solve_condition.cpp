#include "engine/condition/solve_condition.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

std::string number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::optional<std::size_t> position(const std::vector<double>& axis, double value) {
  const auto it = std::find(axis.begin(), axis.end(), value);
  if (it == axis.end()) return std::nullopt;
  return static_cast<std::size_t>(it - axis.begin());
}

// THMD (Set 31): the wave slope varies fastest, then the Froude number, then the heading, over
// the file's own conditions. A sweep condition outside them has no estimate.
std::optional<double> roll_estimate(const PreparedHull& hull, const Condition& c) {
  const ConditionMatrix& own = hull.own_conditions;
  const auto h = position(own.headings_deg, c.heading_deg), f = position(own.froude_numbers, c.froude_number),
             s = position(own.wave_steepness, c.wave_steepness);
  if (!h || !f || !s) return std::nullopt;
  const std::size_t i = (*h * own.froude_numbers.size() + *f) * own.wave_steepness.size() + *s;
  if (i >= hull.roll_input.roll_amplitude_estimates.size()) return std::nullopt;
  return hull.roll_input.roll_amplitude_estimates[i];
}

}  // namespace

ConditionResult solve_condition(const PreparedHull& hull, const Condition& condition, const std::vector<double>& ratios,
                                const SolveOptions& options) {
  ConditionResult r;
  r.condition = condition;
  const std::size_t nw = ratios.size();
  r.motion.assign(nw * kDegreesOfFreedom, cd(std::nan(""), std::nan("")));
  r.wave_frequency.assign(nw, std::nan(""));
  r.wavenumber.assign(nw, std::nan(""));
  r.encounter_frequency.assign(nw, std::nan(""));
  r.low_encounter_frequency.assign(nw, 0);
  try {
    std::vector<WavelengthState> states = assemble_wavelengths(
        hull.model, hull.table, condition, ratios, {options.low_encounter_frequency, options.minimum_encounter_frequency}, r.warnings);
    for (WavelengthState& s : states) {
      if (s.computed) solve_vertical(s);
    }
    std::size_t froude_index = 0;
    if (hull.roll_damping && hull.roll_damping->model() == RollDampingModel::smp_option2) {
      // Option 2's totals are given per Froude number of the file (Set 32).
      const auto f = position(hull.own_conditions.froude_numbers, condition.froude_number);
      if (!f) {
        throw ModelError("viscous roll damping", "Option 2 (IDAMP = 2) gives B2, B3 per Froude number of the hull file (Data Card "
                                                 "Set 32); Fn = " + number(condition.froude_number) + " is not one of them");
      }
      froude_index = *f;
    }
    RollIterationOptions roll;
    roll.linearisation = options.roll_linearisation;
    roll.tolerance = options.roll_tolerance;
    roll.max_iterations = options.roll_max_iterations;
    roll.initial_estimate = roll_estimate(hull, condition);
    const double wave_slope = M_PI / condition.wave_steepness;  // k zeta_a = pi / (lambda/H)
    r.roll = iterate_roll(states, hull.roll_damping ? &*hull.roll_damping : nullptr, wave_slope, froude_index, roll, r.warnings);

    for (std::size_t w = 0; w < nw; ++w) {
      const WavelengthState& s = states[w];
      r.wave_frequency[w] = s.wave.wave_frequency;
      r.wavenumber[w] = s.wave.wavenumber;
      r.encounter_frequency[w] = s.wave.encounter_frequency;
      r.low_encounter_frequency[w] = s.low_frequency ? 1 : 0;
      if (!s.computed) continue;
      // Translations per wave amplitude, rotations per wave slope k zeta_a (zeta_a = 1 here).
      for (int j = 0; j < kDegreesOfFreedom; ++j) r.motion[w * kDegreesOfFreedom + j] = j < 3 ? s.eta(j) : s.eta(j) / s.wave.wavenumber;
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
  } catch (const ModelError& e) {
    r.status = ConditionStatus::invalid_input;
    r.message = e.what();
  } catch (const std::exception& e) {
    r.status = ConditionStatus::internal_error;
    r.message = e.what();
  }
  if (static_cast<int>(r.status) < 0) std::fill(r.motion.begin(), r.motion.end(), cd(std::nan(""), std::nan("")));
  return r;
}

}  // namespace seasweep::engine
