#include "engine/roll/equivalent_linearisation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace seasweep::engine {
namespace {

// The trapezoidal rule over one period of a periodic integrand with |v|^3-type kinks converges
// as N^-3; with 200 000 points the error is far below this.
constexpr double kEnergyIntegration = 1e-9;

// Energy dissipated per cycle by the nonlinear moment in phi = a cos(omega t).
double dissipated_energy(const NonlinearRollDamping& d, double omega, double a, int points) {
  const double period = 2.0 * std::numbers::pi / omega, dt = period / points;
  double energy = 0.0;
  for (int i = 0; i < points; ++i) {
    const double v = -a * omega * std::sin(omega * i * dt);
    const double moment = d.linear * v + d.quadratic * v * std::abs(v) + d.cubic * v * v * v;
    energy += moment * v * dt;
  }
  return energy;
}

TEST(EquivalentLinearDamping, DissipatesTheSameEnergyPerCycleAsTheNonlinearMoment) {
  const NonlinearRollDamping d{2.0e6, 3.0e7, 5.0e7};
  for (const double omega : {0.3, 0.6, 1.2}) {
    for (const double a : {0.02, 0.1, 0.35}) {
      const double b_eq = equivalent_linear_damping(d, omega, a);
      const double linear_energy =
          b_eq * std::numbers::pi * omega * a * a;  // B_eq * integral of v^2 over a cycle
      const double exact = dissipated_energy(d, omega, a, 200000);
      EXPECT_NEAR(linear_energy, exact, kEnergyIntegration * exact) << "omega " << omega << " a " << a;
    }
  }
}

TEST(EquivalentLinearDamping, IsTheLinearCoefficientAloneAtZeroAmplitude) {
  EXPECT_EQ(equivalent_linear_damping({4.0, 5.0, 6.0}, 0.7, 0.0), 4.0);
}

TEST(StochasticEquivalentLinearDamping, MatchesTheGaussianExpectationOfThePower) {
  // B_eq sigma^2 = E[v M(v)] for Gaussian v: integrate the density on +-12 sigma.
  const NonlinearRollDamping d{1.0e6, 4.0e7, 2.0e7};
  const double sigma = 0.08;
  const int points = 400000;
  const double lo = -12.0 * sigma, h = 24.0 * sigma / points;
  double power = 0.0;
  for (int i = 0; i <= points; ++i) {
    const double v = lo + i * h, w = (i == 0 || i == points) ? 0.5 : 1.0;
    const double density =
        std::exp(-0.5 * v * v / (sigma * sigma)) / (sigma * std::sqrt(2.0 * std::numbers::pi));
    power += w * h * density * v * (d.linear * v + d.quadratic * v * std::abs(v) + d.cubic * v * v * v);
  }
  const double b_eq = stochastic_equivalent_linear_damping(d, sigma);
  EXPECT_NEAR(b_eq * sigma * sigma, power, kEnergyIntegration * power);
}

}  // namespace
}  // namespace seasweep::engine
