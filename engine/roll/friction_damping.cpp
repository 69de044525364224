#include "engine/roll/friction_damping.hpp"

#include <cmath>
#include <numbers>

namespace seasweep::engine {
namespace {

constexpr double kPi = std::numbers::pi;
// Kato (1957): the Reynolds number of rolling, Rn = 0.512 (r_f phi_a)^2 omega / nu.
constexpr double kKatoReynoldsFactor = 0.512;
// Kato (1957): Blasius' laminar flat-plate coefficient, C_f = 1.328 Rn^-1/2.
constexpr double kKatoLaminarCoefficient = 1.328;
// Kato (1958): turbulent addition 0.014 Rn^-0.114 (Ikeda's 0.787 x 0.00814 = 0.006406 equals
// (4/3pi) 0.014 / 0.512^0.114 = 0.006413; docs/theory/roll-damping.md §4).
constexpr double kKatoTurbulentCoefficient = 0.014;
constexpr double kKatoTurbulentExponent = -0.114;
// Kato (1958) wetted surface, S_f = L (1.7 d + C_B B), and radius r_f constants.
constexpr double kKatoSurfaceDraftFactor = 1.7;
constexpr double kKatoRadiusBase = 0.887;
constexpr double kKatoRadiusBlock = 0.145;
// Ikeda, Himeno & Tanaka (1978) friction: 0.787 and 0.00814 (...)^0.386.
constexpr double kIkedaFrictionFactor = 0.787;
constexpr double kIkedaTurbulentFactor = 0.00814;
constexpr double kIkedaTurbulentExponent = 0.386;
// Ikeda, Himeno & Tanaka (1978) friction speed factor 1 + 4.1 V/(omega L).
constexpr double kIkedaFrictionSpeedSlope = 4.1;

}  // namespace

double kato_wetted_surface(double length, double beam, double draft, double block_coefficient) {
  // docs/theory/roll-damping.md §4
  return length * (kKatoSurfaceDraftFactor * draft + block_coefficient * beam);
}

double kato_friction_radius(const FrictionParticulars& p) {
  // docs/theory/roll-damping.md §4, OG positive down
  return ((kKatoRadiusBase + kKatoRadiusBlock * p.block_coefficient) * p.wetted_surface / p.length -
          2.0 * p.og) /
         kPi;
}

double kato_friction_coefficient(double radius, double omega, double amplitude, double viscosity,
                                 FlowRegime flow) {
  // docs/theory/roll-damping.md §4
  const double reynolds = kKatoReynoldsFactor * radius * radius * amplitude * amplitude * omega / viscosity;
  double cf = kKatoLaminarCoefficient / std::sqrt(reynolds);
  if (flow == FlowRegime::turbulent)
    cf += kKatoTurbulentCoefficient * std::pow(reynolds, kKatoTurbulentExponent);
  return cf;
}

double kato_friction_damping(double area, double radius, double omega, double amplitude, double viscosity,
                             FlowRegime flow, double density) {
  if (area <= 0.0 || radius <= 0.0 || omega <= 0.0) return 0.0;
  // docs/theory/roll-damping.md §4 with C_f phi_a written out, so that phi_a -> 0 gives the laminar limit:
  // phi_a Rn^-1/2 = Rn1^-1/2 and phi_a Rn^-0.114 = phi_a^0.772 Rn1^-0.114, Rn1 = Rn / phi_a^2.
  const double reynolds_per_amplitude2 = kKatoReynoldsFactor * radius * radius * omega / viscosity;
  double cf_times_amplitude = kKatoLaminarCoefficient / std::sqrt(reynolds_per_amplitude2);
  if (flow == FlowRegime::turbulent && amplitude > 0.0) {
    cf_times_amplitude += kKatoTurbulentCoefficient * amplitude *
                          std::pow(reynolds_per_amplitude2 * amplitude * amplitude, kKatoTurbulentExponent);
  }
  return 4.0 / (3.0 * kPi) * density * area * radius * radius * radius * omega * cf_times_amplitude;
}

double ikeda_friction_damping(double area, double radius, double omega, double amplitude, double viscosity,
                              double density) {
  if (area <= 0.0 || radius <= 0.0 || omega <= 0.0) return 0.0;
  // docs/theory/roll-damping.md §4
  const double turbulence = radius * radius * amplitude * amplitude * omega / viscosity;
  return kIkedaFrictionFactor * density * area * radius * radius * std::sqrt(omega * viscosity) *
         (1.0 + kIkedaTurbulentFactor * std::pow(turbulence, kIkedaTurbulentExponent));
}

double ikeda_friction_speed_factor(double speed, double omega, double length) {
  // docs/theory/roll-damping.md §4
  return 1.0 + kIkedaFrictionSpeedSlope * speed / (omega * length);
}

}  // namespace seasweep::engine
