#include "engine/strip/strip_integrals.hpp"

#include <cmath>

namespace seasweep::engine {
namespace {

// Below this |kappa h| the series of sin(u)/u and of the odd moment are used: their next terms are
// below 1e-17 relative there, and the closed forms would cancel catastrophically.
constexpr double kSeriesLimit = 1e-3;

}  // namespace

WavePhaseIntegrals wave_phase_integrals(const StripSpan& span, double kappa) {
  using cd = std::complex<double>;
  const double mid = 0.5 * (span.x_begin + span.x_end), h = 0.5 * span.length(), u = kappa * h;
  const cd phase = std::exp(cd(0.0, -kappa * mid));
  // int_{-h}^{h} exp(-i kappa s) ds = 2h sin(u)/u; int_{-h}^{h} s exp(-i kappa s) ds = -2i h^2 (sin u - u cos
  // u)/u^2.
  double even, odd;
  if (std::abs(u) < kSeriesLimit) {
    even = 2.0 * h * (1.0 - u * u / 6.0);
    odd = h * h * (2.0 * u / 3.0 - u * u * u / 15.0);
  } else {
    even = 2.0 * h * std::sin(u) / u;
    odd = 2.0 * h * h * (std::sin(u) - u * std::cos(u)) / (u * u);
  }
  return {phase * even, phase * (mid * even + cd(0.0, -odd))};
}

}  // namespace seasweep::engine
