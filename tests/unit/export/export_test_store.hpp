#pragma once
// A small store with coefficients and known numbers for the export tests: one hull ("box barge",
// group box_barge), headings 180 and 90, Froude numbers 0 and 0.2, steepnesses 50 and 100, three
// wavelengths. rho = 1000 and g = 10 make the normalisations easy to check. Condition
// kFailedCondition is committed as a numerical failure and kPendingCondition is not written.
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "io/store/reader.hpp"
#include "io/store/writer.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::testing {

inline constexpr double kTestDensity = 1000.0;
inline constexpr double kTestGravity = 10.0;
inline constexpr double kTestLpp = 20.0;
// (heading 90, Fn 0.2, steepness 100) and (heading 90, Fn 0, steepness 100): ids in the grid
// 1 hull x 2 headings x 2 Fn x 2 steepnesses.
inline constexpr std::size_t kFailedCondition = 7;
inline constexpr std::size_t kPendingCondition = 5;
// (heading 90, Fn 0, steepness 50): committed as roll_not_converged by write_export_test_store(...,
// true), as solve_condition leaves it: sway, roll and yaw NaN, surge, heave, pitch and A, B, F kept.
inline constexpr std::size_t kRollNotConvergedCondition = 4;

inline io::StoreSpec export_test_spec(bool coefficients = true, std::vector<double> froude = {0.0, 0.2}) {
  io::StoreSpec s;
  s.config_text = "# export test\n";
  s.config_sha256 = std::string(64, 'e');
  s.seasweep_version = "0.1.0-test";
  s.gravity = kTestGravity;
  s.water_density = kTestDensity;
  s.headings_deg = {180.0, 90.0};
  s.froude_numbers = std::move(froude);
  s.wave_steepness = {50.0, 100.0};
  s.wavelength_ratios = {0.5, 1.0, 2.0};
  s.coefficients = coefficients;
  io::HullInfo h;
  h.name = "box barge";
  h.title = "export test barge";
  h.input_file = "box-barge.toml";
  h.input_sha256 = std::string(64, 'f');
  h.attributes = {{"Lpp", kTestLpp, "m"},
                  {"water_density", kTestDensity, "kg m-3"},
                  {"gravity", kTestGravity, "m s-2"},
                  {"origin_from_fp", 10.0, "m"}};
  for (int i = 0; i <= 4; ++i) h.station_x.push_back(-10.0 + 5.0 * i);
  s.hulls.push_back(h);
  return s;
}

// Known values: motion of mode j at wavelength w (translations per amplitude, rotations per wave
// slope), added mass and damping of pair (i, j), excitation of mode i, restoring of (i, j).
inline std::complex<double> test_motion(std::size_t id, std::size_t w, int j) {
  return {1.0 + j + 10.0 * static_cast<double>(w) + 0.01 * static_cast<double>(id), 0.5 * (j + 1)};
}
inline double test_added_mass(std::size_t w, int i, int j) {
  return 1000.0 * (i + 1) + 100.0 * (j + 1) + static_cast<double>(w);
}
inline double test_damping(std::size_t w, int i, int j) {
  return 300.0 * (i + 1) + 30.0 * (j + 1) + static_cast<double>(w);
}
inline std::complex<double> test_excitation(std::size_t heading, std::size_t w, int i) {
  return {2000.0 * (i + 1) + 10.0 * static_cast<double>(w), -500.0 * static_cast<double>(heading + 1)};
}
inline double test_restoring(int i, int j) { return 5000.0 * (i + 1) + 50.0 * (j + 1); }

inline engine::ConditionResult export_test_result(const io::StoreSpec& spec, std::size_t id) {
  const engine::ConditionGrid g = spec.grid();
  const engine::ConditionIndex c = g.index(id);
  engine::ConditionResult r;
  r.condition_id = id;
  r.condition = {spec.headings_deg[c.heading], spec.froude_numbers[c.froude],
                 spec.wave_steepness[c.steepness]};
  r.status =
      id == kFailedCondition ? engine::ConditionStatus::numerical_failure : engine::ConditionStatus::ok;
  const double speed = spec.froude_numbers[c.froude] * std::sqrt(kTestGravity * kTestLpp);
  const double nan = std::nan("");
  for (std::size_t w = 0; w < spec.wavelength_ratios.size(); ++w) {
    const double k = 2.0 * std::numbers::pi / (spec.wavelength_ratios[w] * kTestLpp);
    const double omega = std::sqrt(kTestGravity * k);
    r.wave_frequency.push_back(omega);
    r.wavenumber.push_back(k);
    r.encounter_frequency.push_back(omega -
                                    k * speed * std::cos(r.condition.heading_deg * std::numbers::pi / 180.0));
    r.low_encounter_frequency.push_back(0);
    for (int j = 0; j < 6; ++j)
      r.motion.push_back(r.status == engine::ConditionStatus::ok ? test_motion(id, w, j) : nan);
    for (int i = 0; i < 6; ++i) {
      r.excitation.push_back(test_excitation(c.heading, w, i));
      for (int j = 0; j < 6; ++j) {
        r.added_mass.push_back(test_added_mass(w, i, j));
        r.damping.push_back(test_damping(w, i, j));
      }
    }
    r.viscous_roll_damping.push_back(7.0);
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      r.restoring.push_back(test_restoring(i, j));
      r.mass_matrix.push_back(i == j ? 1e5 : 0.0);
    }
  }
  return r;
}

// Writes the store (every condition but kPendingCondition) and returns its path; with
// `roll_not_converged`, kRollNotConvergedCondition has that status.
inline std::string write_export_test_store(const TempDir& dir, const io::StoreSpec& spec,
                                           const std::string& name = "export.h5",
                                           bool roll_not_converged = false) {
  const std::string path = dir.file(name);
  io::StoreWriter w = io::StoreWriter::create(path, spec, true);
  for (std::size_t id = 0; id < spec.grid().size(); ++id) {
    if (id == kPendingCondition) continue;
    engine::ConditionResult r = export_test_result(spec, id);
    if (roll_not_converged && id == kRollNotConvergedCondition) {
      r.status = engine::ConditionStatus::roll_not_converged;
      r.message = "roll iteration: did not converge in 50 evaluations";
      for (std::size_t w6 = 0; w6 < r.motion.size(); w6 += 6) {
        for (int j : {1, 3, 5}) r.motion[w6 + j] = std::nan("");
      }
      for (double& b : r.viscous_roll_damping) b = std::nan("");
    }
    w.write(0, r);
  }
  w.close();
  return path;
}

}  // namespace seasweep::testing
