#include "engine/strip/radiation_coefficients.hpp"

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// A linear function c0 + c1 x of x.
struct Linear {
  cd c0, c1;
  cd at(double x) const { return c0 + c1 * x; }
};

// Which 2-D problem a mode uses: J(2) = J(6) = 2, J(3) = J(5) = 3, J(4) = 4 (docs/theory/strip-theory.md §3).
constexpr int kSectionMode[6] = {0, 2, 3, 4, 3, 2};

// Pi_JK = -i omega a_JK - b_JK; a24 is the sway force due to roll, a42 the roll moment due to sway.
cd sectional_force(const SectionCoefficients& c, int row_mode, int column_mode, double omega) {
  const cd iw(0.0, omega);
  if (row_mode == 3 && column_mode == 3) return -iw * c.a33 - c.b33;
  if (row_mode == 2 && column_mode == 2) return -iw * c.a22 - c.b22;
  if (row_mode == 2 && column_mode == 4) return -iw * c.a24 - c.b24;
  if (row_mode == 4 && column_mode == 2) return -iw * c.a42 - c.b42;
  if (row_mode == 4 && column_mode == 4) return -iw * c.a44 - c.b44;
  return 0.0;  // the vertical and lateral problems do not couple
}

}  // namespace

Matrix6cd radiation_matrix(const StripRadiationInput& in) {
  if (in.omega == 0.0)
    throw NumericalError(
        "radiation_matrix: the encounter frequency is zero; the speed terms W/(i omega) diverge");
  if (in.spans.size() != in.sections.size())
    throw ModelError("strips", "radiation_matrix: one set of 2-D coefficients per strip");
  const cd iw(0.0, in.omega);
  const cd speed_term = in.inflow_speed / iw;
  const Linear w[6] = {{0, 0}, {1, 0}, {1, 0}, {1, 0}, {0, -1}, {0, 1}};
  const Linear p[6] = {{0, 0}, {1, 0}, {1, 0}, {1, 0}, {-speed_term, -1}, {speed_term, 1}};

  Matrix6cd t = Matrix6cd::Zero();
  for (int j = 1; j < 6; ++j) {
    for (int k = 1; k < 6; ++k) {
      const int jj = kSectionMode[j], kk = kSectionMode[k];
      if ((jj == 3) != (kk == 3)) continue;
      cd sum = 0.0;
      for (std::size_t s = 0; s < in.spans.size(); ++s) {
        const StripSpan& span = in.spans[s];
        const cd pi = sectional_force(in.sections[s], jj, kk, in.omega);
        // int w_j p_k dx and int w_j' p_k dx over the strip, exactly (uniform cylinder).
        const cd wp = w[j].c0 * p[k].c0 * span.moment0() +
                      (w[j].c0 * p[k].c1 + w[j].c1 * p[k].c0) * span.moment1() +
                      w[j].c1 * p[k].c1 * span.moment2();
        const cd wdp = w[j].c1 * (p[k].c0 * span.moment0() + p[k].c1 * span.moment1());
        sum += pi * (iw * wp - in.inflow_speed * wdp);
      }
      if (in.transom_strip) {
        const cd pi_a = sectional_force(in.sections.at(*in.transom_strip), jj, kk, in.omega);
        sum += std::abs(in.inflow_speed) * w[j].at(in.transom_x) * p[k].at(in.transom_x) * pi_a;
      }
      t(j, k) = sum;
    }
  }
  return t;
}

Matrix6d added_mass(const Matrix6cd& t, double omega) { return t.real() / (omega * omega); }
Matrix6d damping(const Matrix6cd& t, double omega) { return -t.imag() / omega; }

}  // namespace seasweep::engine
