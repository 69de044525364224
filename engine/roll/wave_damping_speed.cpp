#include "engine/roll/wave_damping_speed.hpp"

#include <cmath>

namespace seasweep::engine {
namespace {

// Ikeda, Himeno & Tanaka (1978) wave-damping speed factor constants.
constexpr double kSwitchSlope = 20.0;
constexpr double kSwitchSpeed = 0.3;
constexpr double kPeakWidth = 150.0;
constexpr double kPeakSpeed = 0.25;

}  // namespace

double ikeda_wave_speed_factor(double omega, double speed, double draft, double gravity) {
  const double tau = omega * speed / gravity;
  const double xi = omega * omega * draft / gravity;
  const double decay = std::exp(-2.0 * xi);
  const double a1 = 1.0 + std::pow(xi, -1.2) * decay;
  const double a2 = 0.5 + decay / xi;
  // docs/theory/roll-damping.md §8
  return 0.5 * ((a2 + 1.0) + (a2 - 1.0) * std::tanh(kSwitchSlope * (tau - kSwitchSpeed)) +
                (2.0 * a1 - a2 - 1.0) * std::exp(-kPeakWidth * (tau - kPeakSpeed) * (tau - kPeakSpeed)));
}

}  // namespace seasweep::engine
