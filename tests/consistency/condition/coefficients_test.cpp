// The optional coefficient output (ConditionResult::added_mass ... mass_matrix): the stored
// matrices rebuild the equations that gave the motions, and they carry STF's zero-speed symmetry
// and the Timman-Newman speed terms (STF70 eqs. 25-28, docs/theory/strip-theory.md §3 and §8).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "io/config/hull_toml.hpp"
#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;
constexpr int n = kDegreesOfFreedom;

// The equations are re-assembled from stored doubles: round-off of a 6 x 6 product, relative
// to the largest term.
constexpr double kResidual = 1e-10;
// The zero-speed symmetry and the Timman-Newman parts are sums of the same strip integrals.
constexpr double kIdentity = 1e-9;
// Except where the 2-D sway-roll reciprocity a24 = a42 enters: the discrete close-fit solution
// keeps it only to discretisation accuracy (close_fit_consistency_test.cpp, Reciprocity).
constexpr double kReciprocity = 0.005;

SolveOptions with_coefficients() {
  SolveOptions o;
  o.coefficients = true;
  return o;
}

double at(const std::vector<double>& m, std::size_t w, int i, int j) { return m[(w * n + i) * n + j]; }

// max_i |sum_j E_ij eta_j - F_i| / max |terms|, E = -omega_e^2 (M + A) + i omega_e B' + C,
// B' = B + B44v(omega) e4 e4^T, eta in rad for the rotations.
double relative_residual(const ConditionResult& r, std::size_t w) {
  const double we = r.encounter_frequency[w];
  double largest = 0.0, residual = 0.0;
  for (int i = 0; i < n; ++i) {
    cd sum = -r.excitation[w * n + i];
    largest = std::max(largest, std::abs(sum));
    for (int j = 0; j < n; ++j) {
      const double b = at(r.damping, w, i, j) + (i == 3 && j == 3 ? r.viscous_roll_damping[w] : 0.0);
      const cd e = -we * we * (r.mass_matrix[i * n + j] + at(r.added_mass, w, i, j)) + cd(0.0, we * b) +
                   r.restoring[i * n + j];
      const cd eta = j < 3 ? r.motion[w * n + j] : r.motion[w * n + j] * r.wavenumber[w];
      sum += e * eta;
      largest = std::max(largest, std::abs(e * eta));
    }
    residual = std::max(residual, std::abs(sum));
  }
  return residual / largest;
}

const test::SolvedHull& wigley() {
  static const test::SolvedHull h =
      test::wigley_case({}, 21, 9, {180.0, 135.0, 90.0, 30.0}, {0.0, 0.3}, {0.6, 1.0, 1.5, 2.5}, 20);
  return h;
}

TEST(Coefficients, RebuildTheEquationsOfMotionInEverySea) {
  const std::vector<double> ratios{0.6, 1.0, 1.5, 2.5};
  for (double fn : {0.0, 0.3}) {
    for (double mu : {180.0, 135.0, 90.0, 30.0}) {
      const ConditionResult r =
          solve_condition(wigley().prepared, {mu, fn, 50.0}, ratios, with_coefficients());
      ASSERT_EQ(r.status, ConditionStatus::ok) << r.message;
      ASSERT_EQ(r.added_mass.size(), ratios.size() * n * n);
      for (std::size_t w = 0; w < ratios.size(); ++w) {
        EXPECT_LT(relative_residual(r, w), kResidual)
            << "Fn " << fn << " mu " << mu << " lambda/L " << ratios[w];
      }
    }
  }
}

TEST(Coefficients, KeepTheViscousRollDampingPerWavelengthApartFromB) {
  ShipModel m = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/series60-cb070.toml");
  m.options.frequency_grid = {16, 1.3, 3.0};  // Set 21: omega' 1.3-3.0 covers lambda/L 1.0-2.4 in beam seas
  m.roll_damping.model = RollDampingModel::ikeda;
  m.roll_damping.submerged_length = m.hull.lpp();
  const std::vector<double> ratios{1.0, 1.6, 2.4};
  const PreparedHull h = prepare_hull(m);
  const ConditionResult r = solve_condition(h, {90.0, 0.0, 50.0}, ratios, with_coefficients());
  ASSERT_EQ(r.status, ConditionStatus::ok) << r.message;
  for (std::size_t w = 0; w < ratios.size(); ++w) {
    EXPECT_GT(r.viscous_roll_damping[w], 0.0);
    EXPECT_LT(relative_residual(r, w), kResidual) << ratios[w];
  }
}

TEST(Coefficients, AreSymmetricWithNonNegativeDampingAtZeroSpeed) {
  const ConditionResult r =
      solve_condition(wigley().prepared, {135.0, 0.0, 50.0}, {0.6, 1.0, 1.5, 2.5}, with_coefficients());
  ASSERT_EQ(r.status, ConditionStatus::ok) << r.message;
  for (std::size_t w = 0; w < 4; ++w) {
    Eigen::Matrix<double, 6, 6> b;
    double scale = 0.0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        b(i, j) = at(r.damping, w, i, j);
        scale = std::max(scale, std::abs(b(i, j)));
      }
    }
    for (int i = 1; i < n; ++i) {
      for (int j = 1; j < n; ++j) {
        const bool roll_coupling = (i == 3) != (j == 3) && (i % 2 == 1) && (j % 2 == 1);
        const double tolerance = roll_coupling ? kReciprocity : kIdentity;
        const double a_ij = at(r.added_mass, w, i, j), a_ji = at(r.added_mass, w, j, i);
        EXPECT_NEAR(a_ij, a_ji, tolerance * std::max(std::abs(a_ij), 1e-9 * scale)) << "A" << i + 1 << j + 1;
        EXPECT_NEAR(b(i, j), b(j, i), tolerance * std::max(std::abs(b(i, j)), 1e-9 * scale))
            << "B" << i + 1 << j + 1;
      }
    }
    // Radiated energy cannot be negative: B is positive semi-definite. The surge row is left out: it is
    // one-way coupled (B13, B15 with B31 = B51 = 0 and B11 = 0, docs/theory/surge.md §6-7), so its
    // symmetric part is no power form; the O(eps^2) terms that would make it one are dropped.
    const Eigen::Matrix<double, 5, 5> kept = b.bottomRightCorner<5, 5>();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 5, 5>> eig(0.5 * (kept + kept.transpose()));
    EXPECT_GT(eig.eigenvalues().minCoeff(), -kIdentity * scale);
    EXPECT_GT(at(r.added_mass, w, 2, 2), 0.0);
    EXPECT_GT(b(2, 2), 0.0);
  }
}

TEST(Coefficients, CarryTheTimmanNewmanSpeedTermsInTheProgramFrame) {
  // STF70 eqs. 25-28 (S frame, no end terms): A35 - A53 = -2U B33 / omega^2, B35 - B53 = 2U A33.
  // The program frame flips mode 5 only (T = diag(-1,-1,1,-1,-1,1)), so both differences change sign.
  const ConditionResult r =
      solve_condition(wigley().prepared, {180.0, 0.3, 50.0}, {0.6, 1.0, 1.5, 2.5}, with_coefficients());
  ASSERT_EQ(r.status, ConditionStatus::ok) << r.message;
  const double speed = 0.3 * std::sqrt(wigley().prepared.model.gravity * wigley().prepared.model.lpp);
  for (std::size_t w = 0; w < 4; ++w) {
    const double we = r.encounter_frequency[w];
    const double a33 = at(r.added_mass, w, 2, 2), b33 = at(r.damping, w, 2, 2);
    const double a_scale = std::abs(at(r.added_mass, w, 2, 4)) + 2 * speed * b33 / (we * we);
    const double b_scale = std::abs(at(r.damping, w, 2, 4)) + 2 * speed * a33;
    EXPECT_NEAR(at(r.added_mass, w, 2, 4) - at(r.added_mass, w, 4, 2), 2 * speed * b33 / (we * we),
                kIdentity * a_scale);
    EXPECT_NEAR(at(r.damping, w, 2, 4) - at(r.damping, w, 4, 2), -2 * speed * a33, kIdentity * b_scale);
  }
}

TEST(Coefficients, AreNotProducedUnlessAskedFor) {
  const ConditionResult r = solve_condition(wigley().prepared, {180.0, 0.3, 50.0}, {1.0});
  EXPECT_TRUE(r.added_mass.empty());
  EXPECT_TRUE(r.excitation.empty());
  EXPECT_TRUE(r.restoring.empty());
}

}  // namespace
}  // namespace seasweep::engine
