// The fast solver (Frank's closed-form wave integrals, Rankine parts once per section) against the
// reference solver (Gauss-Legendre on sub-panels) on random sections: both discretise the same
// equations, so they differ only by the reference's quadrature error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/section/close_fit.hpp"
#include "engine/section/green_function.hpp"

namespace seasweep::engine {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.81;
// The fast integrals are exact to round-off (green_function_test.cpp: 1e-10 against brute-force
// quadrature); the difference is the reference's quadrature error. It integrates the remainder with
// 2 Gauss points per sub-panel of K l <= 1 beyond 4 panel lengths, whose error (K l)^4/4320 reaches
// 1.5e-4 of a far panel's wave term at K l = 0.9; measured: at most 3e-5 over these sections.
constexpr double kReferenceTolerance = 1e-4;
constexpr int kLidPanels = 16;
// At omega = infinity both methods evaluate the same closed-form logarithms.
constexpr double kRoundOff = 1e-10;

struct RandomSection {
  std::string kind_name;
  HalfContour contour;
  SectionKind kind;
};

// Seeded random sections: convex (superellipse), flared (beam grows below the waterline, then
// tapers), bulbous (a bulb at the keel), submerged (an ellipse below the surface).
std::vector<RandomSection> random_sections() {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<RandomSection> out;
  for (int n = 0; n < 4; ++n) {
    const double b = 0.5 + u(rng), t = 0.3 + u(rng);
    const int offsets = 5 + static_cast<int>(20 * u(rng));
    {
      const double power = 1.5 + 4.0 * u(rng);
      HalfContour c;
      for (int k = 0; k < offsets; ++k) {
        const double zeta = static_cast<double>(k) / (offsets - 1);
        c.push_back({b * std::pow(std::max(0.0, 1.0 - std::pow(zeta, power)), 1.0 / power), -t * zeta});
      }
      c.back().y = 0.0;
      out.push_back({"convex", c, SectionKind::surface_piercing});
    }
    {
      const double flare = 0.2 + 0.5 * u(rng);
      HalfContour c;
      for (int k = 0; k < offsets; ++k) {
        const double zeta = static_cast<double>(k) / (offsets - 1);
        c.push_back({b * (1.0 + flare * std::sin(std::numbers::pi * zeta)) * std::sqrt(1.0 - zeta * zeta),
                     -t * zeta});
      }
      c.back().y = 0.0;
      out.push_back({"flared", c, SectionKind::surface_piercing});
    }
    {
      const double bulb = 0.3 + 0.4 * u(rng);
      HalfContour c;
      for (int k = 0; k < offsets; ++k) {
        const double zeta = static_cast<double>(k) / (offsets - 1);
        const double waist = 1.0 - 0.8 * std::exp(-std::pow((zeta - 0.6) / 0.15, 2));
        c.push_back(
            {b * std::sqrt(1.0 - zeta * zeta) * (zeta < 0.6 ? waist : std::max(waist, bulb)), -t * zeta});
      }
      c.back().y = 0.0;
      out.push_back({"bulbous", c, SectionKind::surface_piercing});
    }
    {
      const double depth = 1.2 * t + u(rng);
      HalfContour c;
      for (int k = 0; k < offsets; ++k) {  // from the top on the centreplane round to the bottom
        const double angle = std::numbers::pi * k / (offsets - 1);
        c.push_back({b * std::sin(angle), -depth + t * std::cos(angle)});
      }
      c.front().y = 0.0, c.back().y = 0.0;
      out.push_back({"submerged", c, SectionKind::submerged});
    }
  }
  return out;
}

// Largest difference over every coefficient (relative to rho * area-like scale b t and its lever
// arms) and every potential (relative to the largest potential of the mode).
double method_difference(const SectionSolution& fast, const SectionSolution& ref, double b) {
  const SectionCoefficients& f = fast.coefficients;
  const SectionCoefficients& r = ref.coefficients;
  const double scale = std::max({std::abs(r.a22), std::abs(r.a33), std::abs(r.b22), std::abs(r.b33)});
  double worst = 0.0;
  const auto check = [&](double x, double y, double s) { worst = std::max(worst, std::abs(x - y) / s); };
  check(f.a22, r.a22, scale), check(f.a33, r.a33, scale), check(f.b22, r.b22, scale),
      check(f.b33, r.b33, scale);
  check(f.a24, r.a24, scale * b), check(f.a42, r.a42, scale * b), check(f.b24, r.b24, scale * b);
  check(f.b42, r.b42, scale * b), check(f.a44, r.a44, scale * b * b), check(f.b44, r.b44, scale * b * b);
  for (const auto& [x, y] :
       {std::pair{&fast.psi_heave, &ref.psi_heave}, std::pair{&fast.psi_sway, &ref.psi_sway},
        std::pair{&fast.psi_roll, &ref.psi_roll}}) {
    const double m = y->cwiseAbs().maxCoeff();
    worst = std::max(worst, (*x - *y).cwiseAbs().maxCoeff() / m);
  }
  return worst;
}

TEST(CloseFitMethods, FastAndReferenceAgreeOnRandomSectionsInEveryCoefficientAndPotential) {
  double worst = 0.0;
  for (const RandomSection& section : random_sections()) {
    double b = 0.0;
    for (const Point2& p : section.contour) b = std::max(b, p.y);
    for (const double kb : {0.02, 0.3, 1.0, 2.5, 6.0}) {
      const double omega = std::sqrt(kb * kG / b);
      CloseFitOptions fast;
      fast.lid.omega_max = std::sqrt(6.0 * kG / b);
      CloseFitOptions reference = fast;
      reference.method = CloseFitMethod::reference;
      // The default lid's panels are up to five lid depths long, and near the lid's image the
      // reference's remainder varies on the scale of the depth: its Gauss rule then leaves up to 4e-4.
      // kLidPanels is about the count of the rule (at most two depths) the tolerance was measured with.
      fast.lid.panels = reference.lid.panels = kLidPanels;
      const SectionSolution f = solve_section(section.contour, section.kind, omega, kRho, kG, fast);
      if (kb == 1.0) {  // the high-frequency limit shares the Rankine part only
        CloseFitOptions limit = reference;
        const double inf = std::numeric_limits<double>::infinity();
        EXPECT_LT(method_difference(solve_section(section.contour, section.kind, inf, kRho, kG, fast),
                                    solve_section(section.contour, section.kind, inf, kRho, kG, limit), b),
                  kRoundOff);
      }
      const SectionSolution r = solve_section(section.contour, section.kind, omega, kRho, kG, reference);
      const double d = method_difference(f, r, b);
      EXPECT_LT(d, kReferenceTolerance) << section.kind_name << " Kb = " << kb;
      worst = std::max(worst, d);
    }
  }
  RecordProperty("worst_against_reference", std::to_string(worst));
}

}  // namespace
}  // namespace seasweep::engine
