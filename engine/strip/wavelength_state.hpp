#pragma once
// Everything strip theory assembles at one wavelength of a condition: the incident wave, the 2-D
// data at the encounter frequency, the radiation matrix, the exciting forces and the equations of
// motion. The roll iteration re-solves the lateral system with other viscous roll damping, and
// the loads and pressures read the same state, so all three make the same choices.
#include <string>
#include <vector>

#include "engine/section/section_table.hpp"
#include "engine/strip/condition_result.hpp"
#include "engine/strip/exciting_forces.hpp"
#include "engine/strip/radiation_coefficients.hpp"
#include "engine/strip/strip_model.hpp"

namespace seasweep::engine {

using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

// Physical-validity thresholds on the encounter frequency, nondimensional omega_e sqrt(Lpp/g).
// Below kLowEncounterFrequency strip theory's speed terms (V / omega_e) dominate and the manual
// warns the results are unrealistic: the wavelength is flagged. Below kMinimumEncounterFrequency
// the 2-D solution and the speed terms are not computed at all: the wavelength gets NaN and a
// warning that says why (the equations divide by omega_e).
inline constexpr double kLowEncounterFrequency = 0.2;
inline constexpr double kMinimumEncounterFrequency = 1e-3;

struct WavelengthState {
  double wavelength_ratio = 0.0;
  IncidentWave wave;
  double speed = 0.0;                       // m/s
  bool computed = false;                    // false below the minimum encounter frequency
  bool low_frequency = false;               // below the validity threshold (flagged)
  std::vector<SectionState> sections;       // at |omega_e|, potentials conjugated where omega_e < 0
  Matrix6cd radiation = Matrix6cd::Zero();  // T = omega^2 A - i omega B, with the surge A11
  WaveExcitation excitation;                // per unit wave amplitude
  Matrix6cd equations = Matrix6cd::Zero();  // -omega^2 M - T + C, potential roll damping only
  double viscous_roll_damping = 0.0;        // N m s, the B44 added in the lateral solve
  std::vector<double> viscous_roll_damping_per_strip;  // its sectional split (sums to the total), for V4
  Vector6cd eta = Vector6cd::Zero();                   // motions per unit wave amplitude (rotations in rad)
};

struct WavelengthOptions {
  double low_encounter_frequency = kLowEncounterFrequency;
  double minimum_encounter_frequency = kMinimumEncounterFrequency;
};

// The incident wave and the assembled equations at each wavelength ratio; a wavelength below the
// minimum encounter frequency is not assembled and a warning is appended. Throws ModelError or
// NumericalError.
std::vector<WavelengthState> assemble_wavelengths(const StripModel& model, const SectionTable& table,
                                                  const Condition& condition,
                                                  const std::vector<double>& wavelength_ratios,
                                                  const WavelengthOptions& options,
                                                  std::vector<std::string>& warnings);

// Solves the surge-heave-pitch system (docs/theory/strip-theory.md §2) into state.eta; throws NumericalError.
void solve_vertical(WavelengthState& state);
// Solves the sway-roll-yaw system with `viscous_roll_damping` (N m s) added to B44.
void solve_lateral(WavelengthState& state, double viscous_roll_damping);

// The actual roll amplitude (rad) at a wavelength for wave slope k zeta_a = `wave_slope`.
double roll_amplitude(const WavelengthState& state, double wave_slope);

}  // namespace seasweep::engine
