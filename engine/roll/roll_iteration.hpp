#pragma once
// The quasi-linear roll iteration of one condition (SMP manual eqs. 11-13; theory README, "The
// SMP roll iteration"): the viscous roll damping depends on the roll amplitude, which depends on
// the damping. Solves the lateral systems of the condition's wavelengths in place.
#include <optional>
#include <string>
#include <vector>

#include "engine/roll/viscous_roll_damping.hpp"
#include "engine/strip/condition_result.hpp"
#include "engine/strip/wavelength_state.hpp"

namespace seasweep::engine {

enum class RollLinearisation {
  smp_maximum,    // SMP's rule: every wavelength linearised at the condition's maximum roll amplitude
  per_frequency,  // each wavelength at its own roll amplitude
};

// SMP repeats the computation until estimate and result differ by less than one degree (Set 31).
inline constexpr double kRollToleranceRad = M_PI / 180.0;
inline constexpr int kRollMaxIterations = 50;

struct RollIterationOptions {
  RollLinearisation linearisation = RollLinearisation::smp_maximum;
  double tolerance = kRollToleranceRad;  // rad: |computed maximum - estimate| < tolerance
  int max_iterations = kRollMaxIterations;
  std::optional<double> initial_estimate;  // rad, THMD (Set 31); otherwise the wave slope
};

// The amplitude-independent case (potential damping only, or model `none`) solves once.
// The iteration brackets the fixed point phi = f(phi) of the maximum actual roll amplitude f, which
// falls as the damping grows, and closes the bracket by the Illinois variant of regula falsi; the
// maximum between grid wavelengths comes from a parabola through the largest point and its
// neighbours. A bracket that cannot be formed or closed is reported as not converged, with a warning.
RollIterationRecord iterate_roll(std::vector<WavelengthState>& states, const ViscousRollDampingModel* damping, double wave_slope,
                                 std::size_t froude_index, const RollIterationOptions& options, std::vector<std::string>& warnings);

// The peak of y over x (the largest sample refined by a parabola through it and its neighbours);
// samples with NaN are ignored. Returns the index of the largest sample in `at`.
double refined_maximum(const std::vector<double>& x, const std::vector<double>& y, std::size_t& at);

}  // namespace seasweep::engine
