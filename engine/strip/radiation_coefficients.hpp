#pragma once
// Speed-dependent added mass and damping of Salvesen, Tuck & Faltinsen (1970), from the one
// general formula of docs/theory/strip-theory.md §3, which holds in either frame.
#include <Eigen/Core>
#include <complex>
#include <optional>
#include <vector>

#include "engine/section/section_coefficients.hpp"
#include "engine/strip/strip_integrals.hpp"

namespace seasweep::engine {

using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The 2-D data of the strips at one encounter frequency, in one frame.
struct StripRadiationInput {
  std::vector<StripSpan> spans;
  std::vector<SectionCoefficients> sections;  // same size as spans
  double omega = 0.0;                         // encounter frequency (rad/s), signed; must not be 0
  double inflow_speed = 0.0;  // W_x, the x component of the steady stream seen from the ship (P-frame: +V)
  // The transom end term (IEND = 1): the strip whose aft end is the transom, and x_A.
  std::optional<std::size_t> transom_strip;
  double transom_x = 0.0;
};

// T_jk = omega^2 A_jk - i omega B_jk for modes 2..6 (indices 1..5; row and column 0, surge, are
// zero): docs/theory/strip-theory.md §3,
//   T_jk = i w int w_j p_k Pi dx - W_x int w_j' p_k Pi dx + |W_x| [w_j p_k Pi]_{x_A},
// with Pi_JK = -i w a_JK - b_JK, w = (1, 1, 1, -x, x), p = (1, 1, 1, -x - W_x/(i w), x + W_x/(i w)).
Matrix6cd radiation_matrix(const StripRadiationInput& input);

// A = Re T / omega^2 and B = -Im T / omega.
Matrix6d added_mass(const Matrix6cd& t, double omega);
Matrix6d damping(const Matrix6cd& t, double omega);

}  // namespace seasweep::engine
