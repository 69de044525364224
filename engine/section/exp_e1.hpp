#pragma once
// e^w E1(w), the kernel of the deep-water pulsating source (docs/theory/frank-close-fit.md §3).
#include <complex>

namespace seasweep::engine {

// e^w E1(w) on the principal branch, for any w with Re w <= 0 or |w| >= 2 (the whole closed left
// half-plane is the range the Green function needs; the right half-plane works too).
// On the branch cut (w real and negative) the value on the upper side, Im w = +0, is returned.
// Relative accuracy about 1e-14 (tests/unit/section/exp_e1_test.cpp). Throws NumericalError if the
// continued fraction does not converge (not observed).
std::complex<double> exp_e1(std::complex<double> w);

// Same, with e^w supplied by a caller that needs it anyway (the Green function's wave term).
std::complex<double> exp_e1(std::complex<double> w, std::complex<double> exp_w);

// Fast e^w E1(w) for the Green function's range, the closed second quadrant Re w <= 0, Im w >= 0
// (w = -V + iX, docs/theory/frank-close-fit.md §2; the cut Im w = 0 is taken from above). Relative accuracy
// <= 1e-12 against exp_e1 (tests/unit/section/exp_e1_test.cpp; docs/theory/frank-close-fit.md §3).
// |w| < 0.5: power series; 0.5 <= |w|_max < 256: Taylor expansion about the nearest node of a
// table of exp_e1 values (the Taylor coefficients follow from one stored value by a recurrence);
// beyond: the asymptotic series. Outside the quadrant it returns exp_e1(w).
std::complex<double> exp_e1_fast(std::complex<double> w);

// f = e^w E1(w) and its regular part g = f + ln w + gamma (g -> 0 as w -> 0; g' = f), given the
// principal ln w (upper side on the cut). Both are needed by Frank's closed-form panel integrals:
// g is the antiderivative of f. For small |w| g is summed directly, so differences g(w1) - g(w0)
// keep their relative accuracy. w = 0 gives g = 0 and f = infinity. Quadrant as exp_e1_fast.
struct ExpE1Parts {
  std::complex<double> f;
  std::complex<double> g;
};
ExpE1Parts exp_e1_parts(std::complex<double> w, std::complex<double> log_w);

}  // namespace seasweep::engine
