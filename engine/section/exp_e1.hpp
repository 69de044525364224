#pragma once
// e^w E1(w), the kernel of the deep-water pulsating source (frank-close-fit.md §3).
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

}  // namespace seasweep::engine
