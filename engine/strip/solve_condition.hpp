#pragma once
// The motions of one condition (heading, Froude number, wave steepness) over the sweep's
// wavelengths: a pure function, safe to call from any thread (architecture.md).
#include <vector>

#include "engine/section/section_table.hpp"
#include "engine/strip/condition_result.hpp"
#include "engine/strip/strip_model.hpp"

namespace seasweep::engine {

// Physical-validity thresholds on the encounter frequency, nondimensional omega_e sqrt(Lpp/g).
// Below kLowEncounterFrequency strip theory's speed terms (V / omega_e) dominate and the manual
// warns the results are unrealistic: the wavelength is flagged. Below kMinimumEncounterFrequency
// the 2-D solution and the speed terms are not computed at all: the wavelength gets NaN and a
// warning that says why (the equations divide by omega_e).
inline constexpr double kLowEncounterFrequency = 0.2;
inline constexpr double kMinimumEncounterFrequency = 1e-3;

struct SolveOptions {
  double low_encounter_frequency = kLowEncounterFrequency;
  double minimum_encounter_frequency = kMinimumEncounterFrequency;
};

// Solves the surge-heave-pitch and sway-roll-yaw systems at every wavelength ratio (lambda/Lpp):
//   [-omega_e^2 (M + A) + i omega_e B + C] eta = F   (strip-theory-stf.md §2),
// with 2-D data from `table` at |omega_e| (conjugated where omega_e < 0, since a motion
// Re{X e^{i omega t}} at omega < 0 is the conjugate problem at |omega|), and linear potential
// roll damping only. Numerical failures become the result's status, never an exception.
ConditionResult solve_condition(const StripModel& model, const SectionTable& table, const Condition& condition,
                                const std::vector<double>& wavelength_ratios, const SolveOptions& options = {});

}  // namespace seasweep::engine
