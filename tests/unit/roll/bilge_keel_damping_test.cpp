#include "engine/roll/bilge_keel_damping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace seasweep::engine {
namespace {

constexpr double kPi = std::numbers::pi;
// Himeno's m5 and m6 are 3-digit fits of the bilge-arc integrals (their coefficients 0.414,
// 0.0651, 0.382, 0.0106); the direct integral of the pressure model differs from them by up to 0.1 %.
constexpr double kArcFit = 2e-3;
// Closed-form identities evaluated in double precision.
constexpr double kRoundOff = 1e-12;

// Direct integration (per d, d = 1) of Ikeda's pressure model on a rectangle with a bilge circle:
// girth s from the waterline down the side, round the bilge, along the bottom to the centreline;
// the keel at mid-bilge. Lever = (P - G) x n, with the sign that makes both sides' pressure damp.
HullPressureIntegrals integrate_pressure_model(double h0, double m1, double m2, double s0) {
  const double side = 1.0 - m1, arc = 0.5 * kPi * m1, bottom = h0 - m1, total = side + arc + bottom;
  const double keel = side + 0.5 * arc;
  const int n = 200000;
  HullPressureIntegrals out;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) * total / n, ds = total / n;
    double y, z, ny, nz;
    if (s < side) {
      y = h0, z = s, ny = 1.0, nz = 0.0;
    } else if (s < side + arc) {
      const double t = (s - side) / m1;
      y = bottom + m1 * std::cos(t), z = side + m1 * std::sin(t), ny = std::cos(t), nz = std::sin(t);
    } else {
      y = bottom - (s - side - arc), z = 1.0, ny = 0.0, nz = 1.0;
    }
    const double cross = y * nz - (z - m2) * ny;
    const double lever = s < keel ? -cross : cross;
    const double weight = s < keel ? s / keel : (total - s) / (total - keel);
    out.positive += weight * lever * ds;
    if (std::abs(s - keel) <= s0) out.negative += lever * ds;
  }
  return out;
}

TEST(IkedaHullPressureIntegrals, EqualTheDirectIntegralOfThePressureModel) {
  // Short and long negative-pressure lengths (both branches of m7, m8), G above and below O.
  for (const double h0 : {1.0, 1.34, 2.0}) {
    for (const double m1 : {0.1, 0.32}) {
      for (const double m2 : {-0.3, 0.0, 0.2}) {
        for (const double s0 : {0.05, 0.2, 0.45}) {
          const HullPressureIntegrals f = ikeda_hull_pressure_integrals(h0, m1, m2, s0);
          const HullPressureIntegrals d = integrate_pressure_model(h0, m1, m2, s0);
          const double scale = std::abs(d.positive) + std::abs(d.negative);
          EXPECT_NEAR(f.positive, d.positive, kArcFit * scale) << h0 << " " << m1 << " " << m2 << " " << s0;
          EXPECT_NEAR(f.negative, d.negative, kArcFit * scale) << h0 << " " << m1 << " " << m2 << " " << s0;
        }
      }
    }
  }
}

TEST(IkedaBilgeKeelRadius, ReachesTheCornerOfASharpRectangle) {
  EXPECT_NEAR(ikeda_bilge_keel_radius({20.0, 5.0, 1.0, 0.0}, 0.0), std::hypot(10.0, 5.0), kRoundOff);
  // OG positive down: G 1 m below O is 1 m nearer the bottom.
  EXPECT_NEAR(ikeda_bilge_keel_radius({20.0, 5.0, 1.0, 0.0}, 1.0), std::hypot(10.0, 4.0), kRoundOff);
}

TEST(IkedaBilgeKeelDamping, NormalForceIsLinearPlusQuadraticInTheAmplitude) {
  const BilgeKeelSectionParameters p{{25.4, 9.5, 0.95, 3.0}, -0.02, 0.4, 14.6};
  auto normal = [&](double a) {
    return ikeda_bilge_keel_damping_per_length(p, 0.314, a, 1025.0).normal_force;
  };
  const double b0 = normal(0.0), b1 = normal(0.05), b2 = normal(0.10);
  EXPECT_GT(b0, 0.0);
  EXPECT_NEAR(b2 - b1, b1 - b0, kRoundOff * b2);
  const double f = ikeda_bilge_velocity_factor(0.95);
  EXPECT_NEAR(
      b0,
      8.0 / (3.0 * kPi) * 1025.0 * std::pow(14.6, 3) * 0.4 * f * f * 0.314 * 22.5 * 0.4 / (kPi * 14.6 * f),
      kRoundOff * b0);
}

TEST(IkedaBilgeKeelDamping, GrowsWithTheKeelWidth) {
  BilgeKeelSectionParameters p{{25.4, 9.5, 0.95, 3.0}, -0.02, 0.4, 14.6};
  const auto narrow = ikeda_bilge_keel_damping_per_length(p, 0.314, 0.0873, 1025.0);
  p.keel_width = 0.6;
  const auto wide = ikeda_bilge_keel_damping_per_length(p, 0.314, 0.0873, 1025.0);
  EXPECT_GT(wide.normal_force, narrow.normal_force);
  EXPECT_GT(wide.hull_pressure, narrow.hull_pressure);
  EXPECT_GT(narrow.hull_pressure, 0.0);
}

}  // namespace
}  // namespace seasweep::engine
