// S-175 roll-damping components against a public implementation of Ikeda's method
// (tests/data/s175_roll_damping/README.md; differences explained in docs/validation-roll.md).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "engine/roll/bilge_keel_damping.hpp"
#include "engine/roll/eddy_damping.hpp"
#include "engine/roll/friction_damping.hpp"
#include "engine/roll/lift_damping.hpp"
#include "engine/roll/wave_damping_speed.hpp"
#include "tests/support/csv_table.hpp"

namespace seasweep::engine {
namespace {

constexpr double kPi = std::numbers::pi;
// The reference values are quoted to 9 significant digits (the zero-speed ones to 16).
constexpr double kQuotedDigits = 1e-6;

// The particulars of the reference test (README.md).
constexpr double kL = 175.0, kB = 25.40, kD = 9.5, kCb = 0.58, kCm = 0.95, kKg = 9.52, kR = 3.0;
constexpr double kKeelWidth = 0.4, kKeelLength = kL / 4.0, kRho = 1025.0, kNu = 1.15e-6, kG = 9.81;
const double kOmega = 2.0 * kPi / 20.0, kAmplitude = 5.0 * kPi / 180.0;
// Our OG is positive down: G is 0.02 m ABOVE the waterline.
constexpr double kOg = kD - kKg;

struct Reference {
  std::map<std::string, double> zero_speed;               // quantity -> value
  std::map<std::string, std::map<int, double>> by_speed;  // quantity -> V -> value
};

Reference read_reference() {
  const test::CsvTable table(SEASWEEP_SOURCE_DIR
                             "/tests/data/s175_roll_damping/s175_roll_damping_ikeda_ittc_code_values.csv");
  Reference r;
  for (const auto& row : table.rows()) {
    if (row.text("case") == "V0")
      r.zero_speed[row.text("quantity")] = row.number("value");
    else
      r.by_speed[row.text("quantity")][static_cast<int>(std::lround(row.number("V_mps")))] =
          row.number("value");
  }
  return r;
}

const RollSectionShape kMidship{kB, kD, kCm, kR};

TEST(S175IkedaComponents, HullLiftMatchesTheReferenceAtEverySpeed) {
  const Reference ref = read_reference();
  ASSERT_EQ(ref.by_speed.at("B_L").size(), 17u);
  for (const auto& [v, expected] : ref.by_speed.at("B_L")) {
    const double ours = ikeda_hull_lift_damping({kL, kB, kD, kCm, kOg}, v, kRho);
    EXPECT_NEAR(ours, expected, kQuotedDigits * expected) << "V = " << v;
  }
}

TEST(S175IkedaComponents, FrictionSpeedFactorMatchesTheReference) {
  const Reference ref = read_reference();
  const double at_rest = ref.zero_speed.at("B_F (friction)");
  for (const auto& [v, expected] : ref.by_speed.at("B_F")) {
    EXPECT_NEAR(ikeda_friction_speed_factor(v, kOmega, kL), expected / at_rest, kQuotedDigits) << "V = " << v;
  }
}

TEST(S175IkedaComponents, FrictionDiffersFromTheReferenceOnlyByItsCoefficientSlips) {
  const Reference ref = read_reference();
  const double surface = kato_wetted_surface(kL, kB, kD, kCb);
  const double radius = kato_friction_radius({surface, kL, kCb, kOg});
  const double ours =
      kato_friction_damping(surface, radius, kOmega, kAmplitude, kNu, FlowRegime::turbulent, kRho);
  const double kato_cf = kato_friction_coefficient(radius, kOmega, kAmplitude, kNu, FlowRegime::turbulent);
  // The reference's coefficient: Rn with (r_f / phi_a)^2 and 0.14 instead of 0.014.
  const double rn = 0.512 * std::pow(radius / kAmplitude, 2) * kOmega / kNu;
  const double reference_cf = 1.328 / std::sqrt(rn) + 0.14 * std::pow(rn, -0.114);
  const double expected = ref.zero_speed.at("B_F (friction)");
  EXPECT_NEAR(ours * reference_cf / kato_cf, expected, kQuotedDigits * expected);
  EXPECT_LT(ours, 0.7 * expected);  // ours is 36 % lower
}

TEST(S175IkedaComponents, BilgeKeelNormalForceDiffersOnlyByFSquaredAndTheOgSign) {
  const Reference ref = read_reference();
  // The reference puts OG = KG - d (positive up) into the positive-down radius formula.
  const double og_as_coded = -kOg;
  const double radius = ikeda_bilge_keel_radius(kMidship, og_as_coded);
  const BilgeKeelDampingPerLength ours = ikeda_bilge_keel_damping_per_length(
      {kMidship, og_as_coded, kKeelWidth, radius}, kOmega, kAmplitude, kRho);
  const double f = ikeda_bilge_velocity_factor(kCm);
  const double expected = ref.zero_speed.at("B_BK_N0 per unit length (normal force)");
  EXPECT_NEAR(ours.normal_force / f, expected, kQuotedDigits * expected);
}

// The reference's hull-pressure integrals, slips included: S0 taken as S0 / b_BK, m7^3 and
// m2^2 / (3 (H0 - 0.215 / m1)) (docs/validation-roll.md).
double reference_hull_pressure(double og_as_coded) {
  const double h0 = kB / (2.0 * kD), radius = ikeda_bilge_keel_radius(kMidship, og_as_coded);
  const double cd_term = 22.5 * kKeelWidth / (kPi * radius * kAmplitude * ikeda_bilge_velocity_factor(kCm));
  const double s0 = 0.3 * kPi * radius * kAmplitude * ikeda_bilge_velocity_factor(kCm) / kKeelWidth + 1.95;
  const double m1 = kR / kD, m2 = og_as_coded / kD, m3 = 1.0 - m1 - m2, m4 = h0 - m1;
  const double den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1);
  const double m5 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 * h0 + 0.0106) * m1) / den;
  const double m6 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 + 0.0106 * h0) * m1) / den;
  const bool long_s0 = s0 > 0.25 * kPi * kR;
  const double m7 = long_s0 ? s0 / kD - 0.25 * kPi * m1 : 0.0;
  const double m8 = long_s0 ? m7 + 0.414 * m1 : m7 + 1.414 * m1 * (1.0 - std::cos(s0 / kR));
  const double a0 = (m3 + m4) * m8 - m7 * m7 * m7;
  const double b0 = m2 * m2 / (3.0 * (h0 - 0.215 / m1)) +
                    (1.0 - m1) * (1.0 - m1) * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1)) +
                    m1 * (m3 * m5 + m4 * m6);
  return 4.0 / (3.0 * kPi) * kRho * radius * radius * kOmega * kAmplitude * kD * kD *
         (-a0 * (-cd_term - 1.2) + b0 * 1.2);
}

TEST(S175IkedaComponents, BilgeKeelHullPressureDiffersOnlyByTheReferencesSlips) {
  const Reference ref = read_reference();
  const double expected = ref.zero_speed.at("B_BK_H0 per unit length (hull pressure)");
  EXPECT_NEAR(reference_hull_pressure(-kOg), expected, kQuotedDigits * expected);
  const double radius = ikeda_bilge_keel_radius(kMidship, kOg);
  const double ours =
      ikeda_bilge_keel_damping_per_length({kMidship, kOg, kKeelWidth, radius}, kOmega, kAmplitude, kRho)
          .hull_pressure;
  EXPECT_LT(ours, 0.5 * expected);  // ours is 53 % lower
}

TEST(S175IkedaComponents, WaveSpeedFactorDiffersByTheReferencesA1PlusOneTerm) {
  const Reference ref = read_reference();
  const double bw0 = ref.zero_speed.at("B_W0_interp_at_omega_0.3142");
  const double xi = kOmega * kOmega * kD / kG;
  const double a1 = 1.0 + std::pow(xi, -1.2) * std::exp(-2.0 * xi), a2 = 0.5 + std::exp(-2.0 * xi) / xi;
  for (const auto& [v, expected] : ref.by_speed.at("B_W")) {
    const double ours = bw0 * ikeda_wave_speed_factor(kOmega, v, kD, kG);
    EXPECT_NEAR(ours + 0.5 * (a1 - a2) * bw0, expected, kQuotedDigits * expected) << "V = " << v;
  }
}

}  // namespace
}  // namespace seasweep::engine
