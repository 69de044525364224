#pragma once
// Equivalent linearisation of a nonlinear roll-damping moment (docs/theory/roll-damping.md §2).
#include <numbers>

namespace seasweep::engine {

// Roll damping moment  -(linear phi' + quadratic phi'|phi'| + cubic phi'^3).
struct NonlinearRollDamping {
  double linear = 0.0;     // N m s/rad
  double quadratic = 0.0;  // N m s^2/rad^2
  double cubic = 0.0;      // N m s^3/rad^3
};

// The factor 8/(3 pi) of the quadratic term: the integral of |sin|^3 over one period is 8/3.
inline constexpr double kQuadraticEquivalenceFactor = 8.0 / (3.0 * std::numbers::pi);
// The factor 3/4 of the cubic term: the mean of sin^4 over one period is 3/8.
inline constexpr double kCubicEquivalenceFactor = 0.75;

// docs/theory/roll-damping.md §2: the linear coefficient that dissipates the same energy per cycle in
// harmonic roll phi = amplitude cos(omega t):
//   B_eq = B1 + (8/(3 pi)) omega phi_a B2 + (3/4) omega^2 phi_a^2 B3.
double equivalent_linear_damping(const NonlinearRollDamping& damping, double omega, double amplitude);

// docs/theory/roll-damping.md §2: the stochastic equivalent for Gaussian roll velocity with standard
// deviation sigma: B1 + sqrt(8/pi) sigma B2 + 3 sigma^2 B3.
double stochastic_equivalent_linear_damping(const NonlinearRollDamping& damping, double velocity_std);

}  // namespace seasweep::engine
