#pragma once
// The plain value one condition's solve produces: data, status and diagnostics
// (docs/architecture.md). Complex amplitudes follow docs/conventions.md:
// x(t) = Re{X exp(i omega_e t)}, phase lag = -arg X, relative to the crest at the origin.
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

namespace seasweep::engine {

// One row of the condition matrix of a hull: heading, Froude number and wave steepness; each
// condition covers every wavelength ratio of the sweep.
struct Condition {
  double heading_deg = 180.0;  // 180 head seas, 90 beam seas (waves from starboard), 0 following
  double froude_number = 0.0;
  double wave_steepness = 50.0;  // lambda/H (SMP's INWSTP): wave slope k zeta_a = pi / (lambda/H)
  friend bool operator==(const Condition&, const Condition&) = default;
};

// Stored as int8 in the store's `status` variable (docs/store-schema.md).
enum class ConditionStatus : std::int8_t {
  not_computed = 0,
  ok = 1,
  ok_with_warnings = 2,  // e.g. |omega_e| below the threshold at some wavelengths
  numerical_failure = -1,
  invalid_input = -2,
  internal_error = -3,
  // The roll iteration did not converge (or its fixed point lies above kMaxRollAmplitudeRad): the
  // roll-coupled results (sway, roll, yaw, V2, V4, V6, pressures, B44v and the roll record) are NaN;
  // surge, heave, pitch, V3, V5 and A, B, F, which do not depend on the roll amplitude, are kept.
  roll_not_converged = -4,
};

// The status's name, as the store's flag_meanings spell it.
constexpr const char* status_name(ConditionStatus s) {
  switch (s) {
    case ConditionStatus::not_computed:
      return "not_computed";
    case ConditionStatus::ok:
      return "ok";
    case ConditionStatus::ok_with_warnings:
      return "ok_with_warnings";
    case ConditionStatus::numerical_failure:
      return "numerical_failure";
    case ConditionStatus::invalid_input:
      return "invalid_input";
    case ConditionStatus::internal_error:
      return "internal_error";
    case ConditionStatus::roll_not_converged:
      return "roll_not_converged";
  }
  return "unknown";
}

inline constexpr int kDegreesOfFreedom = 6;  // surge, sway, heave, roll, pitch, yaw
inline constexpr int kLoadComponents =
    5;  // V2 horizontal shear, V3 vertical shear, V4 torsion, V5, V6 bending
inline constexpr int kPointMotionComponents = 9;  // x, y, z displacement, then velocity, then acceleration

struct RollIterationRecord {
  int iterations = 0;
  double max_roll_amplitude = 0.0;  // rad, the converged maximum actual roll amplitude over the wavelengths
  double b44_equivalent = 0.0;      // N m s, the linearised viscous roll damping used last
  bool converged = true;
};

struct ConditionResult {
  std::size_t condition_id = 0;  // index in the sweep's condition matrix (stable across runs and shards)
  Condition condition;
  ConditionStatus status = ConditionStatus::not_computed;
  std::string message;  // why it failed, or the warnings joined
  std::vector<std::string> warnings;

  // Per wavelength ratio, in the sweep's order.
  std::vector<double> wave_frequency;       // rad/s
  std::vector<double> wavenumber;           // rad/m
  std::vector<double> encounter_frequency;  // rad/s, with its sign (<= 0 possible in following seas)
  std::vector<std::uint8_t> low_encounter_frequency;  // 1 where |omega_e| is below the validity threshold

  // motion[w * 6 + j]: mode j (0 surge .. 5 yaw) at wavelength w; translations per wave amplitude,
  // rotations per wave slope k zeta_a.
  std::vector<std::complex<double>> motion;
  // load[(w * n_cuts + c) * 5 + v]: shear / (rho g zeta_a B Lpp), moments / (rho g zeta_a B Lpp^2).
  std::vector<std::complex<double>> load;
  std::size_t n_cuts = 0;
  // pressure[w * n_points + p]: p / (rho g zeta_a).
  std::vector<std::complex<double>> pressure;
  std::size_t n_pressure_points = 0;
  // Per point of the hull's [[points]] (PreparedHull::points), program frame, per unit wave amplitude
  // (docs/theory/point-motion.md): point_motion[(w * n_points + p) * 9 + c], c = x, y, z displacement
  // (m/m), velocity ((m/s)/m), acceleration ((m/s^2)/m); relative_motion[w * n_points + p], the local
  // incident wave minus the point's vertical displacement (m/m). NaN where the point's roles leave
  // the output out.
  std::vector<std::complex<double>> point_motion;
  std::vector<std::complex<double>> relative_motion;
  std::size_t n_points = 0;
  // added_resistance[w]: R_aw / (rho g zeta_a^2 B^2 / Lpp), Gerritsma-Beukelman
  // (docs/theory/added-resistance.md); NaN in following to quartering seas, outside the method's range.
  std::vector<double> added_resistance;

  // Optional (SolveOptions::coefficients): the equations of motion per wavelength in SI units,
  // program frame, about the origin, so that [-omega_e^2 (M + A) + i omega_e (B + B44v) + C] eta = F
  // (docs/theory/strip-theory.md §2), B44v the linearised viscous roll damping of the wavelength (it depends
  // on the frequency). Row i is the force of mode i, column j the motion of mode j. A and B include
  // the speed and transom terms and the surge added mass; B is potential damping only.
  std::vector<double> added_mass;                // [(w * 6 + i) * 6 + j]
  std::vector<double> damping;                   // [(w * 6 + i) * 6 + j]
  std::vector<std::complex<double>> excitation;  // [w * 6 + i], per unit wave amplitude
  std::vector<double> viscous_roll_damping;      // [w], N m s
  std::vector<double> restoring;                 // [i * 6 + j]
  std::vector<double> mass_matrix;               // [i * 6 + j]

  RollIterationRecord roll;
};

}  // namespace seasweep::engine
