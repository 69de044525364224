#pragma once
// The motions of one condition (heading, Froude number, wave steepness) over the sweep's
// wavelengths: a pure function, safe to call from any thread (docs/architecture.md).
#include <vector>

#include "engine/condition/condition_inputs.hpp"
#include "engine/condition/prepared_hull.hpp"
#include "engine/loads/hull_pressure.hpp"
#include "engine/loads/sectional_loads.hpp"
#include "engine/roll/roll_iteration.hpp"
#include "engine/strip/condition_result.hpp"
#include "engine/strip/wavelength_state.hpp"

namespace seasweep::engine {

struct SolveOptions {
  double low_encounter_frequency = kLowEncounterFrequency;
  double minimum_encounter_frequency = kMinimumEncounterFrequency;
  RollLinearisation roll_linearisation = RollLinearisation::smp_maximum;
  double roll_tolerance = kRollToleranceRad;
  int roll_max_iterations = kRollMaxIterations;
  std::optional<double>
      roll_initial_estimate;  // rad, for every condition; otherwise ConditionInputs's or the wave slope
  bool loads = false;         // V2-V6 at every cut (needs sectional mass data, Sets 10-14)
  bool pressures = false;     // at the offset points of the hull's Set 29 sections
  DiffractionPressure diffraction_pressure = DiffractionPressure::uniform;
  bool coefficients = false;  // A, B, F per wavelength, C and M (ConditionResult)
  LoadOptions load_options;
};

// Solves the surge-heave-pitch and sway-roll-yaw systems at every wavelength ratio (lambda/Lpp):
//   [-omega_e^2 (M + A) + i omega_e B + C] eta = F   (docs/theory/strip-theory.md §2),
// with 2-D data from the hull's table at |omega_e| (conjugated where omega_e < 0, since a motion
// Re{X e^{i omega t}} at omega < 0 is the conjugate problem at |omega|), and the viscous roll
// damping of the hull's model by the quasi-linear roll iteration (engine/roll/roll_iteration.hpp);
// then the sectional loads and pressures from the same per-wavelength state (engine/loads).
// `inputs`: what the hull's file gives for this condition (condition_inputs.hpp).
// Numerical failures become the result's status, never an exception.
ConditionResult solve_condition(const PreparedHull& hull, const Condition& condition,
                                const std::vector<double>& wavelength_ratios,
                                const SolveOptions& options = {}, const ConditionInputs& inputs = {});

}  // namespace seasweep::engine
