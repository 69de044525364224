#include "engine/roll/equivalent_linearisation.hpp"

#include <cmath>
#include <numbers>

namespace seasweep::engine {

double equivalent_linear_damping(const NonlinearRollDamping& damping, double omega, double amplitude) {
  const double velocity = omega * amplitude;
  return damping.linear + kQuadraticEquivalenceFactor * velocity * damping.quadratic +
         kCubicEquivalenceFactor * velocity * velocity * damping.cubic;
}

double stochastic_equivalent_linear_damping(const NonlinearRollDamping& damping, double velocity_std) {
  // E|x|^3 = sqrt(8/pi) sigma^3 and E x^4 = 3 sigma^4 for a Gaussian x.
  return damping.linear + std::sqrt(8.0 / std::numbers::pi) * velocity_std * damping.quadratic +
         3.0 * velocity_std * velocity_std * damping.cubic;
}

}  // namespace seasweep::engine
