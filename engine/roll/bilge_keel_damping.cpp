#include "engine/roll/bilge_keel_damping.hpp"

#include <cmath>
#include <numbers>

namespace seasweep::engine {
namespace {

constexpr double kPi = std::numbers::pi;
// 1 - cos(45 deg): the keel sits at the middle of the bilge circle (docs/theory/roll-damping.md §6).
constexpr double kMidBilgeInset = 1.0 - std::numbers::sqrt2 / 2.0;
// 1 - pi/4: the girth saved by the bilge circle, per R, against a sharp corner.
constexpr double kBilgeGirthSaving = 1.0 - kPi / 4.0;
// Ikeda (1978): f = 1 + 0.3 exp(-160 (1 - sigma)).
constexpr double kVelocityFactorAmplitude = 0.3;
constexpr double kVelocityFactorDecay = 160.0;
// Ikeda et al. (1976/77): C_D = 22.5 b/(pi r f phi_a) + 2.4.
constexpr double kDragPeriodSlope = 22.5;
constexpr double kDragConstant = 2.4;
// Ikeda et al. (1976/77): C_P+ = 1.2, C_P- = -22.5 b/(pi r f phi_a) - 1.2.
constexpr double kPositivePressure = 1.2;
// Ikeda et al. (1976/77): S0 = 0.3 pi f r phi_a + 1.95 b.
constexpr double kPressureLengthAmplitude = 0.3;
constexpr double kPressureLengthWidth = 1.95;

}  // namespace

double ikeda_bilge_keel_radius(const RollSectionShape& section, double og) {
  const double d = section.draft, r_d = section.bilge_radius / d;
  // docs/theory/roll-damping.md §6
  return d *
         std::hypot(section.half_beam_to_draft() - kMidBilgeInset * r_d, 1.0 - og / d - kMidBilgeInset * r_d);
}

double ikeda_bilge_velocity_factor(double area_coefficient) {
  // docs/theory/roll-damping.md §6
  return 1.0 + kVelocityFactorAmplitude * std::exp(-kVelocityFactorDecay * (1.0 - area_coefficient));
}

HullPressureIntegrals ikeda_hull_pressure_integrals(double h0, double m1, double m2, double s0) {
  // Himeno (1981) m1 ... m8 (docs/theory/roll-damping.md §6).
  const double m3 = 1.0 - m1 - m2;
  const double m4 = h0 - m1;
  const double girth_side = 1.0 - kBilgeGirthSaving * m1;   // waterline to keel, per d (1 - 0.215 m1)
  const double girth_bottom = h0 - kBilgeGirthSaving * m1;  // centreline to keel, per d (H0 - 0.215 m1)
  const double common = 0.414 * h0 + 0.0651 * m1 * m1;
  const double m5 = (common - (0.382 * h0 + 0.0106) * m1) / (girth_bottom * girth_side);
  const double m6 = (common - (0.382 + 0.0106 * h0) * m1) / (girth_bottom * girth_side);
  const double quarter_arc = 0.25 * kPi * m1;  // the girth of half the bilge circle, per d
  double m7 = 0.0, m8 = 0.0;
  if (s0 > quarter_arc) {
    m7 = s0 - quarter_arc;
    m8 = m7 + (std::numbers::sqrt2 - 1.0) * m1;
  } else {
    m8 = std::numbers::sqrt2 * m1 * (1.0 - std::cos(s0 / m1));
  }
  HullPressureIntegrals out;
  out.negative = (m3 + m4) * m8 - m7 * m7;
  out.positive = m4 * m4 * m4 / (3.0 * girth_bottom) +
                 (1.0 - m1) * (1.0 - m1) * (2.0 * m3 - m2) / (6.0 * girth_side) + m1 * (m3 * m5 + m4 * m6);
  return out;
}

BilgeKeelDampingPerLength ikeda_bilge_keel_damping_per_length(const BilgeKeelSectionParameters& p,
                                                              double omega, double amplitude,
                                                              double density) {
  const RollSectionShape& s = p.section;
  if (p.keel_width <= 0.0 || p.keel_radius <= 0.0 || amplitude < 0.0 || s.draft <= 0.0) return {};
  const double r = p.keel_radius, b = p.keel_width, d = s.draft;
  const double f = ikeda_bilge_velocity_factor(s.area_coefficient);
  // phi_a times the period term 22.5 b/(pi r f phi_a), finite as phi_a -> 0.
  const double period_term_times_amplitude = kDragPeriodSlope * b / (kPi * r * f);
  BilgeKeelDampingPerLength out;
  // docs/theory/roll-damping.md §6, normal force with f^2 (the keel sees the velocity f r phi').
  out.normal_force = 8.0 / (3.0 * kPi) * density * r * r * r * b * f * f * omega *
                     (period_term_times_amplitude + kDragConstant * amplitude);
  // docs/theory/roll-damping.md §6, hull pressure; S0 is a length (the 1.95 multiplies b).
  const double s0 = kPressureLengthAmplitude * kPi * f * r * amplitude + kPressureLengthWidth * b;
  const HullPressureIntegrals i =
      ikeda_hull_pressure_integrals(s.half_beam_to_draft(), s.bilge_radius / d, p.og / d, s0 / d);
  const double cp_minus_times_amplitude = -period_term_times_amplitude - kPositivePressure * amplitude;
  out.hull_pressure = 4.0 / (3.0 * kPi) * density * r * r * d * d * f * f * omega *
                      (-i.negative * cp_minus_times_amplitude + i.positive * kPositivePressure * amplitude);
  return out;
}

}  // namespace seasweep::engine
