#pragma once
// The quasi-linear roll iteration of one condition (SMP manual eqs. 11-13; docs/theory/README.md §3):
// the viscous roll damping depends on the roll amplitude, which depends on
// the damping. Solves the lateral systems of the condition's wavelengths in place.
#include <numbers>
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

// |computed maximum - estimate| < 0.01 deg: the converged maximum is then within 0.01 deg of the fixed
// point (docs/theory/roll-damping.md §11), so per-frequency RAOs are smooth. SMP stops at one degree (Set
// 31), which leaves the damping anywhere in a +-1 deg band; `roll_tolerance_deg = 1` restores that rule.
inline constexpr double kRollToleranceRad = 0.01 * std::numbers::pi / 180.0;
inline constexpr int kRollMaxIterations = 50;
// The largest roll amplitude at which the viscous damping is evaluated (docs/theory/roll-damping.md §11): an
// engineering bound, not a published range. Ikeda's components assume the upright wetted section
// with its bilge (and keel) submerged, which ship-like sections lose towards 45 deg; on the frigate
// of tests/data/frigate-150 the computed maximum f(phi) stops falling near 50 deg, where the
// components break down. A fixed point above the bound is reported as not converged.
inline constexpr double kMaxRollAmplitudeRad = 45.0 * std::numbers::pi / 180.0;

struct RollIterationOptions {
  RollLinearisation linearisation = RollLinearisation::smp_maximum;
  double tolerance = kRollToleranceRad;       // rad: |computed maximum - estimate| < tolerance
  int max_iterations = kRollMaxIterations;    // evaluations of the lateral solve at every wavelength
  std::optional<double> initial_estimate;     // rad; otherwise the wave slope
  double upper_bound = kMaxRollAmplitudeRad;  // rad: no evaluation above it
};

// The amplitude-independent case (potential damping only, or model `none`) solves once.
// The iteration brackets the fixed point phi = f(phi) of the maximum actual roll amplitude f, which
// falls as the damping grows, within [0, upper_bound], and closes the bracket by the Illinois
// variant of regula falsi (docs/theory/roll-damping.md §11); the maximum between grid wavelengths comes from
// a parabola, in the wave frequency, through the largest point and its neighbours. A fixed point above the
// bound, or a budget spent without convergence, gives converged = false and a warning that says which; the
// states are then left at the last evaluation.
RollIterationRecord iterate_roll(std::vector<WavelengthState>& states, const ViscousRollDampingModel* damping,
                                 double wave_slope, std::size_t froude_index,
                                 const RollIterationOptions& options, std::vector<std::string>& warnings);

// The peak of y over x (the largest sample refined by a parabola through it and its neighbours);
// samples with NaN are ignored. Returns the index of the largest sample in `at`.
double refined_maximum(const std::vector<double>& x, const std::vector<double>& y, std::size_t& at);

}  // namespace seasweep::engine
