#include "engine/roll/eddy_damping.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace seasweep::engine {
namespace {

constexpr double kPi = std::numbers::pi;
// Ikeda (1978): f1 = (1 + tanh(20 (sigma - 0.7))) / 2.
constexpr double kF1Slope = 20.0;
constexpr double kF1Centre = 0.7;
// Ikeda (1978): f2 = (1 - cos(pi sigma))/2 - 1.5 (1 - exp(-5 (1 - sigma))) sin^2(pi sigma).
constexpr double kF2Amplitude = 1.5;
constexpr double kF2Decay = 5.0;
// Ikeda (1978): f3 = 1 + 4 exp(-1.65e5 (1 - sigma)^2).
constexpr double kF3Amplitude = 4.0;
constexpr double kF3Decay = 1.65e5;
// Ikeda (1978): C_P = (0.87 exp(-gamma) - 4 exp(-0.187 gamma) + 3) / 2.
constexpr double kCpFirst = 0.87;
constexpr double kCpSecond = 4.0;
constexpr double kCpSecondDecay = 0.187;
constexpr double kCpConstant = 3.0;
// Ikeda, Himeno & Tanaka (1978): eddy speed reduction with 0.04 omega L / V.
constexpr double kEddySpeedConstant = 0.04;

double lewis_radius(double m, const LewisForm& f, double psi) {
  // docs/theory/roll-damping.md §5.1, r_max(psi)
  const double y = (1.0 + f.a1) * std::sin(psi) - f.a3 * std::sin(3.0 * psi);
  const double z = (1.0 - f.a1) * std::cos(psi) + f.a3 * std::cos(3.0 * psi);
  return m * std::hypot(y, z);
}

}  // namespace

LewisForm lewis_form(double half_beam_to_draft, double area_coefficient) {
  // docs/theory/roll-damping.md §5.1
  const double h = (half_beam_to_draft - 1.0) / (half_beam_to_draft + 1.0);
  const double s = 4.0 * area_coefficient / kPi;
  const double c1 = (3.0 + s) + (1.0 - s) * h * h;
  const double a3 = (-c1 + 3.0 + std::sqrt(std::max(0.0, 9.0 - 2.0 * c1))) / c1;
  return {(1.0 + a3) * h, a3};
}

double ikeda_estimated_bilge_radius(double beam, double draft, double area_coefficient) {
  // docs/theory/roll-damping.md §5.1
  const double h0 = 0.5 * beam / draft;
  const double r = 2.0 * draft * std::sqrt(std::max(0.0, h0 * (area_coefficient - 1.0) / (kPi - 4.0)));
  return std::min(r, h0 >= 1.0 ? draft : 0.5 * beam);
}

double ikeda_eddy_coefficient(const RollSectionShape& section, double og) {
  const double d = section.draft, sigma = section.area_coefficient, h0 = section.half_beam_to_draft();
  const double og_d = og / d, r_d = section.bilge_radius / d;
  const LewisForm f = lewis_form(h0, sigma);
  const double m = section.beam / (2.0 * (1.0 + f.a1 + f.a3));
  // docs/theory/roll-damping.md §5.1: the point of maximum radius, psi1 = 0 or psi2.
  double psi2 = 0.0;
  if (f.a3 != 0.0) psi2 = 0.5 * std::acos(std::clamp(f.a1 * (1.0 + f.a3) / (4.0 * f.a3), -1.0, 1.0));
  const double r1 = lewis_radius(m, f, 0.0), r2 = lewis_radius(m, f, psi2);
  const double psi = r1 >= r2 ? 0.0 : psi2;
  const double r_max = std::max(r1, r2);
  const double a1 = f.a1, a3 = f.a3;
  const double h = 1.0 + a1 * a1 + 9.0 * a3 * a3 + 2.0 * a1 * (1.0 - 3.0 * a3) * std::cos(2.0 * psi) -
                   6.0 * a3 * std::cos(4.0 * psi);
  const double a = -2.0 * a3 * std::cos(5.0 * psi) + a1 * (1.0 - a3) * std::cos(3.0 * psi) +
                   ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * std::cos(psi);
  const double b = -2.0 * a3 * std::sin(5.0 * psi) + a1 * (1.0 - a3) * std::sin(3.0 * psi) +
                   ((6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1) * std::sin(psi);
  // docs/theory/roll-damping.md §5.1: the velocity ratio gamma about the roll axis.
  const double h0_axis = h0 / (1.0 - og_d);
  const double sigma_axis = (sigma - og_d) / (1.0 - og_d);
  const double f3 = 1.0 + kF3Amplitude * std::exp(-kF3Decay * (1.0 - sigma) * (1.0 - sigma));
  const double shape = h0_axis * sigma_axis;
  if (shape <= 0.0) return 0.0;
  const double gamma = std::sqrt(kPi) * f3 * (r_max + 2.0 * m / h * std::hypot(a, b)) /
                       (2.0 * d * (1.0 - og_d) * std::sqrt(shape));
  const double cp =
      0.5 * (kCpFirst * std::exp(-gamma) - kCpSecond * std::exp(-kCpSecondDecay * gamma) + kCpConstant);
  const double f1 = 0.5 * (1.0 + std::tanh(kF1Slope * (sigma - kF1Centre)));
  const double sin_pi_sigma = std::sin(kPi * sigma);
  const double f2 = 0.5 * (1.0 - std::cos(kPi * sigma)) -
                    kF2Amplitude * (1.0 - std::exp(-kF2Decay * (1.0 - sigma))) * sin_pi_sigma * sin_pi_sigma;
  const double bracket = (1.0 - f1 * r_d) * (1.0 - og_d - f1 * r_d) + f2 * (h0 - f1 * r_d) * (h0 - f1 * r_d);
  return std::max(0.0, (r_max / d) * (r_max / d) * cp * bracket);
}

double ikeda_eddy_damping_per_length(const RollSectionShape& section, double og, double omega,
                                     double amplitude, double density) {
  if (section.beam <= 0.0 || section.draft <= 0.0) return 0.0;
  const double d2 = section.draft * section.draft;
  // docs/theory/roll-damping.md §5.1
  return 4.0 / (3.0 * kPi) * density * d2 * d2 * omega * amplitude * ikeda_eddy_coefficient(section, og);
}

double ikeda_eddy_speed_factor(double speed, double omega, double length) {
  if (speed <= 0.0) return 1.0;
  // docs/theory/roll-damping.md §5.1
  const double k = kEddySpeedConstant * omega * length / speed;
  return k * k / (1.0 + k * k);
}

}  // namespace seasweep::engine
