// Symmetry relations of the STF coefficients (docs/theory/strip-theory.md §8): zero-speed symmetry,
// Timman-Newman, fore-and-aft symmetry, and the frame check against STF's own S-frame tables.
#include <gtest/gtest.h>

#include <random>

#include "engine/strip/radiation_coefficients.hpp"

namespace seasweep::engine {
namespace {

// Every relation below is an algebraic identity of the strip sums: only round-off separates the
// sides, relative to the size of the matrix entries.
constexpr double kIdentity = 1e-12;

struct Strips {
  std::vector<StripSpan> spans;
  std::vector<SectionCoefficients> sections;
};

// Arbitrary but physical-looking 2-D data (positive a, b; reciprocal cross terms), not symmetric fore and
// aft.
Strips random_strips(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 1.0);
  Strips s;
  double x = -50.0;
  for (int i = 0; i < 17; ++i) {
    const double l = 4.0 + 4.0 * u(rng);
    s.spans.push_back({x, x + l});
    x += l;
    SectionCoefficients c;
    c.a33 = 1e5 * u(rng);
    c.b33 = 2e5 * u(rng);
    c.a22 = 1e5 * u(rng);
    c.b22 = 1e5 * u(rng);
    c.a44 = 1e6 * u(rng);
    c.b44 = 1e5 * u(rng);
    c.a24 = c.a42 = 3e4 * u(rng);
    c.b24 = c.b42 = 2e4 * u(rng);
    s.sections.push_back(c);
  }
  return s;
}

double scale_of(const Matrix6d& m) { return m.cwiseAbs().maxCoeff(); }

TEST(RadiationCoefficients, AreSymmetricAtZeroSpeed) {
  const Strips s = random_strips(1);
  const Matrix6cd t = radiation_matrix({s.spans, s.sections, 0.8, 0.0, std::nullopt, 0.0});
  const Matrix6d a = added_mass(t, 0.8), b = damping(t, 0.8);
  EXPECT_LT((a - a.transpose()).cwiseAbs().maxCoeff(), kIdentity * scale_of(a));
  EXPECT_LT((b - b.transpose()).cwiseAbs().maxCoeff(), kIdentity * scale_of(b));
}

TEST(RadiationCoefficients, SatisfyTimmanNewmanWithoutEndTerms) {
  const Strips s = random_strips(2);
  const double omega = 0.7, speed = 8.0;
  const Matrix6cd forward = radiation_matrix({s.spans, s.sections, omega, speed, std::nullopt, 0.0});
  const Matrix6cd reverse = radiation_matrix({s.spans, s.sections, omega, -speed, std::nullopt, 0.0});
  const Matrix6d a = added_mass(forward, omega), a_rev = added_mass(reverse, omega);
  const Matrix6d b = damping(forward, omega), b_rev = damping(reverse, omega);
  EXPECT_LT((a - a_rev.transpose()).cwiseAbs().maxCoeff(), kIdentity * scale_of(a));
  EXPECT_LT((b - b_rev.transpose()).cwiseAbs().maxCoeff(), kIdentity * scale_of(b));
  EXPECT_GT(std::abs(a(2, 4) - a(4, 2)), 1e-3 * std::abs(a(2, 4)))
      << "the speed terms must make A35 and A53 differ";
}

TEST(RadiationCoefficients, VanishInTheHeavePitchCouplingOfAForeAftSymmetricHullAtZeroSpeed) {
  Strips s = random_strips(3);
  // The strips shifted to start at x = 0, and their mirror image about x = 0 ahead of them.
  Strips sym;
  for (std::size_t i = s.spans.size(); i-- > 0;) {
    sym.spans.push_back({-s.spans[i].x_end - 50.0, -s.spans[i].x_begin - 50.0});
    sym.sections.push_back(s.sections[i]);
  }
  for (std::size_t i = 0; i < s.spans.size(); ++i) {
    sym.spans.push_back({s.spans[i].x_begin + 50.0, s.spans[i].x_end + 50.0});
    sym.sections.push_back(s.sections[i]);
  }
  const Matrix6cd t = radiation_matrix({sym.spans, sym.sections, 0.9, 0.0, std::nullopt, 0.0});
  const Matrix6d a = added_mass(t, 0.9);
  const double reference = a(2, 2) * 200.0;  // A33 Lpp
  EXPECT_LT(std::abs(a(2, 4)), 1e-10 * reference);
  EXPECT_LT(std::abs(a(4, 2)), 1e-10 * reference);
}

// STF (1970) eqs. 7-14 and 39-54 as tabulated in docs/theory/strip-theory.md §3.1 (S-frame: x forward,
// transom at the most negative x), coded independently of the general formula.
void stf_tables(const Strips& s, double omega, double u, std::size_t transom, double xa, Matrix6d& a,
                Matrix6d& b) {
  double ia33 = 0, ib33 = 0, ixa33 = 0, ixb33 = 0, ix2a33 = 0, ix2b33 = 0;
  double ia22 = 0, ib22 = 0, ixa22 = 0, ixb22 = 0, ix2a22 = 0, ix2b22 = 0;
  double ia24 = 0, ib24 = 0, ixa24 = 0, ixb24 = 0, ia44 = 0, ib44 = 0;
  for (std::size_t i = 0; i < s.spans.size(); ++i) {
    const SectionCoefficients& c = s.sections[i];
    const double m0 = s.spans[i].moment0(), m1 = s.spans[i].moment1(), m2 = s.spans[i].moment2();
    ia33 += c.a33 * m0;
    ib33 += c.b33 * m0;
    ixa33 += c.a33 * m1;
    ixb33 += c.b33 * m1;
    ix2a33 += c.a33 * m2;
    ix2b33 += c.b33 * m2;
    ia22 += c.a22 * m0;
    ib22 += c.b22 * m0;
    ixa22 += c.a22 * m1;
    ixb22 += c.b22 * m1;
    ix2a22 += c.a22 * m2;
    ix2b22 += c.b22 * m2;
    ia24 += c.a24 * m0;
    ib24 += c.b24 * m0;
    ixa24 += c.a24 * m1;
    ixb24 += c.b24 * m1;
    ia44 += c.a44 * m0;
    ib44 += c.b44 * m0;
  }
  const SectionCoefficients& e = s.sections[transom];
  const double w2 = omega * omega, r = u / w2, r2 = u * u / w2;
  a.setZero();
  b.setZero();
  a(2, 2) = ia33 - r * e.b33;
  b(2, 2) = ib33 + u * e.a33;
  a(2, 4) = -ixa33 - r * ib33 + r * xa * e.b33 - r2 * e.a33;
  b(2, 4) = -ixb33 + u * ia33 - u * xa * e.a33 - r2 * e.b33;
  a(4, 2) = -ixa33 + r * ib33 + r * xa * e.b33;
  b(4, 2) = -ixb33 - u * ia33 - u * xa * e.a33;
  a(4, 4) = ix2a33 + r2 * ia33 - r * xa * xa * e.b33 + r2 * xa * e.a33;
  b(4, 4) = ix2b33 + r2 * ib33 + u * xa * xa * e.a33 + r2 * xa * e.b33;
  a(1, 1) = ia22 - r * e.b22;
  b(1, 1) = ib22 + u * e.a22;
  a(1, 3) = a(3, 1) = ia24 - r * e.b24;
  b(1, 3) = b(3, 1) = ib24 + u * e.a24;
  a(3, 3) = ia44 - r * e.b44;
  b(3, 3) = ib44 + u * e.a44;
  a(1, 5) = ixa22 + r * ib22 - r * xa * e.b22 + r2 * e.a22;
  b(1, 5) = ixb22 - u * ia22 + u * xa * e.a22 + r2 * e.b22;
  a(5, 1) = ixa22 - r * ib22 - r * xa * e.b22;
  b(5, 1) = ixb22 + u * ia22 + u * xa * e.a22;
  a(3, 5) = ixa24 + r * ib24 - r * xa * e.b24 + r2 * e.a24;
  b(3, 5) = ixb24 - u * ia24 + u * xa * e.a24 + r2 * e.b24;
  a(5, 3) = ixa24 - r * ib24 - r * xa * e.b24;
  b(5, 3) = ixb24 + u * ia24 + u * xa * e.a24;
  a(5, 5) = ix2a22 + r2 * ia22 - r * xa * xa * e.b22 + r2 * xa * e.a22;
  b(5, 5) = ix2b22 + r2 * ib22 + u * xa * xa * e.a22 + r2 * xa * e.b22;
}

TEST(RadiationCoefficients, ProgramFrameEqualsTheTransformedStfFrameWithEndTerms) {
  const Strips p = random_strips(4);
  const double omega = 0.6, speed = 7.5;
  // Program frame: x aft, the transom is the aft end of the last strip, W_x = +V.
  const std::size_t last = p.spans.size() - 1;
  const Matrix6cd t = radiation_matrix({p.spans, p.sections, omega, speed, last, p.spans[last].x_end});
  const Matrix6d a_p = added_mass(t, omega), b_p = damping(t, omega);
  // The same hull in the S-frame: x_S = -x_P, the transom at x_A = -x_A^P.
  Strips s;
  for (std::size_t i = p.spans.size(); i-- > 0;) {
    s.spans.push_back({-p.spans[i].x_end, -p.spans[i].x_begin});
    s.sections.push_back(p.sections[i]);
  }
  Matrix6d a_s, b_s;
  stf_tables(s, omega, speed, 0, -p.spans[last].x_end, a_s, b_s);
  const double tr[6] = {-1, -1, 1, -1, -1, 1};  // T = diag(-1, -1, +1, -1, -1, +1)
  for (int j = 1; j < 6; ++j) {
    for (int k = 1; k < 6; ++k) {
      EXPECT_NEAR(a_p(j, k), tr[j] * tr[k] * a_s(j, k), kIdentity * scale_of(a_p)) << "A" << j + 1 << k + 1;
      EXPECT_NEAR(b_p(j, k), tr[j] * tr[k] * b_s(j, k), kIdentity * scale_of(b_p)) << "B" << j + 1 << k + 1;
    }
  }
}

}  // namespace
}  // namespace seasweep::engine
