#include "engine/condition/solve_condition.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/condition/wave_elevation.hpp"
#include "engine/errors.hpp"
#include "engine/strip/added_resistance.hpp"
#include "engine/strip/message_number.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// The motions of the hull's points at wavelength w (docs/theory/point-motion.md), for the roles asked.
void point_outputs(ConditionResult& r, const std::vector<PreparedPoint>& points, const WavelengthState& s,
                   std::size_t w) {
  for (std::size_t p = 0; p < points.size(); ++p) {
    const std::size_t i = w * points.size() + p;
    if (points[p].motion) {
      const PointMotion m = point_motion(s.eta, s.wave.encounter_frequency, points[p].at);
      for (int c = 0; c < 3; ++c) {
        r.point_motion[i * kPointMotionComponents + c] = m.displacement(c);
        r.point_motion[i * kPointMotionComponents + 3 + c] = m.velocity(c);
        r.point_motion[i * kPointMotionComponents + 6 + c] = m.acceleration(c);
      }
    }
    if (points[p].relative) r.relative_motion[i] = relative_motion(s.eta, s.wave, points[p].at);
  }
}

// With relative_motion_wave = incident_radiated_diffracted: the strip potentials' waves at the
// waterline beside each relative point (docs/theory/point-motion.md §5).
void add_radiated_diffracted_waves(ConditionResult& r, const PreparedHull& hull, const WavelengthState& s,
                                   std::size_t w) {
  std::vector<ShipPoint> at;
  std::vector<std::size_t> which;
  for (std::size_t p = 0; p < hull.points.size(); ++p) {
    if (!hull.points[p].relative) continue;
    at.push_back(hull.points[p].at);
    which.push_back(p);
  }
  if (at.empty()) return;
  if (s.speed != 0.0) {
    throw ModelError("relative_motion_wave",
                     "the radiated and diffracted waves are available at Fn 0 only (at "
                     "speed they do not vanish in long waves, docs/theory/point-motion.md §5)");
  }
  const std::vector<cd> z = radiated_diffracted_elevation(hull.model, hull.hull, hull.table, s, at);
  for (std::size_t k = 0; k < which.size(); ++k) r.relative_motion[w * hull.points.size() + which[k]] += z[k];
}

// A condition whose roll iteration failed keeps only what does not depend on the roll amplitude
// (ConditionStatus::roll_not_converged): the vertical-plane motions and loads, and A, B, F; at a
// point off the centreplane the x and z motions (yaw and roll lever y) and the relative motion go too,
// and every relative motion that carries the radiated waves.
void blank_roll_coupled(ConditionResult& r, const std::vector<PreparedPoint>& points, bool radiated_waves) {
  const cd none(std::nan(""), std::nan(""));
  for (std::size_t w = 0; w * kDegreesOfFreedom < r.motion.size(); ++w) {
    for (int j : {1, 3, 5}) r.motion[w * kDegreesOfFreedom + j] = none;  // sway, roll, yaw
  }
  for (std::size_t i = 0; i < r.load.size(); ++i) {
    const std::size_t v = i % kLoadComponents;
    if (v != kVerticalShear && v != kVerticalBending) r.load[i] = none;  // V2, V4, V6
  }
  std::fill(r.pressure.begin(), r.pressure.end(), none);  // every point feels sway, roll and yaw
  for (std::size_t i = 0; i < r.relative_motion.size(); ++i) {
    const bool off_centre = points[i % points.size()].at.y != 0.0;
    for (int c = 0; c < kPointMotionComponents; ++c) {
      if (c % 3 == 1 || off_centre) r.point_motion[i * kPointMotionComponents + c] = none;
    }
    // The radiated waves at the hull side carry sway, roll and yaw at every point.
    if (off_centre || radiated_waves) r.relative_motion[i] = none;
  }
  std::fill(r.viscous_roll_damping.begin(), r.viscous_roll_damping.end(), std::nan(""));
  r.roll.max_roll_amplitude = r.roll.b44_equivalent = std::nan("");
}

}  // namespace

ConditionResult solve_condition(const PreparedHull& hull, const Condition& condition,
                                const std::vector<double>& ratios, const SolveOptions& options,
                                const ConditionInputs& inputs) {
  ConditionResult r;
  r.condition = condition;
  const std::size_t nw = ratios.size();
  r.motion.assign(nw * kDegreesOfFreedom, cd(std::nan(""), std::nan("")));
  r.wave_frequency.assign(nw, std::nan(""));
  r.wavenumber.assign(nw, std::nan(""));
  r.encounter_frequency.assign(nw, std::nan(""));
  r.low_encounter_frequency.assign(nw, 0);
  r.added_resistance.assign(nw, std::nan(""));
  r.n_points = hull.points.size();
  r.point_motion.assign(nw * r.n_points * kPointMotionComponents, cd(std::nan(""), std::nan("")));
  r.relative_motion.assign(nw * r.n_points, cd(std::nan(""), std::nan("")));
  try {
    std::vector<WavelengthState> states = assemble_wavelengths(
        hull.model, hull.table, condition, ratios,
        {options.low_encounter_frequency, options.minimum_encounter_frequency}, r.warnings);
    for (WavelengthState& s : states) {
      if (s.computed) solve_vertical(s);
    }
    std::size_t froude_index = 0;
    if (hull.roll_damping && hull.roll_damping->model() == RollDampingModel::smp_option2) {
      // Option 2's totals are given per Froude number of the file (Set 32); io tells which is this
      // condition's (ConditionInputs).
      if (!inputs.roll_damping_entry) {
        throw ModelError("viscous roll damping",
                         "Option 2 (IDAMP = 2) gives B2, B3 per Froude number of the hull file (Data Card "
                         "Set 32); Fn = " +
                             message_number(condition.froude_number) + " is not one of them");
      }
      froude_index = *inputs.roll_damping_entry;
    }
    RollIterationOptions roll;
    roll.linearisation = options.roll_linearisation;
    roll.tolerance = options.roll_tolerance;
    roll.max_iterations = options.roll_max_iterations;
    roll.initial_estimate =
        options.roll_initial_estimate ? options.roll_initial_estimate : inputs.roll_amplitude_estimate;
    const double wave_slope = std::numbers::pi / condition.wave_steepness;  // k zeta_a = pi / (lambda/H)
    r.roll = iterate_roll(states, hull.roll_damping ? &*hull.roll_damping : nullptr, wave_slope, froude_index,
                          roll, r.warnings);

    // Shears per rho g zeta_a B Lpp, moments per rho g zeta_a B Lpp^2, pressure per rho g zeta_a
    // (docs/conventions.md).
    const StripModel& m = hull.model;
    const double rho_g = m.density * m.gravity, shear_scale = rho_g * m.beam * m.lpp,
                 moment_scale = shear_scale * m.lpp;
    std::vector<PressurePoint> points;
    if (options.loads) {
      if (hull.section_masses.empty()) {
        throw ModelError(
            "loads",
            "need sectional mass data (Data Card Sets 10-14, IT = 0; [mass] kind = \"sectional\" in TOML)");
      }
      r.n_cuts = hull.hull.cuts_from_fp().size();
      r.load.assign(nw * r.n_cuts * kLoadComponents, cd(std::nan(""), std::nan("")));
    }
    if (options.pressures && !hull.pressure_sections.empty()) {
      points = pressure_points(m, hull.hull, hull.pressure_sections);
      r.n_pressure_points = points.size();
      r.pressure.assign(nw * points.size(), cd(std::nan(""), std::nan("")));
    }
    if (options.coefficients) {
      constexpr std::size_t n = kDegreesOfFreedom * kDegreesOfFreedom;
      r.added_mass.assign(nw * n, std::nan(""));
      r.damping.assign(nw * n, std::nan(""));
      r.excitation.assign(nw * kDegreesOfFreedom, cd(std::nan(""), std::nan("")));
      r.viscous_roll_damping.assign(nw, std::nan(""));
      r.restoring.resize(n);
      r.mass_matrix.resize(n);
      for (int i = 0; i < kDegreesOfFreedom; ++i) {
        for (int j = 0; j < kDegreesOfFreedom; ++j) {
          r.restoring[i * kDegreesOfFreedom + j] = m.restoring(i, j);
          r.mass_matrix[i * kDegreesOfFreedom + j] = m.mass_matrix(i, j);
        }
      }
    }
    std::size_t diffraction_speed_flagged = 0;  // docs/theory/sea-loads.md §9
    for (std::size_t w = 0; w < nw; ++w) {
      const WavelengthState& s = states[w];
      r.wave_frequency[w] = s.wave.wave_frequency;
      r.wavenumber[w] = s.wave.wavenumber;
      r.encounter_frequency[w] = s.wave.encounter_frequency;
      r.low_encounter_frequency[w] = s.low_frequency ? 1 : 0;
      if (!s.computed) continue;
      // Translations per wave amplitude, rotations per wave slope k zeta_a (zeta_a = 1 here).
      for (int j = 0; j < kDegreesOfFreedom; ++j)
        r.motion[w * kDegreesOfFreedom + j] = j < 3 ? s.eta(j) : s.eta(j) / s.wave.wavenumber;
      point_outputs(r, hull.points, s, w);
      if (m.options.relative_motion_wave == RelativeMotionWave::incident_radiated_diffracted)
        add_radiated_diffracted_waves(r, hull, s, w);
      if (hull.mean_drafts.size() == m.spans.size())
        r.added_resistance[w] = gerritsma_beukelman(s, m, hull.mean_drafts).coefficient;
      if (options.coefficients) {
        // T = omega_e^2 A - i omega_e B (wavelength_state.hpp), omega_e with its sign.
        const double we = s.wave.encounter_frequency;
        r.viscous_roll_damping[w] = s.viscous_roll_damping;
        for (int i = 0; i < kDegreesOfFreedom; ++i) {
          r.excitation[w * kDegreesOfFreedom + i] = s.excitation.total()(i);
          for (int j = 0; j < kDegreesOfFreedom; ++j) {
            const std::size_t k = (w * kDegreesOfFreedom + i) * kDegreesOfFreedom + j;
            r.added_mass[k] = s.radiation(i, j).real() / (we * we);
            r.damping[k] = -s.radiation(i, j).imag() / we;
          }
        }
      }
      if (options.loads) {
        const SectionalLoads l =
            sectional_loads(m, hull.hull, hull.table, hull.section_masses, s, options.load_options);
        if (m.options.diffraction_speed_terms == DiffractionSpeedTerms::stf &&
            diffraction_speed_factor(s.wave) > kDiffractionSpeedFactorWarning)
          ++diffraction_speed_flagged;
        for (std::size_t c = 0; c < r.n_cuts; ++c) {
          for (int v = 0; v < kLoadComponents; ++v) {
            r.load[(w * r.n_cuts + c) * kLoadComponents + v] =
                l.cuts[c](v) / (v <= kVerticalShear ? shear_scale : moment_scale);
          }
        }
      }
      if (!points.empty()) {
        const std::vector<PointPressure> p = hull_pressures(
            m, hull.hull, hull.table, s, points, {options.diffraction_pressure, hull.table.solve_options()});
        for (std::size_t i = 0; i < points.size(); ++i)
          r.pressure[w * points.size() + i] = p[i].total() / rho_g;
      }
    }
    const std::size_t flagged =
        std::count(r.low_encounter_frequency.begin(), r.low_encounter_frequency.end(), 1);
    if (flagged > 0) {
      r.warnings.push_back(std::to_string(flagged) + " of " + std::to_string(nw) +
                           " wavelengths have |omega_e| sqrt(L/g) below " +
                           message_number(options.low_encounter_frequency) +
                           " (low_encounter_frequency): strip theory is unrealistic there");
    }
    if (diffraction_speed_flagged > 0) {
      r.warnings.push_back(
          std::to_string(diffraction_speed_flagged) + " of " + std::to_string(nw) +
          " wavelengths have |omega_0 / omega_e| above " + message_number(kDiffractionSpeedFactorWarning) +
          ": the STF diffraction speed terms multiply the sectional diffraction force there, so the "
          "shears and torsion are unreliable (docs/theory/sea-loads.md §9)");
    }
    r.status = !r.roll.converged    ? ConditionStatus::roll_not_converged
               : r.warnings.empty() ? ConditionStatus::ok
                                    : ConditionStatus::ok_with_warnings;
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
  if (r.status == ConditionStatus::roll_not_converged) {
    blank_roll_coupled(
        r, hull.points,
        hull.model.options.relative_motion_wave == RelativeMotionWave::incident_radiated_diffracted);
  } else if (static_cast<int>(r.status) < 0) {
    for (auto* v : {&r.motion, &r.load, &r.pressure, &r.excitation, &r.point_motion, &r.relative_motion})
      std::fill(v->begin(), v->end(), cd(std::nan(""), std::nan("")));
    for (auto* v : {&r.added_mass, &r.damping, &r.viscous_roll_damping, &r.added_resistance})
      std::fill(v->begin(), v->end(), std::nan(""));
  }
  return r;
}

}  // namespace seasweep::engine
