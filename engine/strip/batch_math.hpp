#pragma once
// e^x and (cos x, sin x) of whole arrays, written so that the compiler vectorises them (no branches,
// no library calls in the loop): the incident-wave factors at the quadrature nodes of every section,
// several per panel and wavelength, are most of the transcendental work of a condition (issue #17).
// Accuracy against std::exp, std::cos, std::sin: tests/unit/strip/batch_math_test.cpp.
#include <cstddef>

namespace seasweep::engine {

// out[i] = e^{x[i]}: within 2 ulp for -708 <= x <= 709; an array with any other value (or NaN) is
// computed with std::exp.
void exp_batch(const double* x, double* out, std::size_t n);

// c[i] = cos x[i], s[i] = sin x[i]: within 2e-15 absolute for |x| <= 1e5 (reduction to [-pi, pi] by
// multiples of 2 pi, then the Taylor series); an array with any other value is computed with std::cos,
// std::sin.
void cos_sin_batch(const double* x, double* c, double* s, std::size_t n);

}  // namespace seasweep::engine
