#include "engine/roll/lift_damping.hpp"

#include <numbers>

namespace seasweep::engine {
namespace {

// Ikeda, Himeno & Tanaka (1978): kappa steps of the lift slope with the midship coefficient.
constexpr double kKappaFirstStep = 0.92;
constexpr double kKappaSecondStep = 0.97;
constexpr double kKappaMiddle = 0.1;
constexpr double kKappaFull = 0.3;
// Ikeda, Himeno & Tanaka (1978): l0 = 0.3 d, lR = 0.5 d, and the lever polynomial.
constexpr double kAttackLever = 0.3;
constexpr double kLiftCentreLever = 0.5;
constexpr double kLinearLeverTerm = 1.4;
constexpr double kQuadraticLeverTerm = 0.7;
// Ikeda, Himeno & Tanaka (1978): k_N = 2 pi d/L + kappa (4.1 B/L - 0.045).
constexpr double kBeamSlope = 4.1;
constexpr double kBeamOffset = 0.045;

}  // namespace

double ikeda_lift_kappa(double cm) {
  if (cm <= kKappaFirstStep) return 0.0;
  if (cm <= kKappaSecondStep) return kKappaMiddle;
  return kKappaFull;
}

double ikeda_hull_lift_damping(const LiftParticulars& p, double speed, double density) {
  const double l0 = kAttackLever * p.draft, lr = kLiftCentreLever * p.draft;
  const double kn = 2.0 * std::numbers::pi * p.draft / p.length +
                    ikeda_lift_kappa(p.midship_coefficient) * (kBeamSlope * p.beam / p.length - kBeamOffset);
  // docs/theory/roll-damping.md §7
  return 0.5 * density * p.length * p.draft * speed * kn * l0 * lr *
         (1.0 - kLinearLeverTerm * p.og / lr + kQuadraticLeverTerm * p.og * p.og / (l0 * lr));
}

}  // namespace seasweep::engine
