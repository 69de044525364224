#pragma once
// Exact integrals over one strip. The hull is a set of uniform cylinders (engine/hull/hull.hpp),
// so the longitudinal integrals of strip theory reduce to integrals of low-order polynomials
// and of the incident-wave phase over each strip.
#include <complex>

namespace seasweep::engine {

// A strip's extent along x in the frame of the computation (x_begin < x_end).
struct StripSpan {
  double x_begin = 0.0;
  double x_end = 0.0;
  double length() const { return x_end - x_begin; }
  double moment0() const { return x_end - x_begin; }
  double moment1() const { return 0.5 * (x_end * x_end - x_begin * x_begin); }
  double moment2() const { return (x_end * x_end * x_end - x_begin * x_begin * x_begin) / 3.0; }
};

// Integrals over the strip of exp(-i kappa x) and of x exp(-i kappa x) (the phase of the incident
// wave with kappa = k_x), exact for any kappa including 0.
struct WavePhaseIntegrals {
  std::complex<double> e0;
  std::complex<double> e1;
};
WavePhaseIntegrals wave_phase_integrals(const StripSpan& span, double kappa);

}  // namespace seasweep::engine
